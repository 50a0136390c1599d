#!/usr/bin/env python3
"""Plots gumBenchConvexify.csv (Benchmarks/BenchConvexify.cxx) of DIR into
DIR/gumBenchConvexify.png: convexification time (total and TetGen's part) and the share of
imaginary cells, against the number of real cells. Does nothing when the CSV is missing.

    usage: plot_gumBenchConvexify.py DIR
"""
from bench_plotting import colours, plt, read_rows, run, save


def main(directory):
    rows = read_rows(directory, "gumBenchConvexify")
    if not rows:
        return
    rows = [r for r in rows if r["status"] == "ok"]
    meshes = sorted({r["mesh"] for r in rows})
    palette = colours()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    for k, mesh in enumerate(meshes):
        pts = sorted((int(r["cells"]), float(r["seconds"]), float(r["seconds_tetgen"]),
                      float(r["imaginary_percent"])) for r in rows if r["mesh"] == mesh)
        c = palette[k % len(palette)]
        left.loglog([p[0] for p in pts], [p[1] for p in pts], "-o", color=c, markersize=4,
                    label=mesh + " (total)")
        left.loglog([p[0] for p in pts], [p[2] for p in pts], "--", color=c,
                    label=mesh + " (TetGen)")
        right.semilogx([p[0] for p in pts], [p[3] for p in pts], "-o", color=c, markersize=4,
                       label=mesh)
    left.axhline(30.0, color="grey", linewidth=0.8)
    left.text(1.2e4, 33.0, "target for 1 M tets: 30 s", color="grey", fontsize=8)
    left.set_xlabel("real cells")
    left.set_ylabel("seconds (median)")
    left.set_title("gumConvexify: time")
    left.legend(fontsize=7)
    right.set_xlabel("real cells")
    right.set_ylabel("imaginary cells, % of real cells")
    right.set_title("imaginary cells added")
    right.set_ylim(bottom=0)
    right.legend(fontsize=7)
    fig.tight_layout()
    save(fig, directory, "gumBenchConvexify.png", dpi=110)


if __name__ == "__main__":
    run(main)
