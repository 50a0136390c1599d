#!/usr/bin/env python3
"""Plots gumBenchUnshared.csv (Benchmarks/gumBenchUnshared.py) of DIR into
DIR/gumBenchUnshared.png: for each renderer, the unshared mesh's first-frame and later-frame
processor time over its merged twin's, against the number of tets, with the 1.3 target. Does
nothing when the CSV is missing.

    usage: plot_gumBenchUnshared.py DIR
"""

from bench_plotting import colours, plot_csv, plt, save


def plot(rows, directory):
    unshared = [r for r in rows if r["twin"] == "unshared"]
    renderers = sorted({r["renderer"] for r in unshared})
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for ax, (column, title) in zip(axes, (("first_cpu_ratio", "first frame"),
                                          ("frame_cpu_ratio", "later frames (median)"))):
        for colour, name in zip(colours(), renderers):
            rs = sorted((r for r in unshared if r["renderer"] == name), key=lambda r: int(r["cells"]))
            ax.semilogx([int(r["cells"]) for r in rs], [float(r[column]) for r in rs],
                        marker="o", color=colour, label=name)
        ax.axhline(1.3, color="grey", linestyle="--", linewidth=1, label="target 1.3")
        ax.axhline(1.0, color="grey", linewidth=0.5)
        ax.set_xlabel("tets")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("unshared / merged processor time")
    axes[0].legend()
    fig.tight_layout()
    save(fig, directory, "gumBenchUnshared.png", 110)


if __name__ == "__main__":
    plot_csv("gumBenchUnshared", plot)
