#!/usr/bin/env python3
"""Plots gumBenchMapper.csv (of DIR) into gumBenchMapper.png next to it: the Pareto plot of
median frame time against RMS error (1/255, against gum's exact reference renderer), one panel
per transfer function, one colour per renderer, one marker per image size and projection; the
non-dominated points of each scene (nothing of the same scene both faster and more accurate)
are joined by a dashed line.

Where DIR also holds gumBenchMapper_raycast.csv (the tetrahedral ray caster's run), its Pareto
plot goes to gumBenchMapper_raycast.png the same way; gumBenchMapper_raycast_large.csv (its run
at 1 M and 2 M tets) to gumBenchMapper_raycast_large.png and, by processor time per frame,
gumBenchMapper_raycast_large_cpu.png; gumBenchMapper_raycast_table.csv (EXACT against TABLE at 1 M
tets) to gumBenchMapper_raycast_table_cpu.png.

Where DIR also holds gumBenchMapper_scaling.csv (the same benchmark over a ladder of mesh sizes,
see Documentation/benchmarks/README.md), gumBenchMapper_scaling.png shows frame time, sort and
draw time against the number of tetrahedra (log-log, with a line of slope 1 for linear scaling).

Where DIR holds gumBenchMapper_narrow.csv (`--narrow`: gum EXACT against VTK's projected tetra
on the narrow transfer functions of issue 13) and gumBenchMapper_controlpoints.csv
(`--control-points`: EXACT's frame time against the control points every ray crosses),
gumBenchMapper_narrow.png shows time (processor time per frame where the CSV has frame_cpu_s)
against error per transfer function and the cost per ray against the control points crossed.

    usage: plot_gumBenchMapper.py DIR
"""
import math

from bench_plotting import plt, read_rows, run, save

COLOURS = {"gum-exact": "#d62728", "gum-thesis-pt": "#ff7f0e", "gum-fast-2d": "#bcbd22",
           "gum-ray-cast": "#8c564b", "gum-ray-cast-table": "#e377c2",
           "vtk-projected-tetra": "#1f77b4", "vtk-bunyk": "#2ca02c", "vtk-zsweep": "#9467bd"}
MARKERS = {("ortho", 256): "<", ("persp", 256): "v", ("ortho", 512): "o", ("persp", 512): "s",
           ("ortho", 1024): "^", ("persp", 1024): "D"}


def pareto(points):
    """Points (time, error) not dominated by another one, by increasing time."""
    front, best = [], float("inf")
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


def ratios(rows):
    """Per scene, the issue's targets as ratios: gum exact's frame time over VTK projected
    tetra's, VTK projected tetra's RMS error over gum exact's, and the faster of Bunyk / Z
    sweep over gum exact (time), with both errors."""
    scenes = sorted({(r["mesh"], int(r["cells"]), int(r["width"]), r["projection"], r["tf"])
                     for r in rows})
    lines = []
    for sc in scenes:
        by = {r["renderer"]: r for r in rows
              if (r["mesh"], int(r["cells"]), int(r["width"]), r["projection"], r["tf"]) == sc}
        g, pt = by.get("gum-exact"), by.get("vtk-projected-tetra")
        if g is None or pt is None:
            continue
        gt, ge = float(g["frame_median_s"]), float(g["rms_err_255"])
        text = ("%s %d tets %d² %s %s: gum exact %.3f s RMS %.2f; time / PT %.2f, PT RMS / "
                "gum RMS %.1f" % (sc[0], sc[1], sc[2], sc[3], sc[4], gt, ge,
                                  gt / float(pt["frame_median_s"]),
                                  float(pt["rms_err_255"]) / max(ge, 1e-9)))
        gc, pc = float(g.get("frame_cpu_s", "nan")), float(pt.get("frame_cpu_s", "nan"))
        if math.isfinite(gc) and math.isfinite(pc) and pc > 0.0:
            text += "; processor time / PT %.2f (%.3f / %.3f s)" % (gc / pc, gc, pc)
        for name in ("vtk-bunyk", "vtk-zsweep"):
            if name in by:
                ct, ce = float(by[name]["frame_median_s"]), float(by[name]["rms_err_255"])
                text += "; %s / gum time %.1f (RMS %.2f)" % (name[4:], ct / gt, ce)
                # the target: the fastest gum mode at equal or lower error
                best = min((float(r["frame_median_s"]), n) for n, r in by.items()
                           if n.startswith("gum") and float(r["rms_err_255"]) <= ce)
                text += ", fastest gum at <= its RMS: %s, %.1fx" % (best[1], ct / best[0])
        lines.append(text)
    return lines


