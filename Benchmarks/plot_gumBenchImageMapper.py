#!/usr/bin/env python3
"""Plots gumBenchImageMapper.csv (of DIR) next to it and prints the issue's targets:

* gumBenchImageMapper.png: median frame time against RMS error over the covered pixels (1/255,
  against gum's image-data reference renderer), one panel per volume and transfer function
  (rows: volume, image size, projection), one colour per renderer, each renderer's points (its
  sample distances in voxels, labelled) joined in order of sample distance (ADAPTIVE rows:
  triangles); the Pareto front of each panel drawn in grey;
* gumBenchImageMapper_memory.png: the GPU memory estimate (MiB, all textures) against the same
  error.

Targets (issue 18, narrow tents): at VTK's default sample distance (1 voxel) gum EXACT's RMS
at least 10x lower than VTK's GPU ray caster's at <= 1.2x its frame time; at equal error gum at
least 3x faster (VTK's time is interpolated log-log between its sample distances; where VTK
does not reach gum's error at any distance measured, that is said instead).

    usage: plot_gumBenchImageMapper.py DIR
"""
import math

from bench_plotting import colours, plot_csv, plt, save

TFS = ("smooth", "tent200", "tent1000")


def scenes(rows):
    """(volume, dims, width, projection) in order of appearance."""
    out = []
    for r in rows:
        key = (r["volume"], r["dims"], r["width"], r["projection"])
        if key not in out:
            out.append(key)
    return out


def series(rows, scene, tf, name):
    """[(sample distance, time, rms, memory)] of one renderer in one scene, by distance."""
    return sorted((float(r["sample_distance"]), float(r["median_frame_s"]),
                   float(r["rms_covered"]), float(r["gpu_total_mib"])) for r in rows
                  if (r["volume"], r["dims"], r["width"], r["projection"]) == scene
                  and r["tf"] == tf and r["renderer"] == name)


def pareto(points):
    """The points (x, y) not dominated by another (smaller x and smaller y), by x."""
    front, best = [], math.inf
    for x, y in sorted(points):
        if y < best:
            front.append((x, y))
            best = y
    return front


def panels(rows, column, xlabel, filename, directory, front):
    keys = scenes(rows)
    tfs = [t for t in TFS if any(r["tf"] == t for r in rows)]
    renderers = sorted({r["renderer"] for r in rows})
    palette = dict(zip(renderers, colours() * 3))
    fig, axes = plt.subplots(len(keys), len(tfs), figsize=(4.0 * len(tfs), 3.4 * len(keys)),
                             squeeze=False)
    for i, scene in enumerate(keys):
        for j, tf in enumerate(tfs):
            ax = axes[i][j]
            everything = []
            for name in renderers:
                pts = series(rows, scene, tf, name)
                if not pts:
                    continue
                xs = [p[column] for p in pts]
                ys = [max(p[2], 1e-3) for p in pts]
                everything += list(zip(xs, ys))
                style = ("o-" if name.startswith("vtk") else "^--" if "adaptive" in name
                         else "s-")
                ax.plot(xs, ys, style, color=palette[name], label=name, ms=4, lw=1)
                for p, x, y in zip(pts, xs, ys):
                    ax.annotate("%g" % p[0], (x, y), textcoords="offset points", xytext=(3, 3),
                                fontsize=6)
            if front and everything:
                f = pareto(everything)
                ax.step([p[0] for p in f], [p[1] for p in f], where="post", color="grey",
                        lw=2.5, alpha=0.35, zorder=0)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(xlabel, fontsize=8)
            ax.set_ylabel("RMS error, covered pixels [1/255]", fontsize=8)
            ax.set_title("%s %s, %s, %s², %s" % (scene[0], scene[1], tf, scene[2], scene[3]),
                         fontsize=9)
            ax.axhline(0.5, color="grey", lw=0.6, ls=":")
            ax.grid(True, which="both", lw=0.3)
            ax.tick_params(labelsize=7)
            if i == 0 and j == 0:
                ax.legend(fontsize=7)
    fig.suptitle("image-data mappers against the reference (labels: sample distance in voxels; "
                 "GL: %s; load %s-%s)" % (
                     rows[0].get("gl_renderer", ""),
                     min(rows, key=lambda r: float(r["load_1min"]))["load_1min"],
                     max(rows, key=lambda r: float(r["load_1min"]))["load_1min"]), fontsize=8)
    fig.tight_layout()
    save(fig, directory, filename, 90)


def time_at_error(pts, rms):
    """VTK's frame time at error `rms`, log-log between the two sample distances around it;
    None where no measured distance reaches it."""
    pts = sorted(pts, key=lambda p: -p[0])  # coarse to fine: error falls, time rises
    for a, b in zip(pts, pts[1:]):
        if a[2] >= rms >= b[2] and a[2] > b[2]:
            f = math.log(a[2] / rms) / math.log(a[2] / b[2])
            return math.exp(math.log(a[1]) + f * math.log(b[1] / a[1]))
    if pts and pts[0][2] <= rms:
        return pts[0][1]
    return None


def targets(rows):
    lines = []
    for scene in scenes(rows):
        for tf in ("tent200", "tent1000"):
            vtk = series(rows, scene, tf, "vtk-gpu")
            v1 = [p for p in vtk if p[0] == 1.0]
            for name in ("gum-exact", "gum-fast-2d", "gum-hybrid"):
                g1 = [p for p in series(rows, scene, tf, name) if p[0] == 1.0]
                if not v1 or not g1:
                    continue
                v, g = v1[0], g1[0]
                line = ("%s %s %s² %s, %s, %s: at 1 voxel VTK RMS %.2f in %.3f s, gum RMS %.2f in "
                        "%.3f s: %.1fx lower error (target >= 10) at %.2fx the time (target <= "
                        "1.2)" % (scene[0], scene[1], scene[2], scene[3], tf, name, v[2], v[1],
                                  g[2], g[1], v[2] / max(g[2], 1e-9), g[1] / v[1]))
                t = time_at_error(vtk, g[2])
                if t is None:
                    finest = min(vtk)
                    line += ("; equal error: VTK does not reach %.2f (at %g voxel: RMS %.2f in "
                             "%.3f s, %.1fx gum's time)" % (g[2], finest[0], finest[2],
                                                            finest[1], finest[1] / g[1]))
                else:
                    line += "; equal error: VTK %.3f s, gum %.1fx faster (target >= 3)" % (
                        t, t / g[1])
                lines.append(line)
    return lines


def plot(rows, directory):
    panels(rows, 1, "median frame time [s]", "gumBenchImageMapper.png", directory, True)
    panels(rows, 3, "GPU memory estimate [MiB]", "gumBenchImageMapper_memory.png", directory,
           False)
    for line in targets(rows):
        print(line)


if __name__ == "__main__":
    plot_csv("gumBenchImageMapper", plot)
