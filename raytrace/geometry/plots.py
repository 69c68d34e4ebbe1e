"""Pictures of curves and surfaces: the control polygon or net, the knots, the basis functions.

``raytrace explain SCENE --curves OUT.png|svg [--object N|NAME]`` draws a scene's curved
objects with :func:`plot_object`; the API draws any curve (:func:`plot_curve`: Bézier,
B-spline or NURBS, 2-D or 3-D control points) or tensor-product surface
(:func:`plot_surface`).  Each figure has the geometry -- the curve or surface with its
control polygon or net, the points where the knots fall on it -- beside its basis
functions over the parameter, ``N_{i,k}(u)`` (the Bernstein polynomials for Bézier, the
rational ``R_i = w_i N_i / sum_j w_j N_j`` with weights), with the distinct knots as
vertical lines labelled by multiplicity.  All values come from
:mod:`raytrace.geometry.curves` and :mod:`raytrace.geometry.tensor`, the functions the
tessellators use.  matplotlib writes the file (SVG or PNG by its suffix), atomically.
"""

from __future__ import annotations

import numpy as np

from ..figures import pyplot, save
from . import curves
from .tensor import TensorSurface

#: parameter samples per curve and per basis plot
SAMPLES = 400


def curve_data(ctrl, kind: str = "bspline", k=None, knots=None, weights=None,
               samples: int = SAMPLES) -> dict:  # fmt: skip
    """What :func:`plot_curve` draws, as arrays: ``u`` (m,), ``points`` (m, d) on the
    curve, ``basis`` (m, n) (rational with weights; each row sums to 1), ``order``,
    ``knots`` (n + k,), ``breaks`` (the distinct knots in the parameter range) and
    ``break_points`` (the curve at them)."""
    P = curves.as_ctrl(ctrl, 2)
    n = len(P)
    order, t = curves.order_and_knots(n, kind, k, knots)
    w = None if weights is None else curves.check_weights(weights, n)
    lo, hi = curves.bspline_param_range(t, order)
    u = np.linspace(lo, hi, samples)
    if kind == "bezier" and w is None:
        basis = curves.bernstein_basis(n - 1, u)
    else:
        basis = curves.bspline_basis(t, order, u)
    if w is not None:
        basis = basis * w / (basis @ w)[:, None]
    pts = basis @ P
    br = curves.knot_breaks(t, lo, hi)
    return {
        "u": u,
        "points": pts,
        "basis": basis,
        "order": order,
        "knots": t,
        "breaks": br,
        "break_points": curves.bspline_eval(P, order, t, br, w) if len(br) else P[:0],
        "ctrl": P,
        "weights": w,
    }


def _knot_lines(ax, t, lo, hi):
    vals, mult = np.unique(t, return_counts=True)
    for v, m in zip(vals, mult):
        if lo - 1e-12 <= v <= hi + 1e-12:
            ax.axvline(v, color="0.75", lw=0.8, zorder=0)
            if m > 1:
                ax.annotate(f"×{m}", (v, 1.02), xycoords=("data", "axes fraction"),
                            ha="center", fontsize=7, color="0.4")  # fmt: skip


def _draw_basis(ax, u, basis, t, order, label, rational, bernstein=False):
    """The basis functions (columns of ``basis``) over ``u``, named as docs/curves.md
    names them: ``B_{n,i}`` (Bernstein, degree n = order - 1, i from 0) for Bézier,
    ``N_{i,k}`` (i from 1) for B-splines, ``R`` where rational."""
    for i in range(basis.shape[1]):
        name = (f"B{order - 1},{i}" if bernstein and not rational
                else f"{'R' if rational else 'N'}{i + 1},{order}")  # fmt: skip
        ax.plot(u, basis[:, i], lw=1.2, label=name)
    _knot_lines(ax, t, u[0], u[-1])
    ax.set_xlabel(label)
    ax.set_ylim(-0.03, 1.05)
    kn = ", ".join(f"{x:g}" for x in t)
    ax.set_title(f"basis, order {order}; knots [{kn}]", fontsize=8, pad=14)
    if basis.shape[1] <= 12:
        ax.legend(fontsize=6, ncol=2, loc="upper right")


def _geometry_axes(fig, pos, dim):
    if dim == 3:
        return fig.add_subplot(pos, projection="3d")
    ax = fig.add_subplot(pos)
    ax.set_aspect("equal", adjustable="datalim")
    return ax


