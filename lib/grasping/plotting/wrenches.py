"""Drawing planar wrenches: arrows, lines of force of friction-cone edges, and moment-label regions."""

from __future__ import annotations

import numpy as np
from matplotlib.patches import FancyArrowPatch

from .. import tolerances
from .._geometry import check_window, clip_line
from .._validate import as_scalar, as_wrench_matrix
from ..friction import friction_cone_wrenches
from ..moment_labels import MomentLabelRegions, wrench_arrow
from ._common import NORMAL, axes, contact_indices, planar_contacts
from .cor import draw_sign_regions

__all__ = ["draw_wrench", "draw_force_lines", "draw_moment_labels", "draw_wrench_cone", "wrench_cone_faces",
           "draw_wrench_set"]

_LINE_COLOUR = "0.35"


def _line_of_force(point, direction, window) -> np.ndarray:
    """The line through ``point`` along ``direction`` inside the window: (2, 2) ends, or fewer rows."""
    return clip_line(np.asarray(point, float), np.asarray(direction, float), -np.inf, np.inf, window)


def _window_of(ax, window) -> tuple:
    if window is not None:
        return check_window(window)
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    return (x0, x1, y0, y1)


def draw_wrench(wrench, ax=None, *, color=NORMAL, label: str | None = None, line: bool = False,
                window=None, shift: float = 0.0, lw: float = 2.0):
    """Draw a planar wrench as its arrow (Section 12.2.2.1), optionally with its line of force.

    Parameters
    ----------
    wrench : array_like, shape (3,)
        (m_z, f_x, f_y) with f != 0 (a pure moment has no arrow).
    ax : matplotlib Axes, optional
    color : colour, optional
    label : str, optional
        Text at the arrow's head.
    line : bool, optional
        Also draw the whole line of force, dashed, across ``window``.
    window : (xmin, xmax, ymin, ymax), optional
        Extent of the line of force (default: the axes' current limits).
    shift : float, optional
        Slide the arrow along its line by this multiple of f (the wrench is unchanged).
    lw : float, optional

    Returns
    -------
    list of matplotlib artists
        The arrow has gid 'wrench-arrow', the line 'force-line'.

    Raises
    ------
    ValueError
        For a pure moment.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> [a.get_gid() for a in draw_wrench([2.5, -1, 2], line=True, window=(-1, 3, -1, 3))]   # Figure 12.20
    ['wrench-arrow', 'force-line']
    """
    base, head = wrench_arrow(wrench)
    f = head - base
    base, head = base + shift * f, head + shift * f
    ax = axes(ax)
    artists = []
    arrow = FancyArrowPatch(tuple(base), tuple(head), arrowstyle="-|>", mutation_scale=16, color=color,
                            lw=lw, zorder=3, shrinkA=0, shrinkB=0)
    arrow.set_gid("wrench-arrow")
    artists.append(ax.add_patch(arrow))
    if line:
        P = _line_of_force(base, f, _window_of(ax, window))
        if P.shape[0] == 2:
            (ln,) = ax.plot(P[:, 0], P[:, 1], "--", color=color, lw=1, zorder=2.5)
            ln.set_gid("force-line")
            artists.append(ln)
    if label:
        artists.append(ax.text(*head, f" {label}", color=color, fontsize=11, zorder=3))
    ax.update_datalim(np.array([base, head]))
    ax.autoscale_view()
    return artists


