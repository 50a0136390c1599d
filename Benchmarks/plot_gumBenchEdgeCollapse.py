#!/usr/bin/env python3
"""Plots gumBenchEdgeCollapse.csv (Benchmarks/BenchEdgeCollapse.cxx) of DIR into
DIR/gumBenchEdgeCollapse.png: boundary Hausdorff distance, largest scalar error at the original
points, image error of a pre-integrated rendering, processor time of the whole call, and gum's
collapses per processor second of the simplification loop alone (with the issue's target of
200 k/s), against the reduction reached, for gum's placements in the greedy order (solid) and
with multiple-choice selection ("_mc", dotted) and vtkUnstructuredGridQuadricDecimation. Does
nothing when the CSV is missing.

    usage: plot_gumBenchEdgeCollapse.py DIR
"""
from bench_plotting import plt, read_rows, run, save

STYLE = {
    "gum_midpoint": ("tab:blue", "o", "-"),
    "gum_best": ("tab:green", "s", "-"),
    "gum_optimal": ("tab:purple", "D", "-"),
    "gum_midpoint_mc": ("tab:cyan", "o", ":"),
    "gum_optimal_mc": ("tab:pink", "D", ":"),
    "vtk_quadric_decimation": ("tab:red", "^", "-"),
}
PANELS = [
    ("hausdorff", "boundary Hausdorff distance / diagonal", True),
    ("scalar_max", "max scalar error at original points / range", True),
    ("image_rms", "image RMS error (1/255), pre-integrated", False),
    ("cpu_seconds", "processor time, whole call (s)", True),
    ("loop_collapses_per_cpu_s", "collapses / loop processor second", True),
]
TARGET = 200000.0  # the target, collapses per second


def main(directory):
    rows = read_rows(directory, "gumBenchEdgeCollapse")
    if not rows:
        return
    meshes = sorted({(r["mesh"], int(r["cells"])) for r in rows}, key=lambda m: (m[0], m[1]))
    fig, axes = plt.subplots(len(PANELS), len(meshes), figsize=(3.6 * len(meshes), 13.5),
                             squeeze=False)
    for col, (mesh, cells) in enumerate(meshes):
        for row, (key, label, log) in enumerate(PANELS):
            ax = axes[row][col]
            for method, (colour, marker, line) in STYLE.items():
                pts = [(float(r["reduction"]), float(r[key])) for r in rows
                       if r["mesh"] == mesh and int(r["cells"]) == cells and r["method"] == method
                       and key in r and float(r[key]) >= 0
                       and not (key == "loop_collapses_per_cpu_s" and float(r[key]) == 0)]
                if not pts:
                    continue
                pts.sort()
                xs, ys = zip(*pts)
                if log:
                    ys = [max(y, 1e-7) for y in ys]
                ax.plot(xs, ys, marker=marker, color=colour, linestyle=line, label=method)
            if key == "loop_collapses_per_cpu_s":
                ax.axhline(TARGET, color="black", linestyle="--", linewidth=0.8,
                           label="target 200 k/s")
                ax.set_ylim(5e3, 4e5)
            if log:
                ax.set_yscale("log")
            ax.grid(True, alpha=0.3)
            if row == 0:
                ax.set_title(f"{mesh}, {cells:,} cells", fontsize=9)
            if col == 0:
                ax.set_ylabel(label, fontsize=8)
            if row == len(PANELS) - 1:
                ax.set_xlabel("reduction of real cells")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Edge collapse: error and time against reduction (all methods in one run, "
                 "same machine; dotted: multiple-choice selection; dashed: the 200 k/s target)")
    fig.tight_layout()
    save(fig, directory, "gumBenchEdgeCollapse.png", dpi=90)


if __name__ == "__main__":
    run(main)
