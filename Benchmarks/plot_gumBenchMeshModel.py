#!/usr/bin/env python3
"""Plots gumBenchMeshModel.csv (Benchmarks/BenchMeshModel.cxx) of DIR into
DIR/gumBenchMeshModel.png: the core mesh model's build time per table against the number of
tetrahedra, per mesh. Does nothing when the CSV is missing.

    usage: plot_gumBenchMeshModel.py DIR
"""
from bench_plotting import colours, plot_csv, plt, save


def plot_mesh_model(rows, directory):
    """Colour = table (stage), line style = mesh; the grey line marks one second."""
    stages = ("generate", "adjacency", "vertex_cells", "face_normals", "orientations_exact",
              "linear_functions")
    styles = {"TrefoilTube": ("-", "o"), "SphereDistance": ("--", "s"), "HeatSink": (":", "^")}
    palette = colours()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    meshes = sorted({r["mesh"] for r in rows})
    for si, stage in enumerate(stages):
        for mesh in meshes:
            pts = sorted((int(r["cells"]), float(r["seconds"])) for r in rows
                         if r["mesh"] == mesh and r["stage"] == stage)
            if pts:
                ls, mk = styles.get(mesh, ("-.", "x"))
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], color=palette[si % len(palette)],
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
    save(fig, directory, "gumBenchMeshModel.png", dpi=120)


if __name__ == "__main__":
    plot_csv("gumBenchMeshModel", plot_mesh_model)