def draw_force_lines(scene, ax=None, *, window=None, length: float = 0.6, lines: bool = True, contacts=None,
                     color=NORMAL):
    """Draw the friction-cone edge wrenches of a scene's contacts as arrows on their lines of force.

    Each edge f of a contact's friction cone (the normal alone when mu = 0) is the wrench
    F = ([p] f, f) of Figure 12.19. It is drawn as an arrow of the given length from the
    contact point p along f and, optionally, as its whole directed line of force across the
    window: the picture that moment labels are read from. The edges are numbered like the
    columns of :func:`grasping.friction.friction_cone_wrenches`.

    Parameters
    ----------
    scene : grasping.scenes.Scene
        A planar scene; its contacts carry their mu.
    ax : matplotlib Axes, optional
        Where to draw; a new figure when omitted.
    window : (xmin, xmax, ymin, ymax), optional
        The box the lines of force are clipped to. By default the axes' current limits when
        the axes already hold a drawing, else a box around the contacts (which then become
        the axes' limits, as does a given window).
    length : float, optional
        Arrow length (> 0).
    lines : bool, optional
        Draw the dashed lines of force.
    contacts : iterable of int, optional
        Indices of the contacts to draw (default all).
    color : colour, optional
        Colour of the arrows.

    Returns
    -------
    list of matplotlib artists
        For the edge wrench in column j of ``friction_cone_wrenches(scene.points,
        scene.normals, scene.mu)``: its arrow from p to p + length * f (gid ``'edge-arrow-j'``)
        and its line of force (gid ``'force-line-j'``; absent when the line misses the window).

    Raises
    ------
    ValueError
        If ``scene`` is not a planar Scene, ``length`` is not positive, an index in
        ``contacts`` is out of range or ``window`` is not a box.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping.scenes.graphical import figure_12_21
    >>> artists = draw_force_lines(figure_12_21("d"), window=(-3, 1, -3, 3))
    >>> [a.get_gid() for a in artists if a.get_gid().startswith("force-line")]   # 2 friction edges + 2 normals
    ['force-line-0', 'force-line-1', 'force-line-2', 'force-line-3']
    """
    cs = planar_contacts(scene)
    length = as_scalar(length, "length", positive=True)
    chosen = set(contact_indices(contacts, len(cs)))
    ax = axes(ax)
    P = scene.points if cs else np.zeros((0, 2))
    if window is None and not ax.has_data() and cs:
        pad = max(1.0, length, float(np.ptp(P, axis=0).max()))
        lo, hi = P.min(axis=0) - pad, P.max(axis=0) + pad
        window = (lo[0], hi[0], lo[1], hi[1])
    given = window is not None
    win = _window_of(ax, window)
    artists = []
    if cs:
        F, owner = friction_cone_wrenches(P, scene.normals, scene.mu)
        for j, i in enumerate(owner.tolist()):
            if i not in chosen:
                continue
            p, f = P[i], F[1:, j]
            arrow = FancyArrowPatch(tuple(p), tuple(p + length * f), arrowstyle="-|>", mutation_scale=12,
                                    color=color, lw=1.5, zorder=3, shrinkA=0, shrinkB=0)
            arrow.set_gid(f"edge-arrow-{j}")
            artists.append(ax.add_patch(arrow))
            if lines:
                ends = _line_of_force(p, f, win)
                if ends.shape[0] == 2:
                    (ln,) = ax.plot(ends[:, 0], ends[:, 1], "--", color=_LINE_COLOUR, lw=0.9, zorder=2.5)
                    ln.set_gid(f"force-line-{j}")
                    artists.append(ln)
    if given:
        ax.set_xlim(win[0], win[1])
        ax.set_ylim(win[2], win[3])
    return artists


def draw_moment_labels(regions: MomentLabelRegions, ax=None, *, lines: bool = True, ring: bool = True,
                       both: bool = True, alpha: float = 0.35):
    """Draw the moment labels of a wrench cone: '+' and '-' regions, '±' set, lines of force.

    Parameters
    ----------
    regions : MomentLabelRegions
        From :func:`grasping.moment_labels.moment_label_regions`.
    ax : matplotlib Axes, optional
    lines : bool, optional
        Draw each generating wrench as an arrow with its directed line of force.
    ring : bool, optional
        Draw the ring at infinity, lighting the consistently labelled directions (placed as in
        :func:`grasping.plotting.cor.draw_ring`, where the label regions reach infinity).
    both : bool, optional
        Draw the '±' points.
    alpha : float, optional

    Returns
    -------
    list of matplotlib artists
        The regions carry gids 'ml-plus' and 'ml-minus'.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping.moment_labels import moment_label_regions
    >>> r = moment_label_regions([(0, 0, 1)], window=(-1, 1, -1, 1))    # Figure 12.21(a)
    >>> [a.get_gid() for a in draw_moment_labels(r) if a.get_gid() in ("ml-plus", "ml-minus")]
    ['ml-plus', 'ml-minus']
    """
    if not isinstance(regions, MomentLabelRegions):
        raise ValueError(f"regions must be MomentLabelRegions, got {type(regions).__name__}")
    ax = axes(ax)
    artists = draw_sign_regions(regions.plus, regions.minus, regions.both, regions.directions, regions.window, ax,
                                gid="ml", ring=ring, show_both=both, alpha=alpha)
    if lines:
        for w in regions.F.T:
            try:
                artists += draw_wrench(w, ax, line=True, window=regions.window)
            except ValueError:
                continue  # a pure moment has no line of force to draw
    return artists


