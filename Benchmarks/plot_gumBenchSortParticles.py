#!/usr/bin/env python3
"""Plots gumBenchSortParticles.csv (Benchmarks/gumBenchSortParticles.py) of DIR into
DIR/gumBenchSortParticles.png: memory per occlusion constraint and processor time per
constraint of the visibility sort over the number of separate particle tets. Does nothing when
the CSV is missing.

    usage: plot_gumBenchSortParticles.py DIR
"""

from bench_plotting import plot_csv, plt, save


def plot(rows, directory):
    n = [int(r["n"]) for r in rows]
    k = [max(int(r["constraints"]), 1) for r in rows]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 3.8))
    ax.semilogx(n, [float(r["bytes_per_constraint"]) for r in rows], marker="o")
    ax.set_xlabel("separate tets N")
    ax.set_ylabel("peak memory above Python + VTK / constraint (B)")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title("memory per occlusion constraint")
    bx.semilogx(n, [1e6 * float(r["cpu_s"]) / c for r, c in zip(rows, k)], marker="o")
    bx.set_xlabel("separate tets N")
    bx.set_ylabel("processor time / constraint (us)")
    bx.grid(True, which="both", alpha=0.3)
    bx.set_title("time per occlusion constraint")
    fig.tight_layout()
    save(fig, directory, "gumBenchSortParticles.png", 110)


if __name__ == "__main__":
    plot_csv("gumBenchSortParticles", plot)
