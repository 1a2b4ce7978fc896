"""Drawing feasible twists: a planar twist cone in (omega_z, v_x, v_y) space, and 2-D twist polygons."""

from __future__ import annotations

import numpy as np

from .. import tolerances
from .._geometry import clip_half_planes
from .._validate import as_point_rows, as_scalar, as_wrench_matrix, choice
from ..kinematics import FeasibleTwists
from ._common import BODY_EDGE, BOTH, MINUS, NORMAL, PLUS

__all__ = ["draw_twist_cone", "draw_twist_polygon", "draw_contact_twist_space", "draw_twist_rays"]

_AXES = ("omega_z", "v_x", "v_y")
_TEX = {"omega_z": r"$\omega_z$", "v_x": r"$v_x$", "v_y": r"$v_y$"}


def _clip(A, c, half_width) -> np.ndarray:
    """The square [-w, w]^2 cut by the half-planes A[i] . q >= c[i]: counterclockwise corners."""
    w = float(half_width)
    return clip_half_planes(-np.asarray(A, float), -np.asarray(c, float), (-w, w, -w, w))


def _section(A, c) -> np.ndarray:
    """The polygon {q : A q >= c}; ValueError('no polygon' or 'unbounded') when it is not a bounded 2-D region."""
    P = FeasibleTwists(A, c, np.eye(2))
    if P.dim < 2:
        raise ValueError("no polygon")
    if not P.bounded:
        raise ValueError("unbounded")
    # a square snugly around it, so the clipper's tolerance (relative to the square) stays small
    return _clip(A, c, 2.0 * max(1.0, float(np.abs(P.vertices).max())))


def _axes3d(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(5, 4.5))
        return fig.add_subplot(projection="3d")
    if getattr(ax, "name", "") != "3d":
        raise ValueError("ax must be a 3-D axes (projection='3d') for a twist cone")
    return ax