def plot_curve(ctrl, path, kind: str = "bspline", k=None, knots=None, weights=None,
               title: str = "", labels=("x", "y", "z")) -> dict:  # fmt: skip
    """Draw a Bézier / B-spline / NURBS curve of (n, 2) or (n, 3) control points: the
    curve, its control polygon and its knots' points beside its basis functions; write
    ``path`` (SVG or PNG).  Returns :func:`curve_data`."""
    plt = pyplot()
    d = curve_data(ctrl, kind, k, knots, weights)
    P, pts = d["ctrl"], d["points"]
    dim = P.shape[1]
    fig = plt.figure(figsize=(10, 4.2))
    ax = _geometry_axes(fig, 121, dim)
    cols = [P[:, i] for i in range(dim)]
    ax.plot(*cols, "o--", color="0.5", lw=0.8, ms=4, label="control polygon")
    for i, p in enumerate(P):
        ax.text(*p, f" B{i + 1}", fontsize=7, color="0.35")
    ax.plot(*[pts[:, i] for i in range(dim)], color="tab:blue", lw=1.8, label=f"{kind} curve")
    bp = d["break_points"]
    if len(bp):
        ax.plot(*[bp[:, i] for i in range(dim)], "s", color="tab:red", ms=4, label="knots")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    if dim == 3:
        ax.set_zlabel(labels[2])
    ax.legend(fontsize=7)
    ax.set_title(title or f"{kind} curve, {len(P)} control points", fontsize=9)
    _draw_basis(fig.add_subplot(122), d["u"], d["basis"], d["knots"], d["order"], "u",
                d["weights"] is not None, bernstein=kind == "bezier")  # fmt: skip
    save(fig, path, dpi=110)
    plt.close(fig)
    return d


def plot_surface(net, path, ku: int = 4, kv: int = 4, knots_u=None, knots_v=None, weights=None,
                 title: str = "", samples: int = 24,
                 bernstein: bool = False) -> TensorSurface:  # fmt: skip
    """Draw a tensor-product B-spline / NURBS surface ((nu, nv, 3) net): the surface as a
    wireframe of ``samples`` lines each way with its control net, beside the basis
    functions in u and in v (``bernstein``: named as a Bézier patch's); write ``path``.
    Returns the surface."""
    plt = pyplot()
    C = np.asarray(net, float)
    nu, nv = C.shape[:2]
    ku, tu = curves.order_and_knots(nu, "bspline", min(ku, nu), knots_u)
    kv, tv = curves.order_and_knots(nv, "bspline", min(kv, nv), knots_v)
    s = TensorSurface(C, ku, kv, tu, tv, None if weights is None else np.asarray(weights, float))
    (u0, u1), (v0, v1) = s.u_range, s.v_range
    S = s.evaluate_grid(np.linspace(u0, u1, samples), np.linspace(v0, v1, samples))
    fig = plt.figure(figsize=(14, 4.4))
    fig.subplots_adjust(left=0.02, right=0.98, wspace=0.3)  # the 3-D axis labels clear
    ax = fig.add_subplot(131, projection="3d")
    ax.plot_wireframe(S[..., 0], S[..., 1], S[..., 2], color="tab:blue", lw=0.6)
    ax.plot_wireframe(C[..., 0], C[..., 1], C[..., 2], color="0.5", lw=0.8, linestyle="--")
    ax.scatter(C[..., 0].ravel(), C[..., 1].ravel(), C[..., 2].ravel(), color="0.3", s=8)
    ax.set_title(title or f"surface, {nu} x {nv} control net", fontsize=9)
    rational = weights is not None
    for pos, (k, t, lo, hi, name) in zip(
        (132, 133), ((ku, tu, u0, u1, "u"), (kv, tv, v0, v1, "v"))
    ):
        u = np.linspace(lo, hi, SAMPLES)
        basis = curves.bspline_basis(t, k, u)
        if rational:  # the rational basis along the first row / column of weights
            w = np.asarray(weights, float)[:, 0] if name == "u" else np.asarray(weights, float)[0]
            basis = basis * w / (basis @ w)[:, None]
        _draw_basis(fig.add_subplot(pos), u, basis, t, k, name, rational, bernstein)
    save(fig, path, dpi=110)
    plt.close(fig)
    return s


def curved_objects(scene) -> list[int]:
    """Indices of the scene's objects :func:`plot_object` can draw."""
    return [i for i, o in enumerate(scene.objects)
            if o.type in ("lathe", "sweep", "bspline_surface", "bezier_patches")]  # fmt: skip


def plot_object(scene, i: int, path) -> None:
    """Draw object ``i`` of a scene: a lathe's profile curve (r, z), a sweep's spine, a
    B-spline surface, or the first Bézier patch of a patch set with the Bernstein basis
    (object space, before the object's transform)."""
    o = scene.objects[i]
    p = o.params
    title = f"objects[{i}] {o.name} ({o.type})"
    if o.type == "lathe":
        plot_curve(p["profile"], path, p["kind"], p["k"], p["knots"], p["weights"], title,
                   labels=("r", "z"))  # fmt: skip
    elif o.type == "sweep":
        plot_curve(p["spine"], path, p["kind"], p["k"], p["knots"], None, title)
    elif o.type == "bspline_surface":
        plot_surface(p["ctrl"], path, p["ku"], p["kv"], p["knots_u"], p["knots_v"],
                     p["weights"], title)  # fmt: skip
    elif o.type == "bezier_patches":
        n = len(p["patches"])
        plot_surface(p["patches"][0], path, 4, 4, None, None, None,
                     f"{title}: patch 1 of {n}\n(bicubic Bézier: Bernstein basis)",
                     bernstein=True)  # fmt: skip
    else:
        raise ValueError(f"objects[{i}] ({o.type}) has no control points to draw")
