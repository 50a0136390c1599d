#!/usr/bin/env python3
"""Plots gumBenchVisibilitySort.csv (Documentation/benchmarks/) into PNGs next to it:
  gumBenchVisibilitySort_time.png        sort time against mesh size, per method (convex mesh),
                                         with VTK's vtkCellCenterDepthSort, and phase split
                                         (timing rows of gumBenchVisibilitySort_long.csv, the
                                         long run, are added when that file exists)
  gumBenchVisibilitySort_violations.png  share of pixels composited in a wrong order, per mesh
                                         and method (100 viewpoints, perspective and parallel)

    usage: plot_gumBenchVisibilitySort.py DIR
"""
from bench_plotting import plt, read_rows, run, save

NAME = "gumBenchVisibilitySort"


def number(row, key):
    value = row.get(key, "")
    return float(value) if value not in ("", None) else 0.0


def plot_time(rows, directory):
    timing = [r for r in rows if r["section"] == "timing" and r["projection"] == "perspective"]
    fig, axes = plt.subplots(1, 2, figsize=(11.5, 4.2))
    ax = axes[0]
    methods = ["MPVO-BFS", "MPVO-DFS", "MPVOC", "MPVONC", "MPVONCC", "Centroid",
               "vtkCellCenterDepthSort", "gumVisibilitySort (MPVOC via vtkVisibilitySort)"]
    for method in methods:
        pts = sorted((int(r["cells"]), number(r, "total_s")) for r in timing
                     if r["mesh"] == "SphereDistance" and r["method"] == method)
        if pts:
            style = "--" if "vtk" in method.lower() and "gum" not in method else "-"
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker="o", linestyle=style,
                      label=method.replace(" (MPVOC via vtkVisibilitySort)", " (VTK API)"))
    cells = sorted({int(r["cells"]) for r in timing if r["mesh"] == "SphereDistance"})
    if cells:
        ax.loglog(cells, [c / 1e7 for c in cells], color="grey", linewidth=0.8, linestyle=":",
                  label="10 M tets/s")
    ax.set_xlabel("tetrahedra (convex sphere-distance mesh)")
    ax.set_ylabel("seconds per sort (median, phase I cached)")
    ax.set_title("sort time, perspective")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6)

    # phase split per mesh for MPVOC and MPVONC at the largest common size
    ax = axes[1]
    bars = []
    for mesh in ("SphereDistance", "TrefoilTube", "HeatSink"):
        sel = [r for r in timing if r["mesh"] == mesh]
        if not sel:
            continue
        n = max(int(r["cells"]) for r in sel)
        for method in ("MPVOC", "MPVONC"):
            row = [r for r in sel if int(r["cells"]) == n and r["method"] == method]
            if row:
                r = row[0]
                bars.append(("%s\n%s\n%dk" % (method, mesh, n // 1000), number(r, "phase2_s"),
                             number(r, "occlusion_s"), number(r, "phase3_s")))
    x = range(len(bars))
    p2 = [b[1] for b in bars]
    oc = [b[2] for b in bars]
    p3 = [b[3] for b in bars]
    ax.bar(x, p2, label="phase II (behind relations)")
    ax.bar(x, oc, bottom=p2, label="occlusion constraints")
    ax.bar(x, p3, bottom=[a + b for a, b in zip(p2, oc)], label="phase III (search)")
    ax.set_xticks(list(x))
    ax.set_xticklabels([b[0] for b in bars], fontsize=6)
    ax.tick_params(axis="x", length=0)
    ax.set_ylabel("seconds (median)")
    ax.set_title("where the time goes")
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, directory, NAME + "_time.png", dpi=120)


def plot_violations(rows, directory):
    viol = [r for r in rows if r["section"] == "violations"]
    meshes = []
    for r in viol:
        if r["mesh"] not in meshes:
            meshes.append(r["mesh"])
    methods = []
    for r in viol:
        if r["method"] not in methods:
            methods.append(r["method"])
    fig, axes = plt.subplots(2, 1, figsize=(12, 7), sharex=True)
    width = 0.8 / max(1, len(methods))
    for ax, projection in zip(axes, ("perspective", "parallel")):
        for k, method in enumerate(methods):
            xs, ys = [], []
            for i, mesh in enumerate(meshes):
                row = [r for r in viol if r["mesh"] == mesh and r["method"] == method
                       and r["projection"] == projection]
                if row:
                    xs.append(i + (k - len(methods) / 2.0) * width + width / 2)
                    ys.append(100.0 * number(row[0], "violation_rate"))
            ax.bar(xs, ys, width=width, label=method)
        ax.set_ylabel("% of covered pixels wrong")
        ax.set_title("violation rate, %s (100 random viewpoints; cyclic clusters exempt)"
                     % projection)
        ax.grid(True, axis="y", alpha=0.3)
    axes[1].set_xticks(range(len(meshes)))
    axes[1].set_xticklabels(meshes, fontsize=7, rotation=15)
    axes[0].legend(fontsize=6, ncol=3)
    fig.tight_layout()
    save(fig, directory, NAME + "_violations.png", dpi=120)


def main(directory):
    rows = read_rows(directory, NAME)
    if not rows:
        return
    # the long run (gumBenchVisibilitySort 3 5000000 0: 2-5 M tets, 1 M non-convex), when there
    timing_rows = rows + (read_rows(directory, NAME + "_long", optional=True) or [])
    plot_time(timing_rows, directory)
    plot_violations(rows, directory)


if __name__ == "__main__":
    run(main)
