#!/usr/bin/env python3
"""Plots gumBenchFiltersVsVTK.csv (Benchmarks/BenchFiltersVsVTK.cxx) of DIR into
DIR/gumBenchFiltersVsVTK.png: time of gum's filters (adjacency, tetrahedralize, clean) against
what a VTK user picks instead, same run and data. Does nothing when the CSV is missing.

    usage: plot_gumBenchFiltersVsVTK.py DIR
"""
from bench_plotting import plot_csv, plt, save


def plot_filters(rows, directory):
    tasks = ["adjacency", "tetrahedralize", "clean"]
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
    for ax, task in zip(axes, tasks):
        for method in sorted({r["method"] for r in rows if r["task"] == task}):
            sel = [r for r in rows if r["task"] == task and r["method"] == method]
            pts = sorted((int(r["cells"]), float(r["seconds"])) for r in sel)
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker="o", label=method)
        ax.set_title(task)
        ax.set_xlabel("output tetrahedra")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("seconds (median)")
    fig.suptitle("gum filters vs. what a VTK user picks instead (same run, same data)")
    fig.tight_layout()
    save(fig, directory, "gumBenchFiltersVsVTK.png", dpi=120)


if __name__ == "__main__":
    plot_csv("gumBenchFiltersVsVTK", plot_filters)