def draw_twist_cone(F, ax=None, *, axis: str = "v_y", at: float = 2.0, alpha: float = 0.35):
    """Draw the planar twist cone {V : F^T V >= 0} in (omega_z, v_x, v_y) axes, cut by a plane.

    The cone is truncated where the chosen coordinate equals ``at`` (Figure 12.5 right cuts
    at v_y = 2). The cross-section is found by clipping the plane with the constraint
    half-planes (after checking with :class:`~grasping.kinematics.FeasibleTwists` that the
    section is a bounded polygon); the cone's faces are drawn from the origin to the sides of the
    cross-section, its edges as lines from the origin to the cross-section's corners.

    Parameters
    ----------
    F : array_like, shape (3, j)
        Planar contact wrenches (m_z, f_x, f_y) as columns.
    ax : mpl_toolkits.mplot3d Axes3D, optional
        Where to draw; a new 3-D figure when omitted.
    axis : {'omega_z', 'v_x', 'v_y'}, optional
        The coordinate fixed on the truncating plane.
    at : float, optional
        Its value there (non-zero).
    alpha : float, optional
        Face opacity.

    Returns
    -------
    list of artists
        Face and cap collections (gid 'face', 'cap') and one line per edge (gid 'edge'),
        each running from the origin to the edge's point on the plane.

    Raises
    ------
    ValueError
        If F is not planar, or the plane does not cut the cone in a bounded, non-empty
        polygon (the cone has an edge or a line parallel to the plane, or lies on the
        other side).

    Examples
    --------
    Example 12.4, truncated at v_y = 2:

    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> artists = draw_twist_cone(np.array([[-2, 0, 1], [1, -1, 0], [1, 1, 0]]).T)
    >>> sorted({a.get_gid() for a in artists})
    ['cap', 'edge', 'face']
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    F = as_wrench_matrix(F)
    if F.shape[0] != 3:
        raise ValueError(f"F must hold planar wrenches (3 rows), got {F.shape[0]} rows")
    choice(axis, "axis", _AXES)
    at = as_scalar(at, "at")
    if at == 0:
        raise ValueError("at must be non-zero: a plane through the origin meets the cone only in its apex or a wedge")
    alpha = as_scalar(alpha, "alpha", minimum=0.0)
    k = _AXES.index(axis)
    free = [i for i in range(3) if i != k]
    # On the plane V[k] = at, F_i . V >= 0 is a half-plane in the two free coordinates.
    A2 = F[free].T
    c2 = -F[k] * at
    try:
        section = _section(A2, c2)
    except ValueError as err:
        if str(err) == "unbounded":
            raise ValueError(
                f"the plane {axis} = {at:g} cuts the cone in an unbounded region; choose another plane"
            ) from None
        raise ValueError(f"the plane {axis} = {at:g} does not cut the cone in a polygon") from None
    corners = np.zeros((section.shape[0], 3))
    corners[:, free] = section
    corners[:, k] = at

    ax = _axes3d(ax)
    artists = []
    origin = np.zeros(3)
    for i in range(corners.shape[0]):
        tri = [origin, corners[i], corners[(i + 1) % corners.shape[0]]]
        face = Poly3DCollection([tri], facecolor=PLUS, edgecolor=BODY_EDGE, alpha=alpha, linewidths=0.5)
        face.set_gid("face")
        artists.append(ax.add_collection3d(face) or face)
    cap = Poly3DCollection([corners], facecolor="white", edgecolor=BODY_EDGE, alpha=min(1.0, alpha + 0.3))
    cap.set_gid("cap")
    artists.append(ax.add_collection3d(cap) or cap)
    for corner in corners:
        (line,) = ax.plot([0, corner[0]], [0, corner[1]], [0, corner[2]], color=BODY_EDGE, lw=1.5)
        line.set_gid("edge")
        artists.append(line)
    reach = float(np.abs(corners).max())
    for setter, i in ((ax.set_xlim, 0), (ax.set_ylim, 1), (ax.set_zlim, 2)):
        lo, hi = min(0.0, corners[:, i].min()), max(0.0, corners[:, i].max())
        pad = 0.1 * reach
        setter(lo - pad, hi + pad)
    ax.set_xlabel(_TEX["omega_z"])
    ax.set_ylabel(_TEX["v_x"])
    ax.set_zlabel(_TEX["v_y"])
    return artists


def draw_twist_polygon(twists: FeasibleTwists, ax=None, *, extent: float | None = None, marks=None,
                       labels=("$v_x$", "$v_y$"), wrenches: bool = True):
    """Draw a 2-D feasible twist set (a polygon or a cone) in its subspace coordinates.

    For translation-only problems such as Example 12.3 (Figure 12.4) the coordinates are
    (v_x, v_y). The feasible region is the square [-extent, extent]^2 clipped by every
    constraint half-plane; each constraint line F_i^T (V - V_j(i)) = 0 is drawn across the
    square with an arrow along F_i (towards the feasible side).

    Parameters
    ----------
    twists : grasping.kinematics.FeasibleTwists
        A set whose subspace has two coordinates (``twists.basis`` has 2 columns).
    ax : matplotlib Axes, optional
    extent : float, optional
        Half-width of the drawn square; by default twice the largest vertex or offset.
    marks : array_like, shape (q, 2), optional
        Extra points to mark with 'o' (for example the moving finger's twist V_3).
    labels : (str, str), optional
        Axis labels.
    wrenches : bool, optional
        Draw the constraint wrenches as arrows.

    Returns
    -------
    list of artists
        gids: 'region' (the feasible polygon, absent when empty), 'constraint' (lines),
        'wrench' (arrows), 'vertex' (the vertices' markers), 'mark'.

    Raises
    ------
    ValueError
        If ``twists`` is not a 2-coordinate FeasibleTwists.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping.kinematics import feasible_twists
    >>> T = feasible_twists([[0, 0], [0, 0]], [[1, 1], [-1, 1]], subspace="translation")
    >>> region = [a for a in draw_twist_polygon(T, extent=1) if a.get_gid() == "region"][0]
    >>> sorted(map(tuple, np.round(region.get_xy()[:-1], 6).tolist()))   # v_y >= |v_x| in the square
    [(-1.0, 1.0), (0.0, 0.0), (1.0, 1.0)]
    """
    import matplotlib.pyplot as plt  # noqa: F401  (ensures a backend for new figures)
    from matplotlib.patches import Polygon as PolygonPatch

    from ._common import axes

    if not isinstance(twists, FeasibleTwists) or twists.basis.shape[1] != 2:
        raise ValueError(
            "twists must be a FeasibleTwists with two subspace coordinates (e.g. subspace='translation')"
        )
    A2 = twists.A @ twists.basis
    b = twists.b
    verts = twists.vertices @ np.linalg.pinv(twists.basis).T if not twists.empty else np.zeros((0, 2))
    if marks is not None:
        marks = as_point_rows(marks, "marks", dims=(2,))
    if extent is None:
        norms = np.maximum(np.linalg.norm(A2, axis=1), tolerances.ZERO)
        reach = [1.0, float(np.abs(b / norms).max(initial=0.0))]
        if verts.size:
            reach.append(float(np.abs(verts).max()))
        if marks is not None:
            reach.append(float(np.abs(marks).max()))
        extent = 2.0 * max(reach)
    extent = as_scalar(extent, "extent", positive=True)
    ax = axes(ax)
    artists = []
    region = _clip(A2, b, extent)
    if region.shape[0] >= 3:
        patch = PolygonPatch(region, closed=True, facecolor="0.8", edgecolor="none", zorder=1)
        patch.set_gid("region")
        artists.append(ax.add_patch(patch))
    for a, bi in zip(A2, b):
        na = float(np.linalg.norm(a))
        if na <= tolerances.ZERO:
            continue
        u = a / na
        foot = u * bi / na  # the point of the line nearest the origin
        along = np.array([-u[1], u[0]])
        ends = np.array([foot - 2 * extent * along, foot + 2 * extent * along])
        (line,) = ax.plot(ends[:, 0], ends[:, 1], color=BODY_EDGE, lw=1, zorder=2)
        line.set_gid("constraint")
        artists.append(line)
        if wrenches:
            arrow = ax.annotate("", xy=foot + 0.3 * extent * u, xytext=foot,
                                arrowprops=dict(arrowstyle="-|>", color=NORMAL, lw=1.5), zorder=3)
            arrow.set_gid("wrench")
            artists.append(arrow)
    if verts.size:
        (dots,) = ax.plot(verts[:, 0], verts[:, 1], "o", color="black", ms=4, zorder=4)
        dots.set_gid("vertex")
        artists.append(dots)
    if marks is not None:
        (m,) = ax.plot(marks[:, 0], marks[:, 1], "o", mfc="white", mec=MINUS, ms=7, zorder=5)
        m.set_gid("mark")
        artists.append(m)
    ax.set_xlim(-extent, extent)
    ax.set_ylim(-extent, extent)
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    return artists


_LABEL_COLOURS = {"R": "black", "Sl": PLUS, "Sr": MINUS, "B": BOTH, None: "red"}


def draw_contact_twist_space(point, normal, ax=None, *, twists=None, extent: float = 1.5):
    """Draw one planar contact's constraint in twist space (omega_z, v_x, v_y), as in Figure 12.3.

    The contact at ``point`` with inward ``normal`` has the wrench F = (p x n, n). Twists with
    F^T V = 0 form the roll-slide plane (drawn grey); on it, the twists whose body point at the
    contact stands still, V = omega (1, p_y, -p_x), form the rolling line (black). F is drawn
    as an arrow from the origin, pointing to the side of the plane where the contact breaks.
    Each of ``twists`` is placed as a dot coloured by its contact label (R black, Sl '+' blue,
    Sr '-' orange, B purple, penetrating red) and written beside it.

    Parameters
    ----------
    point, normal : array_like, shape (2,)
        The contact point and the normal into the body.
    ax : matplotlib 3-D Axes, optional
        Where to draw; a new 3-D figure when omitted.
    twists : array_like, shape (k, 3), optional
        Body twists (omega_z, v_x, v_y) to place and label (the other body stands still).
    extent : float, optional
        Half-size of the drawn piece of plane and line (> 0); enlarged to reach every twist.

    Returns
    -------
    (artists, labels)
        The artists (gids ``'plane'``, ``'rolling-line'``, ``'wrench'``, ``'twist-i'``) and the
        contact label of each twist (None: penetrating), from :func:`grasping.contact_label`.

    Raises
    ------
    ValueError
        If the point or normal is not a finite 2-vector, the normal is zero, a twist is not a
        finite 3-vector, ``extent`` is not positive or ``ax`` is not 3-D.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> artists, labels = draw_contact_twist_space([1, 2], [0, 1], twists=[[1, 2, -1], [0, 0, 1.2]])
    >>> labels, [a.get_gid() for a in artists][:3]
    (['R', 'B'], ['plane', 'rolling-line', 'wrench'])
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from .._validate import as_unit, as_vector
    from ..contact import contact_wrench
    from ..labels import contact_label

    p = as_vector(point, "point", sizes=(2,))
    n = as_unit(normal, "normal", sizes=(2,))
    extent = as_scalar(extent, "extent", positive=True)
    V = np.zeros((0, 3)) if twists is None else as_point_rows(twists, "twists", (3,))
    ax = _axes3d(ax)
    F = contact_wrench(p, n)
    basis = np.linalg.svd(F[None, :])[2][1:]           # two unit twists with F^T V = 0
    if V.shape[0]:                                     # large enough to hold the twists' feet on it
        extent = max(extent, 1.1 * float(np.abs(V @ basis.T).max()))
    corners = [extent * (a * basis[0] + b * basis[1]) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    plane = Poly3DCollection([corners], facecolor="0.55", edgecolor="0.4", alpha=0.25)
    art = ax.add_collection3d(plane) or plane
    art.set_gid("plane")
    artists = [art]
    roll = np.array([1.0, p[1], -p[0]])
    roll /= np.linalg.norm(roll)
    (line,) = ax.plot(*np.outer([-extent, extent], roll).T, color="black", lw=2.5, label="rolling line (R)")
    line.set_gid("rolling-line")
    arrow = ax.quiver(0, 0, 0, *F, color=NORMAL, lw=2, arrow_length_ratio=0.2)
    arrow.set_gid("wrench")
    artists += [line, arrow, ax.text(*(1.1 * F), r"$\mathcal{F}$", color=NORMAL)]
    labels = []
    for i, v in enumerate(V):
        lab = contact_label(v, p, n)
        labels.append(lab)
        dot = ax.scatter(*v, color=_LABEL_COLOURS[lab], s=30, depthshade=False)
        dot.set_gid(f"twist-{i}")
        artists += [dot, ax.text(*v, f"  {lab if lab else 'penetrates'}", fontsize=9)]
    ax.set_xlabel(r"$\omega_z$")
    ax.set_ylabel(r"$v_x$")
    ax.set_zlabel(r"$v_y$")
    return artists, labels


def draw_twist_rays(twists, ax=None, *, names=None, extent: float = 2.5):
    """Draw how each ray of planar twists meets the '+' plane, the '-' plane or the circle (Figure 12.8).

    In (v_x, v_y, omega_z) axes: the planes omega_z = 1 ('+' CoRs) and omega_z = -1 ('-' CoRs)
    and the unit circle in omega_z = 0 (translations). Each twist's ray {k V : k > 0} is drawn
    from the origin past the point where it meets them, :func:`grasping.cor_to_twist` of its CoR.

    Parameters
    ----------
    twists : array_like, shape (k, 3)
        Non-zero twists (omega_z, v_x, v_y).
    ax : matplotlib 3-D Axes, optional
    names : sequence of str, optional
        A label per twist.
    extent : float, optional
        Half-size of the drawn planes (> 0).

    Returns
    -------
    (artists, hits)
        The artists (gids ``'plus-plane'``, ``'minus-plane'``, ``'circle'``, ``'ray-i'``) and,
        per twist, the point (omega_z, v_x, v_y) where its ray meets a plane or the circle.

    Raises
    ------
    ValueError
        If a twist is zero or not a finite 3-vector, ``names`` has the wrong length,
        ``extent`` is not positive or ``ax`` is not 3-D.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> _, hits = draw_twist_rays([[2.0, 2.0, -4.0], [0.0, 3.0, 4.0]])
    >>> np.round(hits, 6).tolist()
    [[1.0, 1.0, -2.0], [0.0, 0.6, 0.8]]
    """
    from ..cor import cor_to_twist, twist_to_cor

    V = as_point_rows(twists, "twists", (3,))
    if np.any(np.linalg.norm(V, axis=1) <= tolerances.ZERO):
        raise ValueError("twists must be non-zero: the zero twist has no CoR")
    if names is not None and len(names) != len(V):
        raise ValueError(f"names must give one label per twist ({len(V)}), got {len(names)}")
    extent = as_scalar(extent, "extent", positive=True)
    ax = _axes3d(ax)
    grid = np.linspace(-extent, extent, 2)
    X, Y = np.meshgrid(grid, grid)
    artists = []
    for w, colour, gid in ((1, PLUS, "plus-plane"), (-1, MINUS, "minus-plane")):
        surface = ax.plot_surface(X, Y, w + 0 * X, color=colour, alpha=0.15)
        surface.set_gid(gid)
        artists += [surface, ax.text(-extent, extent, w + 0.1, "'+' plane" if w > 0 else "'\u2212' plane",
                                     color=colour, fontsize=9)]
    t = np.linspace(0, 2 * np.pi, 100)
    (circle,) = ax.plot(np.cos(t), np.sin(t), 0 * t, color=BODY_EDGE, lw=2, label="circle of translations")
    circle.set_gid("circle")
    artists.append(circle)
    hits = np.array([cor_to_twist(twist_to_cor(v)) for v in V]).reshape(-1, 3)
    for i, hit in enumerate(hits):
        end = 1.5 * hit
        (ray,) = ax.plot([0, end[1]], [0, end[2]], [0, end[0]], "-", color=f"C{i}", lw=2)
        ray.set_gid(f"ray-{i}")
        artists += [ray, ax.scatter([hit[1]], [hit[2]], [hit[0]], color=f"C{i}", s=30, depthshade=False)]
        if names is not None:
            artists.append(ax.text(end[1], end[2], end[0], f" {names[i]}", color=f"C{i}", fontsize=10))
    artists.append(ax.scatter([0], [0], [0], color="k", s=15))
    ax.set_xlabel("$v_x$")
    ax.set_ylabel("$v_y$")
    ax.set_zlabel(r"$\omega_z$")
    return artists, hits
