#!/usr/bin/env python3
"""Draws Documentation/images/pre-integration.png for Documentation/algorithms/pre-integration.md:
slices of gum's pre-integration tables, built by gumPreIntegrationTable from a vtkVolumeProperty,
and the length dependence of the 2D approximations (thesis Figs. 3.4, 3.5, 3.6).

Every value shown is read from the tables or computed by gum's exact integrator
(gumPreIntegrationTable.Integrate); rerun after changing the code.

    usage (from the repository root, gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        /usr/bin/python3 Documentation/figures/pre_integration_figure.py
"""
import os

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty  # noqa: E402

import gum  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
N = 256
NL = 65
LMAX = 2.0


def transfer_function():
    """The 'smooth' function of the benchmark: six opacity nodes, five colours."""
    opacity = vtkPiecewiseFunction()
    for s, o in [(0.0, 0.0), (0.2, 0.3), (0.4, 0.05), (0.6, 0.5), (0.8, 0.1), (1.0, 0.4)]:
        opacity.AddPoint(s, o)
    color = vtkColorTransferFunction()
    for s, r, g, b in [(0.0, 0.1, 0.1, 0.9), (0.25, 0.1, 0.8, 0.8), (0.5, 0.2, 0.9, 0.2),
                       (0.75, 0.9, 0.8, 0.1), (1.0, 0.9, 0.1, 0.1)]:
        color.AddRGBPoint(s, r, g, b)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetScalarOpacityUnitDistance(0.25)
    return prop


def table(prop, method, n=N, nl=1, length=LMAX, isos=()):
    t = gum.gumPreIntegrationTable()
    t.SetVolumeProperty(prop)
    t.SetScalarRange(0.0, 1.0)
    t.SetMethod(method)
    t.SetScalarResolution(n)
    t.SetLengthResolution(nl)
    t.SetLength(length)
    for iso in isos:
        t.AddTwoSidedIsosurface(*iso)
    assert t.Update()
    data = vtk_to_numpy(t.GetTable()).reshape(-1, n, n, 4)  # [slice, back, front, rgba]
    return t, data


def show(ax, image, title, **kw):
    ax.imshow(image, origin="lower", extent=(0, 1, 0, 1), interpolation="nearest", **kw)
    ax.set_xlabel("s_f (front)")
    ax.set_ylabel("s_b (back)")
    ax.set_title(title, fontsize=9)


def main():
    prop = transfer_function()
    P = gum.gumPreIntegrationTable
    exact, d3 = table(prop, P.EXACT_3D, nl=NL)
    k = (NL - 1) // 2  # l = LMAX / 2
    lk = LMAX * k / (NL - 1)
    isos = [(0.3, 1, 0.2, 0.2, 0.2, 0.2, 1, 1.0), (0.5, 1, 1, 0.2, 0.2, 1, 0.2, 0.6),
            (0.75, 0.9, 0.9, 0.9, 0.5, 0.5, 0.5, 1.0)]
    _, iso = table(prop, P.ISOSURFACES, isos=isos)
    _, stopped = table(prop, P.ISO_STOPPED_VOLUME, nl=NL, isos=isos)
    integral, dint = table(prop, P.INTEGRAL_FUNCTIONS)

    fig, axes = plt.subplots(2, 3, figsize=(13.5, 8.6))
    show(axes[0, 0], d3[k, :, :, 3], "exact 3D table: alpha at l = %.1f (256² of 256²×65)" % lk,
         cmap="gray", vmin=0, vmax=1)
    show(axes[0, 1], np.clip(d3[k, :, :, :3], 0, 1),
         "exact 3D table: associated colour C~ at l = %.1f" % lk)
    # error of the integral-function table (Eqs. 2.10-2.12) at the same length, from the exact slice
    s = np.linspace(0, 1, N)
    approx = np.zeros((N, N, 4))
    rgba = [0.0] * 4
    for j in range(0, N):
        for i in range(0, N):
            integral.Lookup(s[i], s[j], lk, rgba)
            approx[j, i] = rgba
    error = 255 * np.abs(approx - d3[k]).max(axis=2)
    print("integral-function error at l = %.1f: max %.1f / 255" % (lk, error.max()))
    im = axes[0, 2].imshow(error, origin="lower", extent=(0, 1, 0, 1), cmap="magma")
    axes[0, 2].set_title("integral functions (Eq. 2.10-2.12) at l = %.1f:\n"
                         "max |error| in 1/255 (alpha exact, colour without self-attenuation)"
                         % lk, fontsize=9)
    axes[0, 2].set_xlabel("s_f (front)")
    axes[0, 2].set_ylabel("s_b (back)")
    fig.colorbar(im, ax=axes[0, 2], fraction=0.046)
    show(axes[1, 0], np.clip(iso[0, :, :, :3] + (1 - iso[0, :, :, 3:]) * 0.0, 0, 1),
         "isosurface table, s = 0.3, 0.5 (alpha 0.6), 0.75:\n"
         "two-sided colours, first crossing in front")
    show(axes[1, 1], stopped[k, :, :, 3],
         "iso-stopped volume: alpha at l = %.1f\n(integration halts at the first isovalue)" % lk,
         cmap="gray", vmin=0, vmax=1)
    # alpha(l) for one pair: exact, Eq. 3.2 (linear in l, clamped), integral functions
    ax = axes[1, 2]
    sf, sb = 0.55, 0.7
    lbar = LMAX / 4
    linear, _ = table(prop, P.LINEAR_LENGTH_2D, length=lbar)
    ls = np.linspace(0, LMAX, 200)
    curves = {"exact (Eq. 3.1)": exact.Integrate, "2D linear in l, l_bar = %.1f (Eq. 3.2)" % lbar:
              linear.Lookup, "integral functions (Eq. 2.10)": integral.Lookup}
    for (label, f), style in zip(curves.items(), ["-", "--", ":"]):
        alpha, color = [], []
        for length in ls:
            f(sf, sb, length, rgba)
            alpha.append(rgba[3])
            color.append(rgba[1])
        ax.plot(ls, alpha, style, color="black", label="alpha, " + label)
        ax.plot(ls, color, style, color="tab:green", label="green C~, " + label)
    ax.axvline(lbar, color="grey", linewidth=0.6)
    ax.set_xlabel("segment length l")
    ax.set_title("one segment, s_f = %.2f -> s_b = %.2f" % (sf, sb), fontsize=9)
    ax.legend(fontsize=6)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out = os.path.join(HERE, "..", "images", "pre-integration.png")
    fig.savefig(out, dpi=100)
    print(out)


if __name__ == "__main__":
    main()
