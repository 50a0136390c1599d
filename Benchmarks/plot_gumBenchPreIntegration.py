#!/usr/bin/env python3
"""Plots gumBenchPreIntegration.csv (table build time against table error) of a benchmark
directory into gumBenchPreIntegration.png next to it. Does nothing when the CSV is missing.

    usage: plot_gumBenchPreIntegration.py DIR
"""
from bench_plotting import plt, read_rows, run, save

STYLE = {
    "exact3d": ("tab:blue", "o", "gum exact 3D"),
    "vtk_incremental": ("tab:red", "s", "VTK incremental (default)"),
    "vtk_direct": ("tab:orange", "D", "VTK direct"),
    "exact2d": ("tab:green", "^", "gum exact 2D (l = lMax/2)"),
    "linear_length2d": ("tab:olive", "v", "gum 2D linear-in-l (Eq. 3.2)"),
    "integral": ("tab:purple", "P", "gum integral functions (Eq. 2.10-2.12)"),
    "integral_attenuated": ("tab:pink", "X", "gum integral functions, attenuated"),
    "local_update_mid": ("tab:cyan", "<", "gum local update, middle 5 %"),
    "local_update_end": ("tab:gray", ">", "gum local update, last 5 %"),
}


def is_5pct(r):
    return not r["method"].startswith("local_update") or \
        abs(float(r.get("edit_width") or 0.05) - 0.05) < 1e-9


def main(directory):
    rows = read_rows(directory, "gumBenchPreIntegration")
    if not rows:
        return
    tfs = sorted({r["tf"] for r in rows}, key=lambda t: (t != "smooth", t))
    fig, axes = plt.subplots(1, len(tfs) + 2, figsize=(5.5 * (len(tfs) + 2), 5.0))
    for ax, tf in zip(axes, tfs):
        for method, (color, marker, label) in STYLE.items():
            sel = [r for r in rows if r["tf"] == tf and r["method"] == method and
                   r["lookup"] == "linear" and is_5pct(r)]
            if not sel:
                continue
            sel.sort(key=lambda r: int(r["entries"]))
            x = [max(float(r["seconds"]), 1e-6) for r in sel]
            y = [max(float(r["max_err_255"]), 1e-3) for r in sel]
            ax.loglog(x, y, marker=marker, color=color, label=label, linewidth=1)
            for r, xi, yi in zip(sel, x, y):
                size = r["resolution"] if r["length_resolution"] == "1" else \
                    "%s²×%s" % (r["resolution"], r["length_resolution"])
                ax.annotate(size, (xi, yi), fontsize=5, xytext=(2, 2),
                            textcoords="offset points", color=color)
        ax.axhline(1.0, color="black", linewidth=0.8, linestyle="--")
        ax.text(ax.get_xlim()[0], 1.05, " 1/255", fontsize=7)
        ax.set_xlabel("build seconds (median; gum on all cores, VTK on one)")
        ax.set_ylabel("max |table - exact| over RGBA, in 1/255 (trilinear lookup)")
        ax.set_title("transfer function '%s'" % tf)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6, loc="lower left")
    # build time against table size: gum exact vs VTK
    ax = axes[-2]
    for method in ("exact3d", "vtk_incremental", "vtk_direct"):
        color, marker, label = STYLE[method]
        sel = sorted((r for r in rows if r["tf"] == "smooth" and r["method"] == method and
                      r["lookup"] == "linear"), key=lambda r: int(r["entries"]))
        if sel:
            ax.loglog([int(r["entries"]) for r in sel], [float(r["seconds"]) for r in sel],
                      marker=marker, color=color, label=label)
    ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_xlabel("table entries (N² × Nl)")
    ax.set_ylabel("build seconds (median)")
    ax.set_title("3D tables, 'smooth': build time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    # local updates: time relative to a rebuild against the edit's width
    ax = axes[-1]
    for method, where in (("local_update_end", "top end [1 - w, 1]"),
                          ("local_update_mid", "middle [0.5 - w/2, 0.5 + w/2]")):
        color = STYLE[method][0]
        sel = sorted((r for r in rows if r["tf"] == "smooth" and r["method"] == method and
                      r["resolution"] == "128" and r["length_resolution"] == "64" and
                      float(r.get("rebuild_cpu_seconds") or 0) > 0),
                     key=lambda r: float(r["edit_width"]))
        if not sel:
            continue
        w = [100 * float(r["edit_width"]) for r in sel]
        ax.plot(w, [float(r["cpu_seconds"]) / float(r["rebuild_cpu_seconds"]) for r in sel],
                marker="o", color=color, label="update CPU time / rebuild CPU time, " + where)
        ax.plot(w, [float(r["updated"]) for r in sel], marker="x", linestyle="--",
                color=color, label="entries updated / all, " + where)
    ax.set_xlabel("width of the edited sub-range, % of the scalar range")
    ax.set_ylabel("fraction of a full rebuild")
    ax.set_title("local update, exact 128² × 64, 'smooth'")
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6)
    fig.tight_layout()
    save(fig, directory, "gumBenchPreIntegration.png", dpi=110)


if __name__ == "__main__":
    run(main)
