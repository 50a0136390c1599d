#!/usr/bin/env python3
"""Plots gumBenchAdaptiveMapper.csv (`Benchmarks/gumBenchAdaptiveTexture.py --mapper`) of DIR
into DIR/gumBenchAdaptiveMapper.png: per volume, the texture memory and the median frame time of
gumPreIntegratedVolumeMapper's TextureMode ADAPTIVE relative to FULL (same run, frames
interleaved), with the issue's targets (memory <= 25 % at 1 % on the half-empty volume, frame
time <= 1.5 x FULL) marked. Does nothing when the CSV is missing.

    usage: plot_gumBenchAdaptiveMapper.py DIR
"""
from bench_plotting import colours, plot_csv, plt, save


def plot(rows, directory):
    volumes = []
    for r in rows:
        if r["volume"] not in volumes:
            volumes.append(r["volume"])
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6))
    c = colours()
    width = 0.8 / len(volumes)
    labels = None
    for i, v in enumerate(volumes):
        sub = [r for r in rows if r["volume"] == v]
        full = [r for r in sub if r["texture_mode"] == "FULL"][0]
        ada = [r for r in sub if r["texture_mode"] == "ADAPTIVE"]
        labels = ["%s %g %%" % (r["lookup"], 100 * float(r["bound_rel"])) for r in ada]
        x = [k + (i - (len(volumes) - 1) / 2) * width for k in range(len(ada))]
        mem = [100 * float(r["ratio_to_full"]) for r in ada]
        time = [float(r["frame_ms_median"]) / float(full["frame_ms_median"]) for r in ada]
        name = "%s %s %s" % (v, full["dims"], full.get("scalar_type", ""))
        axes[0].bar(x, mem, width, color=c[i % len(c)], label=name)
        axes[1].bar(x, time, width, color=c[i % len(c)], label=name)
    for ax in axes:
        ax.set_xticks(range(len(labels)))
        ax.set_xticklabels(labels, fontsize=7)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].axhline(100, color="grey", linewidth=1)
    axes[0].axhline(25, color="red", linewidth=1, linestyle="--")
    axes[0].set_ylabel("texture memory (% of FULL)")
    axes[1].axhline(1.0, color="grey", linewidth=1)
    axes[1].axhline(1.5, color="red", linewidth=1, linestyle="--")
    axes[1].set_ylabel("median frame time / FULL's")
    fig.suptitle("ADAPTIVE against FULL (%s, load %s)" % (rows[0]["renderer"], rows[0]["load"]),
                 fontsize=8)
    fig.tight_layout()
    save(fig, directory, "gumBenchAdaptiveMapper.png", dpi=110)


if __name__ == "__main__":
    plot_csv("gumBenchAdaptiveMapper", plot)
