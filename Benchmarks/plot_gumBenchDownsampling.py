#!/usr/bin/env python3
"""Plots gumBenchDownsampling.csv (Benchmarks/gumBenchDownsampling.py) of DIR into
DIR/gumBenchDownsampling.png: input voxels per processor-second of one level per method, size
and type (left; wall-time rates where the CSV has no processor-time column), and how often each method's isosurface component count is the closest to the
original's, at 32 isovalues, one and two levels down (right). Does nothing when the CSV is
missing.

    usage: plot_gumBenchDownsampling.py DIR
"""
from bench_plotting import plt, read_rows, run, save


def main(directory):
    rows = read_rows(directory, "gumBenchDownsampling")
    if not rows:
        return
    timing = [r for r in rows if r["task"] == "time"]
    quality = [r for r in rows if r["task"] == "quality"]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.2))
    methods = sorted({r["method"] for r in timing})
    dtypes = ["uint8", "uint16", "float"]
    markers = {"uint8": "o", "uint16": "s", "float": "^"}
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for mi, m in enumerate(methods):
        for dt in dtypes:
            pts = sorted((int(r["size"]), float(r.get("mvoxels_per_cpu_s") or r["mvoxels_per_s"]))
                         for r in timing if r["method"] == m and r["dtype"] == dt)
            if pts:
                ax.loglog([p[0] ** 3 for p in pts], [p[1] for p in pts], marker=markers[dt],
                          color=colours[mi % len(colours)], label="%s %s" % (m, dt) if dt == "uint8" else None)
    ax.axhline(100, color="grey", linestyle="--", linewidth=1)
    ax.text(ax.get_xlim()[0] * 1.1, 110, "target 100 M/s", fontsize=7, color="grey")
    ax.set_xlabel("input voxels (128^3 .. 512^3; o uint8, s uint16, ^ float)")
    ax.set_ylabel("input M voxels / processor-s (one level, 2 threads, median)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("time per level")
    labels, values = [], []
    for r in quality:
        labels.append("%s L%s\n%s" % (r["volume"], r["levels"], r["method"].replace("gum_", "gum ").replace("vtk_", "vtk ")))
        values.append(int(r["closest_components"]))
    bx.barh(range(len(values)), values, color=[colours[methods.index(r["method"]) % len(colours)]
                                               if r["method"] in methods else "k" for r in quality])
    bx.set_yticks(range(len(values)))
    bx.set_yticklabels(labels, fontsize=5)
    bx.invert_yaxis()
    bx.set_xlabel("isovalues (of 32) where the component count is closest to the original's")
    bx.set_title("topology kept (64^3 uint8)")
    fig.tight_layout()
    save(fig, directory, "gumBenchDownsampling.png", dpi=110)


if __name__ == "__main__":
    run(main)
