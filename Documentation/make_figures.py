#!/usr/bin/env python3
"""Renders the figures of the algorithm pages (Documentation/algorithms/*.md) into
Documentation/images/*.png.

Every number printed in a figure is computed here from gum's own filters (or, where the filters
do not expose a quantity, from a few lines of plain Python that say so), so the pictures stay
honest when the code changes: rerun this script after changing an algorithm.

    usage (from the repository root, with gum built in /work/build):
      PYTHONPATH=/work/build/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \
        scripts/with-xvfb.sh /usr/bin/python3 Documentation/make_figures.py [NAME ...]

NAME is one of the figure names below (default: all of them). VTK renders offscreen but Debian's
VTK still needs an X display, hence with-xvfb.sh.
"""
import math
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from vtkmodules.vtkCommonCore import vtkLogger, vtkLookupTable, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import (vtkCellArray, vtkDataObject, vtkPlane,  # noqa: E402
                                           vtkPolyData, vtkStructuredGrid)
from vtkmodules.vtkFiltersCore import (vtkExtractEdges, vtkPolyDataConnectivityFilter,  # noqa: E402
                                       vtkThreshold, vtkTubeFilter)
from vtkmodules.vtkFiltersExtraction import vtkExtractGeometry  # noqa: E402
from vtkmodules.vtkFiltersGeneral import vtkShrinkFilter  # noqa: E402
from vtkmodules.vtkFiltersGeometry import (vtkDataSetSurfaceFilter,  # noqa: E402
                                           vtkGeometryFilter)
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkActor, vtkDataSetMapper,  # noqa: E402
                                         vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkTextActor, vtkWindowToImageFilter)
from vtkmodules.util import numpy_support  # noqa: E402
import vtkmodules.vtkRenderingFreeType  # noqa: E402,F401  (text actors)
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401  (OpenGL factory overrides)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: E402,F401

import gum  # noqa: E402

vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_WARNING)

HERE = os.path.dirname(os.path.abspath(__file__))
IMAGES = os.path.join(HERE, "images")
MAX_BYTES = 150 * 1024

# gum's face convention (gum/TetMesh.h, thesis §3.3): face i = local vertices (i, i+1, i+2) mod 4
FACE_VERTEX = [(0, 1, 2), (1, 2, 3), (2, 3, 0), (3, 0, 1)]
OPPOSITE_VERTEX = [3, 0, 1, 2]


# ---- helpers ------------------------------------------------------------------------------------

def orient3d(a, b, c, d):
    """Floating-point det(b - a, c - a, d - a) (the figures use well-shaped cells only)."""
    return float(np.dot(np.cross(np.subtract(b, a), np.subtract(c, a)), np.subtract(d, a)))


def outward_normal(p, i):
    """Outward unit normal of face i of the tet p[0..3], decided as gum does: away from the
    opposite vertex."""
    a, b, c = (np.asarray(p[k], float) for k in FACE_VERTEX[i])
    n = np.cross(b - a, c - a)
    if np.dot(n, np.asarray(p[OPPOSITE_VERTEX[i]], float) - a) > 0:
        n = -n
    return n / np.linalg.norm(n)


def field(ds, name):
    a = ds.GetFieldData().GetArray(name)
    return None if a is None else int(a.GetValue(0))


def make_window(width, height):
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(width, height)
    win.SetMultiSamples(8)
    return win


def add_renderer(win, viewport, background=(1.0, 1.0, 1.0)):
    ren = vtkRenderer()
    ren.SetViewport(*viewport)
    ren.SetBackground(*background)
    win.AddRenderer(ren)
    return ren


def add_text(ren, text, x=8, y=8, size=15, color=(0.1, 0.1, 0.1), top=False, bold=False):
    t = vtkTextActor()
    t.SetInput(text)
    p = t.GetTextProperty()
    p.SetFontSize(size)
    p.SetColor(*color)
    p.SetBold(bold)
    if top:
        p.SetVerticalJustificationToTop()
    # pixels from the lower-left corner of the renderer's own viewport
    t.GetPositionCoordinate().SetCoordinateSystemToViewport()
    t.GetPositionCoordinate().SetValue(x, y)
    ren.AddActor2D(t)
    return t


