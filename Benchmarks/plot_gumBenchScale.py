#!/usr/bin/env python3
"""Plots gumBenchScale.csv (Benchmarks/gumBenchScale.py) of DIR into DIR/gumBenchScale.png:
against the number of tets (log-log), the median frame's and the first frame's processor time
(all threads of the process: llvmpipe draws in threads of its own; on this shared machine wall
time is 3-10 times that and moves with the load) and the renderer's memory peak above the
process holding the mesh, in bytes per tet (stage_peak_B_per_tet), for every renderer (gum
EXACT, VTK's projected tetrahedra), twin (merged / unshared points) and the pvbatch runs (1 and 2
ranks, the peaks of both ranks together); the memory panel also shows the PT mapper's reported
bytes per tet (GetMemoryInBytes, all categories) against the 250 B/tet budget, the time panels a
slope-1 guide (linear in tets) through the first gum point. Where a configuration was measured
more than once (before and after a change), the last row counts. Rows whose status is not ok
are left out. Does nothing when the CSV is missing.

    usage: plot_gumBenchScale.py DIR
"""

from bench_plotting import colours, plot_csv, plt, save


def number(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def series(rows):
    out = {}
    for r in rows:
        if not r["status"].startswith("ok"):
            continue
        if r["stage"] == "render":
            key = "%s, %s" % (r["renderer"], r["twin"])
        elif r["stage"] == "pvbatch":
            key = "gum Volume, pvbatch -np %s (rank 0 cpu)" % r["ranks"]
        else:
            continue
        out.setdefault(key, []).append(r)
    for key, rs in out.items():
        last = {}
        for r in rs:  # the last row of each size
            last[int(r["cells"])] = r
        out[key] = [last[c] for c in sorted(last)]
    return out


def plot(rows, directory):
    groups = series(rows)
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    panels = (("frame_cpu_s", "median frame (processor s)"),
              ("first_cpu_s", "first frame (processor s)"),
              ("stage_peak_B_per_tet", "peak above the mesh (B per tet)"))
    for ax, (column, title) in zip(axes, panels):
        for colour, (name, rs) in zip(colours(), sorted(groups.items())):
            xs = [int(r["cells"]) for r in rs]
            ax.loglog(xs, [number(r[column]) for r in rs], marker="o", color=colour,
                      label=name)
            if column == "stage_peak_B_per_tet" and name.startswith("gum-exact"):
                ys = [number(r["mem_reported"]) for r in rs]
                ax.loglog(xs, ys, marker="x", linestyle=":", color=colour,
                          label=name + ": reported")
        if column != "stage_peak_B_per_tet":
            ref = groups.get("gum-exact, merged")
            if ref:
                x0, y0 = int(ref[0]["cells"]), number(ref[0][column])
                x1 = int(ref[-1]["cells"])
                ax.loglog([x0, x1], [y0, y0 * x1 / x0], color="grey", linestyle="--",
                          linewidth=1, label="linear (slope 1)")
        else:
            ax.axhline(250.0, color="grey", linestyle="--", linewidth=1,
                       label="budget 250 B/tet (reported)")
        ax.set_xlabel("tets")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[2].legend(fontsize=7)
    fig.tight_layout()
    save(fig, directory, "gumBenchScale.png", 110)


if __name__ == "__main__":
    plot_csv("gumBenchScale", plot)