def wrench_cone_faces(F) -> list[tuple[int, int]]:
    """The sides of the planar wrench cone pos(F), each as the pair of columns that span it.

    For a pointed cone whose columns span the wrench space, the sides are the facets of the
    convex hull (qhull) of the origin and the unit columns that pass through the origin. For a
    flat cone (columns in one plane) they are the two extreme columns, found by a 2-D hull in
    that plane. A cone that contains a line (a half-space, a wedge with a line, the whole
    space) has no such sides, and this returns [].

    Parameters
    ----------
    F : array_like, shape (3, j)
        Planar wrenches (m_z, f_x, f_y) as columns (zero columns are ignored).

    Returns
    -------
    list of (i, k)
        Column indices of F, i < k.

    Examples
    --------
    >>> wrench_cone_faces([[0, 0, 1], [1, 0, 0], [0, 1, 0]])     # the positive octant
    [(0, 1), (0, 2), (1, 2)]
    """
    from scipy.spatial import ConvexHull, QhullError

    F = as_wrench_matrix(F, "F")
    if F.shape[0] != 3:
        raise ValueError(f"F must hold planar wrenches (3 rows), got {F.shape[0]} rows")
    norms = np.linalg.norm(F, axis=0)
    keep = np.flatnonzero(norms > tolerances.ZERO * max(1.0, float(norms.max(initial=0.0))))
    if keep.size == 0:
        return []
    U = F[:, keep] / norms[keep]
    rank = np.linalg.matrix_rank(U, tol=1e-9)
    if rank == 1:
        return []  # one ray (or a line): no sides
    if rank == 2:  # flat: work in the plane's own coordinates
        basis = np.linalg.svd(U)[0][:, :2]
        pts = np.vstack([np.zeros(2), (basis.T @ U).T])
    else:
        pts = np.vstack([np.zeros(3), U.T])
    try:
        hull = ConvexHull(pts)
    except QhullError:
        return []
    if 0 not in hull.vertices:
        return []  # the origin is inside the hull or on a face: the cone contains a line
    if rank == 2:
        ends = sorted({int(v) for s in hull.simplices if 0 in s for v in s if v != 0})
        return [(int(keep[ends[0] - 1]), int(keep[ends[1] - 1]))] if len(ends) == 2 else []
    faces = set()
    for simplex, eq in zip(hull.simplices, hull.equations):
        if 0 in simplex:
            # columns on this side of the cone: every generator on the facet's plane
            on = np.flatnonzero(np.abs(eq[:3] @ U) <= 1e-9)
            # its two extreme generators span the side
            if on.size >= 2:
                d = U[:, on]
                ref = d[:, 0]
                perp = np.cross(eq[:3], ref)
                ang = np.arctan2(perp @ d, ref @ d)
                faces.add(tuple(sorted((int(keep[on[np.argmin(ang)]]), int(keep[on[np.argmax(ang)]])))))
    return sorted(faces)