def add_text_top(ren, win, text, size=15, bold=True):
    """Title in the upper-left corner of a renderer's viewport."""
    w, h = win.GetSize()
    v = ren.GetViewport()
    return add_text(ren, text, x=8, y=int((v[3] - v[1]) * h) - 8, size=size, top=True, bold=bold)


def category_lut(n, seed=7):
    """A lookup table of n well-separated colours, for ids."""
    rng = np.random.default_rng(seed)
    cmap = plt.get_cmap("tab20")
    order = rng.permutation(max(n, 1))
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(n)
    lut.SetTableRange(0, n - 1)
    for k in range(n):
        r, g, b, _ = cmap((order[k] % 20) / 19.0)
        lut.SetTableValue(k, r, g, b, 1.0)
    lut.Build()
    return lut


def colormap_lut(name="viridis", lo=0.0, hi=1.0, n=256):
    cmap = plt.get_cmap(name)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(n)
    lut.SetTableRange(lo, hi)
    for k in range(n):
        r, g, b, _ = cmap(k / (n - 1))
        lut.SetTableValue(k, r, g, b, 1.0)
    lut.Build()
    return lut


def save_window(win, name):
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    path = os.path.join(IMAGES, name)
    w = vtkPNGWriter()
    w.SetCompressionLevel(9)
    w.SetFileName(path)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    shrink_png(path)
    return path


def window_to_array(win):
    """The rendered window as an (h, w, 3) uint8 array (for matplotlib compositions)."""
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    img = grab.GetOutput()
    w, h, _ = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.flipud(a[:, :, :3])


def save_figure(fig, name):
    path = os.path.join(IMAGES, name)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    shrink_png(path)
    return path


def shrink_png(path):
    """Keeps a PNG under MAX_BYTES: re-encodes it with a 256-colour palette when it is larger
    (renderings with smooth shading compress badly)."""
    if os.path.getsize(path) <= MAX_BYTES:
        return
    from PIL import Image
    img = Image.open(path).convert("RGB")
    img.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        path, optimize=True)


def surface_actor(data, color=None, opacity=1.0, scalars=None, lut=None, cell_scalars=False,
                  edges=False, edge_color=(0.15, 0.15, 0.15)):
    surf = vtkDataSetSurfaceFilter()
    surf.SetInputData(data)
    m = vtkPolyDataMapper()
    m.SetInputConnection(surf.GetOutputPort())
    if scalars:
        m.ScalarVisibilityOn()
        if cell_scalars:
            m.SetScalarModeToUseCellFieldData()
        else:
            m.SetScalarModeToUsePointFieldData()
        m.SelectColorArray(scalars)
        if lut is not None:
            m.SetLookupTable(lut)
            m.UseLookupTableScalarRangeOn()
    else:
        m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    if color is not None:
        a.GetProperty().SetColor(*color)
    a.GetProperty().SetOpacity(opacity)
    if edges:
        a.GetProperty().EdgeVisibilityOn()
        a.GetProperty().SetEdgeColor(*edge_color)
        a.GetProperty().SetLineWidth(0.6)
    return a


def mesh_source(kind, cells, jitter=0.0, seed=1):
    s = gum.gumMeshSource()
    s.SetMeshType(kind)
    s.SetTargetNumberOfCells(cells)
    s.SetJitter(jitter)
    s.SetSeed(seed)
    s.Update()
    return s


def convexified(kind, cells):
    """gumConvexify on a generated mesh (mesh_source); exits when it fails."""
    conv = gum.gumConvexify()
    # (the data, not the port: the source object is not kept alive here)
    conv.SetInputData(mesh_source(kind, cells).GetOutput())
    conv.Update()
    if not conv.GetConvexified():
        sys.exit("convexification failed")
    return conv


def imaginary_part(grid, imaginary):
    """The real (imaginary = 0) or imaginary (1) cells of a convexified grid."""
    t = vtkThreshold()
    t.SetInputData(grid)
    t.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "Imaginary")
    t.SetLowerThreshold(imaginary - 0.5)
    t.SetUpperThreshold(imaginary + 0.5)
    t.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
    t.Update()
    return t.GetOutput()