def plot_frames(directory, name="gumBenchMapper", optional=False, column="frame_median_s"):
    """The Pareto plot of NAME.csv into NAME.png, and the ratios of the issue's targets
    printed; one panel per transfer function, one front per scene (cells, image size,
    projection). column "frame_cpu_s": processor seconds per frame instead of wall seconds,
    into NAME_cpu.png."""
    rows = read_rows(directory, name, optional=optional)
    if not rows:
        return
    if column != "frame_median_s":
        rows = [dict(r, frame_median_s=r[column]) for r in rows if r.get(column)]
        name_png = name + "_cpu"
    else:
        name_png = name
    tfs = [t for t in ("smooth", "sharp") if any(r["tf"] == t for r in rows)]
    fig, axes = plt.subplots(1, len(tfs), figsize=(max(7.5, 6.0 * len(tfs)), 5.0), squeeze=False)
    for ax, tf in zip(axes[0], tfs):
        sel = [r for r in rows if r["tf"] == tf]
        for r in sel:
            t, e = float(r["frame_median_s"]), max(float(r["rms_err_255"]), 1e-2)
            ax.loglog(t, e, linestyle="none", color=COLOURS.get(r["renderer"], "black"),
                      marker=MARKERS.get((r["projection"], int(r["width"])), "x"),
                      markersize=6, alpha=0.85)
        # one front per scene (image size and projection): points of different scenes do
        # not compete
        for scene in sorted({(r["projection"], int(r["width"]), int(r["cells"])) for r in sel}):
            front = pareto([(float(r["frame_median_s"]), max(float(r["rms_err_255"]), 1e-2))
                            for r in sel
                            if (r["projection"], int(r["width"]), int(r["cells"])) == scene])
            ax.loglog([p[0] for p in front], [p[1] for p in front], color="grey",
                      linewidth=0.8, linestyle="--", zorder=0)
        cells = sorted({int(r["cells"]) for r in sel})
        ax.set_title("%s transfer function (%s, %s tets)"
                     % (tf, sel[0]["mesh"], ", ".join("%d k" % (c // 1000) for c in cells)))
        ax.set_xlabel("frame time, s (median, camera turning)" if name_png == name else
                      "processor time per frame, s (median, all threads, camera turning)")
        ax.set_ylabel("RMS error vs exact reference, 1/255")
        ax.grid(True, which="both", alpha=0.3)
    handles = [plt.Line2D([], [], color=c, marker="o", linestyle="none", label=n)
               for n, c in COLOURS.items() if any(r["renderer"] == n for r in rows)]
    handles += [plt.Line2D([], [], color="black", marker=m, linestyle="none",
                           label="%d² %s" % (s, p)) for (p, s), m in MARKERS.items()
                if any(r["projection"] == p and int(r["width"]) == s for r in rows)]
    handles.append(plt.Line2D([], [], color="grey", linestyle="--", label="Pareto front (scene)"))
    axes[0][-1].legend(handles=handles, fontsize=7, loc="best")
    gl = rows[0].get("gl_renderer", "")
    fig.suptitle("Unstructured-grid volume mappers: time against error\nGL_RENDERER: %s" % gl,
                 fontsize=9)
    fig.tight_layout()
    save(fig, directory, name_png + ".png", dpi=110)
    for line in ratios(rows):
        print(line)


def plot_scaling(directory):
    """Frame time (and gum's sort and draw times) against tetrahedra, one line per renderer and
    scene; slopes from the first to the last size printed (1: linear)."""
    rows = read_rows(directory, "gumBenchMapper_scaling", optional=True)
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    scenes = sorted({(r["renderer"], r["projection"], int(r["width"]), r["tf"]) for r in rows})
    for renderer, projection, width, tf in scenes:
        sel = sorted((r for r in rows if (r["renderer"], r["projection"], int(r["width"]),
                                          r["tf"]) == (renderer, projection, width, tf)),
                     key=lambda r: int(r["cells"]))
        cells = [int(r["cells"]) for r in sel]
        series = [("frame_median_s", "-", "frame")]
        if renderer.startswith("gum"):
            series += [("sort_s", ":", "sort"), ("draw_s", "--", "draw")]
        for column, style, what in series:
            values = [float(r[column]) for r in sel]
            if any(v != v for v in values) or len(values) < 2:
                continue
            ax.loglog(cells, values, linestyle=style, marker="o", markersize=4,
                      color=COLOURS.get(renderer, "black"),
                      label="%s %s (%s %d² %s)" % (renderer, what, projection, width, tf))
            slope = (math.log(values[-1]) - math.log(values[0])) / (
                math.log(cells[-1]) - math.log(cells[0]))
            print("scaling %s %s %s %d² %s: %.3f s at %d -> %.3f s at %d tets, slope %.2f"
                  % (renderer, what, projection, width, tf, values[0], cells[0], values[-1],
                     cells[-1], slope))
    c0 = min(int(r["cells"]) for r in rows)
    c1 = max(int(r["cells"]) for r in rows)
    t0 = min(float(r["frame_median_s"]) for r in rows if int(r["cells"]) == c0)
    ax.loglog([c0, c1], [t0, t0 * c1 / c0], color="grey", linewidth=0.8, label="slope 1")
    ax.set_xlabel("tetrahedra")
    ax.set_ylabel("seconds (median of the interleaved frames)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, loc="best")
    ax.set_title("Scaling in tetrahedra (%s); GL_RENDERER: %s"
                 % (rows[0]["mesh"], rows[0].get("gl_renderer", "")), fontsize=8)
    fig.tight_layout()
    save(fig, directory, "gumBenchMapper_scaling.png", dpi=110)


def plot_narrow(directory):
    """Issue 13: EXACT against VTK PT on narrow transfer functions (time, RMS), and the cost of
    EXACT's control-point loop per ray against the control points crossed."""
    rows = read_rows(directory, "gumBenchMapper_narrow", optional=True) or []
    cost = read_rows(directory, "gumBenchMapper_controlpoints", optional=True) or []
    if not rows and not cost:
        return
    fig, axes = plt.subplots(1, 2, figsize=(12.0, 4.8))
    ax = axes[0]
    tfs = sorted({r["tf"] for r in rows})
    shapes = {"ortho": "o", "persp": "s"}
    tf_colour = dict(zip(tfs, ("#d62728", "#2ca02c", "#9467bd", "#8c564b")))
    # processor time per frame where the run recorded it (all threads: llvmpipe's rasteriser
    # threads too), which a loaded machine disturbs far less than wall time
    cpu = bool(rows) and all(math.isfinite(float(r.get("frame_cpu_s", "nan"))) for r in rows)
    column = "frame_cpu_s" if cpu else "frame_median_s"
    for r in rows:
        t, e = float(r[column]), max(float(r["rms_err_255"]), 1e-3)
        filled = r["renderer"] == "gum-exact"
        ax.loglog(t, e, linestyle="none", marker=shapes.get(r["projection"], "x"),
                  markersize=7, color=tf_colour.get(r["tf"], "black"),
                  markerfacecolor=tf_colour.get(r["tf"], "black") if filled else "none")
    ax.axhline(0.5, color="grey", linewidth=0.8, linestyle="--")
    handles = [plt.Line2D([], [], color=c, marker="o", linestyle="none", label=t)
               for t, c in tf_colour.items()]
    handles += [plt.Line2D([], [], color="black", marker="o", linestyle="none",
                           label="gum EXACT (filled)"),
                plt.Line2D([], [], color="black", marker="o", markerfacecolor="none",
                           linestyle="none", label="VTK projected tetra (open)"),
                plt.Line2D([], [], color="grey", linestyle="--", label="RMS 0.5/255")]
    ax.legend(handles=handles, fontsize=7, loc="best")
    if rows:
        ax.set_title("narrow transfer functions (%s, %s tets, %s²; o: ortho, s: persp)" % (
            rows[0]["mesh"], rows[0]["cells"], rows[0]["width"]), fontsize=8)
    ax.set_xlabel("processor time per frame, s (median, interleaved, all threads)" if cpu
                  else "frame time, s (median, interleaved)")
    ax.set_ylabel("RMS error vs exact reference, 1/255")
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[1]
    if cost:
        n = [int(r["control_points"]) for r in cost]
        us = [float(r["us_per_ray"]) for r in cost]
        ax.plot(n, us, marker="o", color="#d62728")
        ax.set_title("EXACT: cost per ray against control points crossed (box, %s tets, %s²)"
                     % (cost[0]["cells"], cost[0]["width"]), fontsize=8)
        for r in cost:
            print("control points %s: %s us per ray, %s us per ray per point beyond the first "
                  "row, RMS %s" % (r["control_points"], r["us_per_ray"],
                                   r["us_per_ray_per_point"], r["rms_err_255"]))
    ax.set_xlabel("control points crossed by every ray")
    ax.set_ylabel("frame time / pixels, us")
    ax.grid(True, alpha=0.3)
    gl = (rows or cost)[0].get("gl_renderer", "")
    fig.suptitle("gum EXACT on narrow transfer functions; GL_RENDERER: %s" % gl, fontsize=9)
    fig.tight_layout()
    save(fig, directory, "gumBenchMapper_narrow.png", dpi=110)
    for line in ratios(rows):
        print(line)


def main(directory):
    plot_frames(directory)
    # the tetrahedral ray caster's run (gumBenchMapper_raycast.csv, its own mesh sizes)
    plot_frames(directory, "gumBenchMapper_raycast", optional=True)
    # its run at 1 M and 2 M tets (few frames on a loaded machine): wall and processor time
    plot_frames(directory, "gumBenchMapper_raycast_large", optional=True)
    plot_frames(directory, "gumBenchMapper_raycast_large", optional=True, column="frame_cpu_s")
    # EXACT against TABLE at 1 M tets, both projections, with Bunyk (processor time)
    plot_frames(directory, "gumBenchMapper_raycast_table", optional=True, column="frame_cpu_s")
    plot_scaling(directory)
    plot_narrow(directory)


if __name__ == "__main__":
    run(main)