def draw_wrench_cone(F, ax=None, *, color=NORMAL, label: str | None = None, alpha: float = 0.25):
    """Draw the cone of planar wrenches pos(F) in (m_z, f_x, f_y) axes, cut at unit length.

    Each column is drawn as a unit line from the origin; each side of the cone (see
    :func:`wrench_cone_faces`) as a translucent triangle between the origin and its two
    spanning columns. A flat cone shows one triangle: a wedge (Figure 12.19(b)).

    Parameters
    ----------
    F : array_like, shape (3, j)
        Planar wrenches as columns.
    ax : matplotlib 3-D Axes, optional
        Where to draw; a new 3-D figure when omitted.
    color : colour, optional
    label : str, optional
        Legend label of the first generator line.
    alpha : float, optional
        Opacity of the sides.

    Returns
    -------
    list of matplotlib artists
        The sides (gid ``'face'``, absent when the cone has none) and one line per non-zero
        column (gid ``'generator-k'``, k the column).

    Raises
    ------
    ValueError
        If F is not a finite 3 x j matrix or ``ax`` is not 3-D.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> [a.get_gid() for a in draw_wrench_cone([[0, 0], [1, 0], [0, 1]])]
    ['face', 'generator-0', 'generator-1']
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    faces = wrench_cone_faces(F)
    F = as_wrench_matrix(F, "F")
    alpha = as_scalar(alpha, "alpha", minimum=0.0)
    if ax is None:
        import matplotlib.pyplot as plt

        ax = plt.figure(figsize=(5, 4.5)).add_subplot(projection="3d")
    elif getattr(ax, "name", "") != "3d":
        raise ValueError("ax must be a 3-D Axes (projection='3d')")
    norms = np.linalg.norm(F, axis=0)
    artists = []
    if faces:
        tris = [[np.zeros(3), F[:, i] / norms[i], F[:, k] / norms[k]] for i, k in faces]
        art = ax.add_collection3d(Poly3DCollection(tris, facecolor=color, edgecolor=color, alpha=alpha))
        art = art or ax.collections[-1]
        art.set_gid("face")
        artists.append(art)
    first = True
    for k in range(F.shape[1]):
        if norms[k] <= tolerances.ZERO:
            continue
        u = F[:, k] / norms[k]
        (line,) = ax.plot(*np.column_stack([np.zeros(3), u]), color=color, lw=2, label=label if first else None)
        line.set_gid(f"generator-{k}")
        artists.append(line)
        first = False
    ax.set_xlabel("$m_z$")
    ax.set_ylabel("$f_x$")
    ax.set_zlabel("$f_y$")
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-1, 1)
    return artists


def draw_wrench_set(W, ax=None, *, f_max: float = 1.0, ball: bool = True, labels: bool = True):
    """Draw the set CF of Section 12.1.7.3 in a two-dimensional wrench space (Figure 12.17).

    CF = {sum_i f_i w_i : 0 <= f_i <= f_max} is the polygon (a zonotope) whose corners are
    the sums over subsets of the w_i; it is the convex hull (qhull) of those 2^j sums. Drawn:
    the polygon, each w_i as an arrow from the origin, and the largest disk about the origin
    inside CF, whose radius d (the grasp metric) is the distance from the origin to the
    nearest edge line (0 when the origin is not inside).

    Parameters
    ----------
    W : array_like, shape (2, j)
        The wrenches as columns (1 <= j <= 12).
    ax : matplotlib Axes, optional
    f_max : float, optional
        The largest contact force (> 0).
    ball : bool, optional
        Draw the inscribed disk (dashed).
    labels : bool, optional
        Write w_1, w_2, ... beside the arrows.

    Returns
    -------
    (artists, d)
        The artists (gids ``'set'``, ``'wrench-i'``, ``'ball'``) and the radius d.

    Raises
    ------
    ValueError
        If W is not a finite 2 x j matrix with 1 <= j <= 12, or ``f_max`` is not positive.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> artists, d = draw_wrench_set([[1, 0, -1], [0, 1, -1]])
    >>> round(d, 4), [a.get_gid() for a in artists][:2]
    (0.7071, ['set', 'wrench-0'])
    """
    from matplotlib.patches import Circle as CirclePatch
    from scipy.spatial import ConvexHull, QhullError

    from .._validate import as_float_array

    W = as_float_array(W, "W")
    if W.ndim != 2 or W.shape[0] != 2 or not 1 <= W.shape[1] <= 12:
        raise ValueError(f"W must be a 2 x j matrix of wrenches as columns, 1 <= j <= 12; got shape {W.shape}")
    f_max = as_scalar(f_max, "f_max", positive=True)
    j = W.shape[1]
    choose = (np.arange(2 ** j)[:, None] >> np.arange(j)) & 1          # every subset of the wrenches
    corners = f_max * choose @ W.T
    ax = axes(ax)
    artists = []
    try:
        hull = ConvexHull(corners)
        loop = corners[np.append(hull.vertices, hull.vertices[0])]
        d = max(0.0, float(np.min(-hull.equations[:, -1])))
    except QhullError:  # a flat set: a segment with no inside
        order = np.lexsort(corners.T[::-1])
        loop, d = corners[[order[0], order[-1]]], 0.0
    (poly,) = ax.fill(loop[:, 0], loop[:, 1], facecolor="#cfd8e3", edgecolor="#34495e", label="CF")
    poly.set_gid("set")
    artists.append(poly)
    for i, w in enumerate(W.T):
        arrow = ax.annotate("", xy=f_max * w, xytext=(0, 0),
                            arrowprops=dict(arrowstyle="-|>", color=NORMAL, lw=1.5))
        arrow.set_gid(f"wrench-{i}")
        artists.append(arrow)
        if labels:
            artists.append(ax.text(*(1.12 * f_max * w), f"$w_{i + 1}$", ha="center", va="center"))
    if ball and d > 0:
        disk = ax.add_patch(CirclePatch((0, 0), d, fill=False, ls="--", color="#7d3c98", label=f"d = {d:.4f}"))
        disk.set_gid("ball")
        artists.append(disk)
    artists.append(ax.plot(0, 0, "k+")[0])
    ax.margins(0.12)
    return artists, d