def set_camera(ren, position, focal, up=(0, 0, 1), zoom=1.0):
    cam = ren.GetActiveCamera()
    cam.SetPosition(*position)
    cam.SetFocalPoint(*focal)
    cam.SetViewUp(*up)
    ren.ResetCamera()
    cam.Zoom(zoom)


# ---- mesh-model-convention.png ------------------------------------------------------------------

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


# ---- tetrahedralize.png -------------------------------------------------------------------------

def curved_block(nx=4, ny=3, nz=3):
    """A curvilinear block of (nx-1) x (ny-1) x (nz-1) hexahedra: a bent, sheared slab."""
    sg = vtkStructuredGrid()
    sg.SetDimensions(nx, ny, nz)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                a = 0.7 * i / (nx - 1)  # bend around the z axis
                r = 2.5 + 0.9 * j
                pts.InsertNextPoint(r * math.sin(a), r * math.cos(a) - 2.5, 0.9 * k + 0.1 * i)
    sg.SetPoints(pts)
    return sg


def fig_tetrahedralize():
    block = curved_block()
    nhex = block.GetNumberOfCells()
    win = make_window(800, 420)
    panels = []
    for col, (mode, label) in enumerate(((gum.gumTetrahedralize.FIVE_TETS, "FIVE_TETS"),
                                         (gum.gumTetrahedralize.SIX_TETS, "SIX_TETS"))):
        f = gum.gumTetrahedralize()
        f.SetInputData(block)
        f.SetHexSplit(mode)
        f.Update()
        tets = f.GetOutput()
        props = gum.gumMeshProperties()
        props.SetInputData(tets)
        props.ComputeGradientsOff()
        props.Update()
        ren = add_renderer(win, (0.5 * col, 0.0, 0.5 * (col + 1), 1.0))
        shrink = vtkShrinkFilter()
        shrink.SetInputData(tets)
        shrink.SetShrinkFactor(0.8)
        shrink.Update()
        lut = category_lut(nhex)
        m = vtkDataSetMapper()
        m.SetInputConnection(shrink.GetOutputPort())
        m.SetScalarModeToUseCellFieldData()
        m.SelectColorArray("gumOriginalCellId")
        m.SetLookupTable(lut)
        m.UseLookupTableScalarRangeOn()
        m.ScalarVisibilityOn()
        a = vtkActor()
        a.SetMapper(m)
        a.GetProperty().SetAmbient(0.25)
        ren.AddActor(a)
        # the (unshrunk) edges of the boundary triangles: the chosen face diagonals
        geo = vtkGeometryFilter()
        geo.SetInputData(tets)
        edges = vtkExtractEdges()
        edges.SetInputConnection(geo.GetOutputPort())
        em = vtkPolyDataMapper()
        em.SetInputConnection(edges.GetOutputPort())
        em.ScalarVisibilityOff()
        ea = vtkActor()
        ea.SetMapper(em)
        ea.GetProperty().SetColor(0.1, 0.1, 0.1)
        ea.GetProperty().SetOpacity(0.55)
        ea.GetProperty().SetLineWidth(1.0)
        ren.AddActor(ea)
        panels.append((ren, label, tets.GetNumberOfCells(), props.GetNumberOfBoundaryFaces(),
                       props.GetIsConvex(), field(tets, "gumReorientedCells")))
    for ren, label, nt, nbf, convex, reoriented in panels:
        set_camera(ren, (3.0, -6.0, 6.0), (1.2, 0.3, 1.0), zoom=1.2)
        add_text_top(ren, win, "%s: %d hexahedra -> %d tets" % (label, nhex, nt))
        add_text(ren, "alternating 5-tet split (structured only)" if label == "FIVE_TETS" else
                 "global-id rule (as for unstructured hexahedra)", y=380, size=13)
        add_text(ren, "%d boundary triangles (no cracks), %d reoriented" %
                 (nbf, reoriented), size=13)
    win.Render()
    # both panels share one camera so the splits can be compared face by face
    panels[1][0].SetActiveCamera(panels[0][0].GetActiveCamera())
    expected_boundary = 2 * 2 * (3 * 2 + 3 * 2 + 2 * 2)  # 2 triangles per boundary quad
    for _, label, _, nbf, _, _ in panels:
        assert nbf == expected_boundary, (label, nbf)
    return save_window(win, "tetrahedralize.png")


