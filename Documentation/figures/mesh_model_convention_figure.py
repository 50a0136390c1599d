#!/usr/bin/env python3
"""Documentation/images/mesh-model-convention.png for
Documentation/algorithms/mesh-model.md:
gum's face convention (thesis §3.3): one positively oriented cell with its local vertices,
faces and outward normals, and a face neighbour, drawn from the same face table as
gum/TetMesh.h.

    usage: scripts/with-xvfb.sh /usr/bin/python3 \\
             Documentation/figures/mesh_model_convention_figure.py
    (PYTHONPATH: see README.md)
"""
import numpy as np

from figure_helpers import (FACE_VERTEX, OPPOSITE_VERTEX, orient3d, outward_normal, plt, run,
                            save_figure)
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def fig_mesh_model_convention():
    """One tetrahedron with gum's local numbering, and a face neighbour for a_{t,i}, f_{t,i}."""
    p = [np.array(v, float) for v in ((0, 0, 0), (1, 0, 0), (0.3, 1, 0), (0.4, 0.35, 0.9))]
    assert orient3d(*p) > 0, "t must be positively oriented (gum/VTK orientation)"
    p4 = np.array((0.5, 0.4, -0.8))
    # the neighbour u below face 0 of t, its vertices listed so that the shared face is its face 2
    u = [p[1], p4, p[0], p[2]]
    assert orient3d(*u) > 0
    shared_t = {0, 1, 2}
    t_ids = [0, 1, 2, 3]
    u_ids = [1, 4, 0, 2]  # global point ids of u's local vertices
    a_t = [None] * 4
    f_t = [None] * 4
    for i in range(4):
        gi = {t_ids[k] for k in FACE_VERTEX[i]}
        for j in range(4):
            if gi == {u_ids[k] for k in FACE_VERTEX[j]}:
                a_t[i], f_t[i] = "u", j
    assert a_t[0] == "u" and f_t[0] == 2 and {t_ids[k] for k in FACE_VERTEX[0]} == shared_t

    fig = plt.figure(figsize=(8.0, 5.0))
    face_colors = ["#4c72b0", "#dd8452", "#55a868", "#c44e52"]
    box = dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.85)

    # left: the convention on one cell
    ax = fig.add_axes([0.0, 0.0, 0.52, 0.86], projection="3d")
    for i in range(4):
        tri = [p[k] for k in FACE_VERTEX[i]]
        ax.add_collection3d(Poly3DCollection([tri], facecolor=face_colors[i], alpha=0.16,
                                             edgecolor="k", linewidth=0.8))
        c = sum(tri) / 3.0
        n = outward_normal(p, i)
        ax.quiver(c[0], c[1], c[2], n[0], n[1], n[2], length=0.45, color=face_colors[i],
                  linewidth=2.0, arrow_length_ratio=0.22)
        ax.scatter(*c, color=face_colors[i], s=10)
        tip = c + 0.58 * n
        ax.text(tip[0], tip[1], tip[2], "face %d\n(%d,%d,%d)" % ((i,) + FACE_VERTEX[i]),
                color=face_colors[i], fontsize=9, ha="center", va="center", weight="bold",
                bbox=box)
    offsets = [(-0.07, -0.07, -0.06), (0.07, -0.05, -0.06), (0.04, 0.08, -0.06),
               (0.0, 0.0, 0.08)]
    for k in range(4):
        q = p[k] + np.array(offsets[k])
        ax.scatter(*p[k], color="k", s=16)
        ax.text(q[0], q[1], q[2], "%d" % k, fontsize=14, weight="bold", ha="center",
                va="center")
    ax.set_xlim(-0.3, 1.2)
    ax.set_ylim(-0.3, 1.2)
    ax.set_zlim(-0.45, 1.05)
    ax.view_init(elev=24, azim=-118)
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    fig.text(0.26, 0.975, "one cell t (positively oriented)", ha="center", va="top",
             fontsize=11, weight="bold")
    fig.text(0.26, 0.925, "face i = local vertices (i, i+1, i+2) mod 4, opposite (i+3) mod 4,\n"
             "so vertex i lies in face i; arrows: outward normals n$_{t,i}$",
             ha="center", va="top", fontsize=9)

    # right: a face neighbour
    ax2 = fig.add_axes([0.52, 0.30, 0.48, 0.56], projection="3d")
    for i in range(4):
        tri = [p[k] for k in FACE_VERTEX[i]]
        ax2.add_collection3d(Poly3DCollection([tri], facecolor="#4c72b0",
                                              alpha=0.5 if i == 0 else 0.12,
                                              edgecolor="k", linewidth=0.6))
        if i != 2:
            tri_u = [u[k] for k in FACE_VERTEX[i]]
            ax2.add_collection3d(Poly3DCollection([tri_u], facecolor="#dd8452", alpha=0.16,
                                                  edgecolor="k", linewidth=0.6))
    pts = p + [p4]
    label_off = [(-0.1, -0.06, 0.0), (0.1, -0.02, 0.0), (0.06, 0.1, 0.0), (0.0, 0.0, 0.1),
                 (0.0, 0.0, -0.12)]
    for k, q in enumerate(pts):
        o = q + np.array(label_off[k])
        ax2.text(o[0], o[1], o[2], "p%d" % k, fontsize=10, ha="center", va="center")
    ax2.text(0.9, 0.0, 0.75, "t", color="#27466f", fontsize=15, weight="bold")
    ax2.text(0.9, 0.0, -0.7, "u", color="#9a4d16", fontsize=15, weight="bold")
    ax2.set_xlim(-0.15, 1.05)
    ax2.set_ylim(-0.15, 1.05)
    ax2.set_zlim(-0.85, 0.95)
    ax2.view_init(elev=14, azim=-72)
    ax2.set_box_aspect((1, 1, 1.4))
    ax2.set_axis_off()
    fig.text(0.76, 0.975, "a face neighbour", ha="center", va="top", fontsize=11,
             weight="bold")
    fig.text(0.76, 0.925, "t = (p0, p1, p2, p3),  u = (p1, p4, p0, p2)\n"
             "shared triangle p0 p1 p2 = face 0 of t = face 2 of u:\n"
             "a$_{t,0}$ = u, f$_{t,0}$ = 2;   a$_{u,2}$ = t, f$_{u,2}$ = 0",
             ha="center", va="top", fontsize=9)

    rows = [["%d" % i, "%d %d %d" % FACE_VERTEX[i], "%d" % OPPOSITE_VERTEX[i],
             "%s" % (a_t[i] if a_t[i] else "none (-1)"),
             "%s" % (f_t[i] if f_t[i] is not None else "-")] for i in range(4)]
    tax = fig.add_axes([0.55, 0.02, 0.43, 0.26])
    tax.set_axis_off()
    tab = tax.table(cellText=rows, colLabels=["face i of t", "vertices", "opposite",
                                              "a$_{t,i}$", "f$_{t,i}$"],
                    loc="center", cellLoc="center")
    tab.auto_set_font_size(False)
    tab.set_fontsize(9)
    tab.scale(1.0, 1.15)
    return save_figure(fig, "mesh-model-convention.png")


if __name__ == "__main__":
    run(fig_mesh_model_convention)
