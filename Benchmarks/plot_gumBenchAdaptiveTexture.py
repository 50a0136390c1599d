#!/usr/bin/env python3
"""Plots gumBenchAdaptiveTexture.csv (Benchmarks/gumBenchAdaptiveTexture.py) of DIR into
DIR/gumBenchAdaptiveTexture.png: memory (relative to the full texture at the input's type)
against the L-infinity bound, one panel per volume, for gum's adaptive texture (block sizes 9
and 17) and OpenVDB's tolerance-pruned tree; the 25 % target at a 1 % bound marked. Does nothing
when the CSV is missing.

    usage: plot_gumBenchAdaptiveTexture.py DIR
"""
from bench_plotting import colours, plot_csv, plt, save


def plot(rows, directory):
    volumes = []
    for r in rows:
        if r["volume"] not in volumes:
            volumes.append(r["volume"])
    fig, axes = plt.subplots(1, len(volumes), figsize=(4.2 * len(volumes), 3.8), squeeze=False)
    c = colours()
    for ax, v in zip(axes[0], volumes):
        sub = [r for r in rows if r["volume"] == v]
        series = sorted({(r["method"], r["block_size"]) for r in sub if r["method"] != "full"})
        for i, (m, b) in enumerate(series):
            pts = sorted((100 * float(r["bound_rel"]), 100 * float(r["ratio_to_full"])) for r in sub
                         if r["method"] == m and r["block_size"] == b)
            label = "gum adaptive, b = %s" % b if m == "adaptive" else "OpenVDB pruned tree"
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker="o", color=c[i % len(c)],
                      label=label)
        ax.axhline(100, color="grey", linewidth=1)
        ax.text(0.3, 105, "full texture", fontsize=7, color="grey")
        if sub and float(sub[0]["empty_fraction"]) >= 0.5:
            ax.plot([1], [25], marker="*", color="red", markersize=10, linestyle="none",
                    label="target: <= 25 % at 1 %")
        ax.set_title("%s %s %s (empty %.0f %%)" % (v, sub[0]["dims"], sub[0]["dtype"],
                                                  100 * float(sub[0]["empty_fraction"])), fontsize=8)
        ax.set_xlabel("L-inf bound (% of range)")
        ax.set_ylabel("memory (% of the full texture)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, directory, "gumBenchAdaptiveTexture.png", dpi=110)


if __name__ == "__main__":
    plot_csv("gumBenchAdaptiveTexture", plot)