# ---- clean.png ----------------------------------------------------------------------------------

def normalised_volume(ug):
    """q = 6 sqrt(2) |V| / L_max^3 per cell (gum/CleanTetrahedra.h), computed here in numpy."""
    pts = numpy_support.vtk_to_numpy(ug.GetPoints().GetData()).astype(float)
    conn = numpy_support.vtk_to_numpy(ug.GetCells().GetConnectivityArray()).reshape(-1, 4)
    p = pts[conn]
    e = [p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0], p[:, 2] - p[:, 1],
         p[:, 3] - p[:, 1], p[:, 3] - p[:, 2]]
    lmax = np.sqrt(np.max([np.einsum("ij,ij->i", v, v) for v in e], axis=0))
    det = np.einsum("ij,ij->i", np.cross(e[0], e[1]), e[2])
    return math.sqrt(2.0) * np.abs(det) / lmax ** 3


def clean(data, **kw):
    c = gum.gumCleanTetrahedra()
    c.SetInputData(data)
    for k, v in kw.items():
        getattr(c, "Set" + k)(v)
    c.Update()
    return c.GetOutput()


def hole_triangles(boundary, box=1.0):
    """The triangles of a boundary surface (port 1 of gumMeshProperties) that are not on the
    faces of the cube [-box, box]^3: the surfaces of holes inside the mesh."""
    pts = numpy_support.vtk_to_numpy(boundary.GetPoints().GetData())
    tris = numpy_support.vtk_to_numpy(boundary.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    on_face = np.zeros(len(tris), bool)
    for axis in range(3):
        for side in (-box, box):
            on_face |= np.all(pts[tris][:, :, axis] == side, axis=1)
    inner = tris[~on_face]
    cells = vtkCellArray()
    for t in inner:
        cells.InsertNextCell(3, [int(v) for v in t])
    poly = vtkPolyData()
    poly.SetPoints(boundary.GetPoints())
    poly.SetPolys(cells)
    return poly, len(inner)


def fig_clean():
    src = mesh_source(gum.gumMeshSource.SPHERE_DISTANCE, 6000, jitter=0.25, seed=3)
    mesh = src.GetOutput()
    n = mesh.GetNumberOfCells()
    q = normalised_volume(mesh)
    tol = 0.2
    removed = int(np.count_nonzero(q <= tol))
    out_default = clean(mesh)
    out_tol = clean(mesh, DegenerateTolerance=tol)
    assert out_default.GetNumberOfCells() == n, "a jittered generator mesh must be clean"
    assert field(out_tol, "gumDegenerateCells") == removed, (field(out_tol, "gumDegenerateCells"),
                                                             removed)
    stats = []
    for data in (out_default, out_tol):
        props = gum.gumMeshProperties()
        props.SetInputData(data)
        props.ComputeGradientsOff()
        props.Update()
        stats.append((props.GetNumberOfBoundaryFaces(),
                      field(props.GetOutput(), "gumNumberOfBoundarySurfaces"),
                      int(props.GetIsConvex()), props))
    holes, nholes = hole_triangles(stats[1][3].GetBoundaryOutput())

    # left: the cleaned mesh's boundary: the cube (translucent) and the holes (cyan)
    win = make_window(420, 400)
    win.SetAlphaBitPlanes(1)
    win.SetMultiSamples(0)
    ren = add_renderer(win, (0, 0, 1, 1))
    ren.SetUseDepthPeeling(1)
    ren.SetMaximumNumberOfPeels(16)
    cube = vtkGeometryFilter()
    cube.SetInputData(out_tol)
    cube.Update()
    ren.AddActor(poly_actor(cube.GetOutput(), (0.6, 0.6, 0.65), opacity=0.12))
    ren.AddActor(poly_actor(holes, (0.05, 0.75, 0.95)))
    set_camera(ren, (3.2, -5.0, 2.6), (0, 0, 0), zoom=1.15)
    left = window_to_array(win)

    fig = plt.figure(figsize=(8.0, 4.3))
    ax0 = fig.add_axes([0.0, 0.0, 0.5, 0.86])
    ax0.imshow(left)
    ax0.set_axis_off()
    fig.text(0.25, 0.975, "after DegenerateTolerance = %.2f" % tol, ha="center", va="top",
             fontsize=11, weight="bold")
    fig.text(0.25, 0.915, "boundary of the output (gumMeshProperties port 1):\n"
             "cube translucent, cyan = %d triangles of internal holes" % nholes,
             ha="center", va="top", fontsize=9)
    ax1 = fig.add_axes([0.6, 0.4, 0.37, 0.47])
    bins = np.linspace(0, 1, 41)
    src0 = mesh_source(gum.gumMeshSource.SPHERE_DISTANCE, 6000, jitter=0.0)
    q0 = normalised_volume(src0.GetOutput())
    ax1.hist(q0, bins=bins, color="#999999", alpha=0.6, label="jitter 0")
    ax1.hist(q, bins=bins, color="#b5446e", alpha=0.75, label="jitter 0.25")
    ax1.axvline(tol, color="#1aa7c9", linewidth=2, label="tolerance %.2f" % tol)
    ax1.set_xlabel("q = 6$\\sqrt{2}$ |V| / L$_{max}^3$", fontsize=9)
    ax1.set_ylabel("cells", fontsize=9)
    ax1.tick_params(labelsize=8)
    ax1.legend(fontsize=8, loc="upper left")
    fig.text(0.75, 0.975, "normalised volume of %d tets" % n, ha="center", va="top",
             fontsize=11, weight="bold")
    fig.text(0.75, 0.915, "SphereDistance, jitter 0.25 (seed 3); q computed in numpy",
             ha="center", va="top", fontsize=9)
    (bf0, bs0, cv0, _), (bf1, bs1, cv1, _) = stats
    fig.text(0.56, 0.03,
             "gumCleanTetrahedra on this mesh:\n"
             "  DegenerateTolerance 1e-12 (default): %d -> %d cells\n"
             "  DegenerateTolerance %.2f: %d -> %d cells\n"
             "  (gumDegenerateCells = %d); boundary faces\n"
             "  %d -> %d, boundary surfaces %d -> %d,\n"
             "  gumIsConvex %d -> %d: the removed cells leave holes" %
             (n, out_default.GetNumberOfCells(), tol, n, out_tol.GetNumberOfCells(),
              field(out_tol, "gumDegenerateCells"), bf0, bf1, bs0, bs1, cv0, cv1),
             fontsize=8.5, va="bottom")
    return save_figure(fig, "clean.png")


# ---- mesh-properties.png ------------------------------------------------------------------------

def split_boundary(props):
    """Port 1 of gumMeshProperties -> (triangles, reflex-edge lines), by gumNonConvexEdge."""
    b = props.GetBoundaryOutput()
    parts = []
    for lo, hi in ((0, 0), (1, 1)):
        t = vtkThreshold()
        t.SetInputData(b)
        t.SetInputArrayToProcess(0, 0, 0, 1, "gumNonConvexEdge")
        t.SetLowerThreshold(lo - 0.5)
        t.SetUpperThreshold(hi + 0.5)
        t.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
        g = vtkGeometryFilter()
        g.SetInputConnection(t.GetOutputPort())
        g.Update()
        parts.append(g.GetOutput())
    return parts


def line_actor(poly, color, radius):
    tube = vtkTubeFilter()
    tube.SetInputData(poly)
    tube.SetRadius(radius)
    tube.SetNumberOfSides(8)
    m = vtkPolyDataMapper()
    m.SetInputConnection(tube.GetOutputPort())
    m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*color)
    return a


