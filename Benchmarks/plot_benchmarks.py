#!/usr/bin/env python3
"""Plots the foundation's benchmark CSVs (gumBenchMeshModel.csv, gumBenchFiltersVsVTK.csv) of
Documentation/benchmarks/ into PNGs next to them.

    usage: plot_benchmarks.py DIR
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def plot_mesh_model(rows, out):
    """Colour = table (stage), line style = mesh; the grey line marks one second."""
    stages = ("generate", "adjacency", "vertex_cells", "face_normals", "orientations_exact",
              "linear_functions")
    styles = {"TrefoilTube": ("-", "o"), "SphereDistance": ("--", "s"), "HeatSink": (":", "^")}
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    meshes = sorted({r["mesh"] for r in rows})
    for si, stage in enumerate(stages):
        for mesh in meshes:
            pts = sorted((int(r["cells"]), float(r["seconds"])) for r in rows
                         if r["mesh"] == mesh and r["stage"] == stage)
            if pts:
                ls, mk = styles.get(mesh, ("-.", "x"))
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], color=colours[si % len(colours)],
                          linestyle=ls, marker=mk, markersize=4,
                          label=stage if mesh == meshes[0] else None)
    for mesh in meshes:
        ls, mk = styles.get(mesh, ("-.", "x"))
        ax.plot([], [], color="black", linestyle=ls, marker=mk, markersize=4, label=mesh)
    ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_xlabel("tetrahedra")
    ax.set_ylabel("seconds (median)")
    ax.set_title("gum core mesh model: build time per table")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def plot_filters(rows, out):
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
    fig.savefig(out, dpi=120)


def main(d):
    mm = os.path.join(d, "gumBenchMeshModel.csv")
    fv = os.path.join(d, "gumBenchFiltersVsVTK.csv")
    if os.path.exists(mm):
        plot_mesh_model(read(mm), os.path.join(d, "gumBenchMeshModel.png"))
    if os.path.exists(fv):
        plot_filters(read(fv), os.path.join(d, "gumBenchFiltersVsVTK.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "Documentation/benchmarks"))
