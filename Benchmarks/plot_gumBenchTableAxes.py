#!/usr/bin/env python3
"""Plots gumBenchTableAxes.csv (pre-integration table error against size and build time,
uniform axes against axes placed on the transfer function) into gumBenchTableAxes.png.

    usage: plot_gumBenchTableAxes.py DIR
"""
from bench_plotting import plt, read_rows, run, save

STYLE = {("exact3d", "uniform"): ("tab:blue", "o", "--", "3D table, uniform axes"),
         ("exact3d", "adapted"): ("tab:blue", "o", "-", "3D table, nodes on the function"),
         ("linear_length2d", "uniform"): ("tab:green", "^", "--", "2D table (Eq. 3.2), uniform"),
         ("linear_length2d", "adapted"): ("tab:green", "^", "-", "2D table, nodes on the function")}


def main(directory):
    rows = read_rows(directory, "gumBenchTableAxes")
    if not rows:
        return
    tfs = list(dict.fromkeys(r["tf"] for r in rows))
    fig, axes = plt.subplots(2, len(tfs), figsize=(4.0 * len(tfs), 7.5), squeeze=False)
    for col, tf in enumerate(tfs):
        for (method, axis), (color, marker, line, label) in STYLE.items():
            sel = sorted((r for r in rows if r["tf"] == tf and r["method"] == method and
                          r["axes"] == axis), key=lambda r: int(r["resolution"]))
            if not sel:
                continue
            n = [int(r["resolution"]) for r in sel]
            axes[0][col].loglog(n, [max(float(r["rms_err_255"]), 1e-3) for r in sel],
                                marker=marker, color=color, linestyle=line, label=label)
            axes[1][col].loglog([max(float(r["seconds"]), 1e-5) for r in sel],
                                [max(float(r["rms_err_255"]), 1e-3) for r in sel],
                                marker=marker, color=color, linestyle=line, label=label)
        axes[0][col].set_xticks([32, 64, 128, 256, 512])
        axes[0][col].set_xticklabels(["32", "64", "128", "256", "512"])
        axes[0][col].minorticks_off()
        axes[0][col].set_title(tf, fontsize=9)
        axes[0][col].set_xlabel("scalar nodes per axis")
        axes[0][col].set_ylabel("RMS |table - exact| (1/255)")
        axes[1][col].set_xlabel("build seconds (median, all cores)")
        axes[1][col].set_ylabel("RMS |table - exact| (1/255)")
        for ax in (axes[0][col], axes[1][col]):
            ax.axhline(1.0, color="black", linewidth=0.7, linestyle=":")
            ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=6)
    fig.suptitle("Pre-integration tables: uniform axes vs nodes where the transfer function "
                 "changes (20 000 random segments, l in [0, 1])", fontsize=10)
    fig.tight_layout()
    save(fig, directory, "gumBenchTableAxes.png", 110)


if __name__ == "__main__":
    run(main)