def poly_actor(poly, color, opacity=1.0, scalars=None, lut=None):
    m = vtkPolyDataMapper()
    m.SetInputData(poly)
    if scalars:
        m.SetScalarModeToUsePointFieldData()
        m.SelectColorArray(scalars)
        m.SetLookupTable(lut)
        m.UseLookupTableScalarRangeOn()
        m.ScalarVisibilityOn()
    else:
        m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*color)
    a.GetProperty().SetOpacity(opacity)
    return a


def fig_mesh_properties():
    win = make_window(800, 430)
    win.SetAlphaBitPlanes(1)
    win.SetMultiSamples(0)  # depth peeling needs no MSAA

    # left: trefoil boundary + reflex edges
    ren = add_renderer(win, (0.0, 0.0, 0.5, 1.0))
    ren.SetUseDepthPeeling(1)
    ren.SetMaximumNumberOfPeels(20)
    src = mesh_source(gum.gumMeshSource.TREFOIL_TUBE, 6000)
    props = gum.gumMeshProperties()
    props.SetInputConnection(src.GetOutputPort())
    props.Update()
    tris, lines = split_boundary(props)
    ren.AddActor(poly_actor(tris, (0.55, 0.65, 0.8), opacity=0.35))
    ren.AddActor(line_actor(lines, (0.85, 0.1, 0.1), 0.012))
    set_camera(ren, (0.0, -1.5, 10.0), (0, -0.4, 0), up=(0, 1, 0), zoom=1.3)
    add_text_top(ren, win, "TrefoilTube: boundary + non-convex edges")
    add_text(ren, "%d tets, %d boundary triangles, %d reflex edges (red),\ngumIsConvex = %d" %
             (src.GetOutput().GetNumberOfCells(), props.GetNumberOfBoundaryFaces(),
              props.GetNumberOfNonConvexEdges(), int(props.GetIsConvex())), size=13)

    # right: heat sink, outer surface translucent, cavity surface opaque
    ren2 = add_renderer(win, (0.5, 0.0, 1.0, 1.0))
    ren2.SetUseDepthPeeling(1)
    ren2.SetMaximumNumberOfPeels(20)
    src2 = mesh_source(gum.gumMeshSource.HEAT_SINK, 6000)
    props2 = gum.gumMeshProperties()
    props2.SetInputConnection(src2.GetOutputPort())
    props2.Update()
    tris2, lines2 = split_boundary(props2)
    conn = vtkPolyDataConnectivityFilter()
    conn.SetInputData(tris2)
    conn.SetExtractionModeToAllRegions()
    conn.Update()
    nreg = conn.GetNumberOfExtractedRegions()
    regions = []
    for r in range(nreg):
        one = vtkPolyDataConnectivityFilter()
        one.SetInputData(tris2)
        one.SetExtractionModeToSpecifiedRegions()
        one.AddSpecifiedRegion(r)
        clean_poly = vtkGeometryFilter()  # drops the points the region does not use
        clean_poly.SetInputConnection(one.GetOutputPort())
        clean_poly.Update()
        regions.append(clean_poly.GetOutput())
    outer = int(np.argmax([g.GetNumberOfCells() for g in regions]))  # the cavity is smaller
    for r, g in enumerate(regions):
        if r == outer:
            ren2.AddActor(poly_actor(g, (0.6, 0.6, 0.65), opacity=0.22))
        else:
            ren2.AddActor(poly_actor(g, (0.95, 0.6, 0.1), opacity=1.0))
    ren2.AddActor(line_actor(lines2, (0.85, 0.1, 0.1), 0.018))
    set_camera(ren2, (10.0, -8.0, 8.0), (2.0, 2.0, 1.2), zoom=1.05)
    surfaces = field(props2.GetOutput(), "gumNumberOfBoundarySurfaces")
    add_text_top(ren2, win, "HeatSink: outer surface + internal cavity")
    add_text(ren2, "%d tets, %d boundary surfaces (cavity: orange),\n%d reflex edges (red), "
             "gumIsConvex = %d" % (src2.GetOutput().GetNumberOfCells(), surfaces,
                                    props2.GetNumberOfNonConvexEdges(), int(props2.GetIsConvex())),
             size=13)
    assert surfaces == 2 and nreg == 2
    return save_window(win, "mesh-properties.png")


