"""What the benchmark plot scripts share (this module's name does not match plot_*.py, so
scripts/benchmark.sh does not run it as one).

The rule: Benchmarks/plot_<program>.py DIR reads DIR/<program>.csv, the CSV that
scripts/benchmark.sh writes for the benchmark program build/bin/<program> or
Benchmarks/<program>.py, and writes DIR/<program>.png (or DIR/<program>_<what>.png when it draws
more than one figure) next to it; it says "nothing to plot" and writes nothing where the CSV is
missing or empty. scripts/benchmark.sh runs every Benchmarks/plot_*.py with
Documentation/benchmarks.

    from bench_plotting import plt, read_rows, save, run  (or plot_csv for one CSV)
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the plot scripts take plt from here)


def read_csv(path):
    """The rows of a CSV file, as dictionaries keyed by the header."""
    with open(path) as f:
        return list(csv.DictReader(f))


def read_rows(directory, name, optional=False):
    """The rows of DIR/<name>.csv, or None where the file is missing or has no rows: said on
    stderr ("nothing to plot"), silently where the file is optional (an extra series)."""
    path = os.path.join(directory, name + ".csv")
    if not os.path.exists(path):
        if not optional:
            print("no %s: nothing to plot" % path, file=sys.stderr)
        return None
    rows = read_csv(path)
    if not rows:
        if not optional:
            print("%s has no rows: nothing to plot" % path, file=sys.stderr)
        return None
    return rows


def colours():
    """Matplotlib's default colour cycle."""
    return plt.rcParams["axes.prop_cycle"].by_key()["color"]


def save(fig, directory, filename, dpi):
    """Writes the figure to DIR/<filename> and says so."""
    out = os.path.join(directory, filename)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    print("wrote %s" % out)
    return out


def plot_csv(name, plot):
    """The command line of a plot script that draws one CSV: plot(rows of DIR/<name>.csv, DIR),
    unless there is nothing to plot."""
    def main(directory):
        rows = read_rows(directory, name)
        if rows:
            plot(rows, directory)
    run(main)


def run(main):
    """Calls main(DIR) with the command line's DIR (default: the current folder) and exits with
    its result (None counts as 0)."""
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else ".") or 0)
