#!/usr/bin/env python3
"""Plots gumBenchReferenceRenderer.csv (of DIR) into gumBenchReferenceRenderer.png next to it:
render time (wall clock) and segments per CPU second against the number of tetrahedra, per
mesh, image size, projection and shader.

    usage: plot_gumBenchReferenceRenderer.py DIR
"""
from bench_plotting import colours, plt, read_rows, run, save


def main(directory):
    rows = read_rows(directory, "gumBenchReferenceRenderer")
    if not rows:
        return 0
    styles = {"SphereDistance": ("-", "s"), "TrefoilTube": ("--", "o"), "HeatSink": (":", "^")}
    palette = colours()
    variants = sorted({(int(r["width"]), r["projection"], r["shader"]) for r in rows})
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11.0, 4.4))
    for vi, (size, projection, shader) in enumerate(variants):
        for mesh, (ls, mk) in styles.items():
            pts = sorted((int(r["cells"]), float(r["render_seconds"]),
                          float(r["segments_per_cpu_second"]))
                         for r in rows if r["mesh"] == mesh and int(r["width"]) == size
                         and r["projection"] == projection and r["shader"] == shader)
            if not pts:
                continue
            label = "%d² %s %s" % (size, projection, shader) if mesh == "SphereDistance" else None
            colour = palette[vi % len(palette)]
            ax1.loglog([p[0] for p in pts], [p[1] for p in pts], color=colour, linestyle=ls,
                       marker=mk, markersize=4, label=label)
            ax2.semilogx([p[0] for p in pts], [p[2] / 1e6 for p in pts], color=colour,
                         linestyle=ls, marker=mk, markersize=4)
    for mesh, (ls, mk) in styles.items():
        ax1.plot([], [], color="black", linestyle=ls, marker=mk, markersize=4, label=mesh)
    ax1.set_xlabel("tetrahedra")
    ax1.set_ylabel("render time, seconds (median)")
    ax1.set_title("gum reference renderer: time per image")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend(fontsize=7, ncol=2)
    ax2.set_xlabel("tetrahedra")
    ax2.set_ylabel("million segments per CPU second")
    ax2.set_title("throughput per CPU second (%s threads)" % rows[0]["threads"])
    ax2.set_ylim(bottom=0)
    ax2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    save(fig, directory, "gumBenchReferenceRenderer.png", dpi=110)
    return 0


if __name__ == "__main__":
    run(main)