# ---- generators.png -----------------------------------------------------------------------------

def fig_generators():
    win = make_window(800, 500)
    # (type, title, target cells, cut (plane normal, origin) or None, camera position, focal
    #  point, view up, zoom, colour map, log scale)
    specs = [
        (gum.gumMeshSource.SPHERE_DISTANCE, "SphereDistance (0)", 10000,
         ((0, -1, 0), (0, 0.0, 0)), (2.2, -5.0, 2.2), (0, 0, 0), (0, 0, 1), 1.05, "viridis",
         False),
        (gum.gumMeshSource.TREFOIL_TUBE, "TrefoilTube (1)", 6000, None,
         (0.0, -2.0, 10.0), (0, -0.4, 0), (0, 1, 0), 1.2, "viridis", False),
        (gum.gumMeshSource.HEAT_SINK, "HeatSink (2)", 6000, ((0, 1, 0), (0, 2.0, 0)),
         (7.5, 10.5, 5.5), (2, 2, 1.3), (0, 0, 1), 0.95, "inferno", True),
        (gum.gumMeshSource.THREE_TET_CYCLE, "ThreeTetCycle (3)", 1, None,
         (0.4, -1.2, 5.0), (0, 0.2, 0.5), (0, 1, 0), 1.1, "viridis", False),
    ]
    viewports = [(0, 0.5, 0.5, 1), (0.5, 0.5, 1, 1), (0, 0, 0.5, 0.5), (0.5, 0, 1, 0.5)]
    for (kind, title, cells, cut, pos, focal, up, zoom, cmap, log), vp in zip(specs, viewports):
        src = mesh_source(kind, cells)
        mesh = src.GetOutput()
        scalars = mesh.GetPointData().GetScalars()
        lo, hi = scalars.GetRange()
        ren = add_renderer(win, vp)
        shown = mesh
        note = ""
        if cut is not None:
            plane = vtkPlane()
            plane.SetNormal(*cut[0])
            plane.SetOrigin(*cut[1])
            ex = vtkExtractGeometry()
            ex.SetInputData(mesh)
            ex.SetImplicitFunction(plane)
            ex.ExtractInsideOn()
            ex.ExtractBoundaryCellsOff()
            ex.Update()
            shown = ex.GetOutput()
            # vtkPlane's inside is its negative side: normal (0, -1, 0) keeps y > origin
            note = ", cells with y %s %g" % (">" if cut[0][1] < 0 else "<", cut[1][1])
        lut = colormap_lut(cmap, lo, hi)
        if log:
            lut.SetScaleToLog10()
        ren.AddActor(surface_actor(shown, scalars=scalars.GetName(), lut=lut,
                                   edges=kind != gum.gumMeshSource.TREFOIL_TUBE,
                                   edge_color=(0.25, 0.25, 0.25)))
        set_camera(ren, pos, focal, up=up, zoom=zoom)
        add_text_top(ren, win, "%s: %d tets%s" % (title, mesh.GetNumberOfCells(), note), size=13)
        add_text(ren, "%s %.3g .. %.3g%s" % (scalars.GetName(), lo, hi,
                                            " (log colour scale)" if log else ""), size=12)
    return save_window(win, "generators.png")


FIGURES = {
    "mesh-model-convention": fig_mesh_model_convention,
    "tetrahedralize": fig_tetrahedralize,
    "clean": fig_clean,
    "mesh-properties": fig_mesh_properties,
    "generators": fig_generators,
}


def main(argv):
    os.makedirs(IMAGES, exist_ok=True)
    names = argv[1:] or list(FIGURES)
    for name in names:
        if name not in FIGURES:
            sys.exit("unknown figure %r; choose from %s" % (name, ", ".join(FIGURES)))
        path = FIGURES[name]()
        print("%-60s %7d bytes" % (os.path.relpath(path, HERE), os.path.getsize(path)))
        assert os.path.getsize(path) <= MAX_BYTES, path
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
