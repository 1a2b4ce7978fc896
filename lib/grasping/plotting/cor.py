"""Drawing CoR regions: shaded '+' and '-' polygons, '±' lines, the ring at infinity, mode labels."""

from __future__ import annotations

import numpy as np
from matplotlib.patches import FancyArrowPatch
from matplotlib.patches import Polygon as PolygonPatch

from .._geometry import check_window
from ..cor import CoR, CoRRegion, HalfPlaneRegion, LinearSet, ModeCell
from ._common import BODY_EDGE, BOTH, MINUS, PLUS, axes

__all__ = ["INFINITY", "draw_cor_region", "draw_cor", "draw_region", "draw_ring", "draw_sign_regions", "ring_geometry"]

#: Colour of translations (CoRs at infinity) on the ring.
INFINITY = BODY_EDGE
_COLOURS = {"+": PLUS, "-": MINUS, "0": INFINITY, "±": BOTH}
_HATCH = {"+": "//", "-": "\\\\"}


def draw_region(region: HalfPlaneRegion, ax=None, *, color=None, alpha: float = 0.35,
                hatch: bool = True, gid: str | None = None, label_sign: bool = True):
    """Draw one window-clipped region: a shaded polygon, or a thick segment or dot if degenerate.

    Parameters
    ----------
    region : HalfPlaneRegion
    ax : matplotlib Axes, optional
    color : colour, optional
        Default: the sign's colour ('+' PLUS, '-' MINUS).
    alpha : float, optional
        Fill opacity.
    hatch : bool, optional
        Hatch the polygon ('//' for '+', '\\\\' for '-').
    gid : str, optional
        Set on the main artist so that it can be found again (default ``'region-' + sign``).
    label_sign : bool, optional
        Write the sign at the polygon's centroid.

    Returns
    -------
    list of matplotlib artists
        Empty when nothing of the region is inside its window.

    Raises
    ------
    ValueError
        If ``region`` is not a HalfPlaneRegion.

    Examples
    --------
    The '+' CoRs of Example 12.5, shaded and marked with their sign:

    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping.contact import contact_wrenches
    >>> from grasping.cor import cor_region
    >>> F = contact_wrenches([(0, 0), (2, 0), (1.25, 1.75)], [(0, 1), (0, 1), (-np.sqrt(0.5), -np.sqrt(0.5))])
    >>> [a.get_gid() for a in draw_region(cor_region(F, window=(-2, 4, -2, 4)).plus)][:1]
    ['region-+']
    """
    if not isinstance(region, HalfPlaneRegion):
        raise ValueError(f"region must be a HalfPlaneRegion, got {type(region).__name__}")
    ax = axes(ax)
    color = _COLOURS.get(region.sign, BOTH) if color is None else color
    gid = f"region-{region.sign}" if gid is None else gid
    P = region.polygon
    artists = []
    if P.shape[0] >= 3:
        patch = PolygonPatch(P, closed=True, facecolor=color, edgecolor=color, alpha=alpha, lw=1.2,
                             hatch=_HATCH.get(region.sign) if hatch else None, zorder=1.2)
        patch.set_gid(gid)
        artists.append(ax.add_patch(patch))
        centre = P.mean(axis=0)
    elif P.shape[0] == 2:
        (line,) = ax.plot(P[:, 0], P[:, 1], "-", color=color, lw=4, alpha=0.8, solid_capstyle="round", zorder=1.3)
        line.set_gid(gid)
        artists.append(line)
        centre = P.mean(axis=0)
    elif P.shape[0] == 1:
        (dot,) = ax.plot(P[:, 0], P[:, 1], "o", color=color, ms=8, zorder=1.3)
        dot.set_gid(gid)
        artists.append(dot)
        centre = P[0]
    else:
        return artists
    if label_sign:
        artists.append(ax.text(*centre, region.sign, color=color, fontsize=16, fontweight="bold",
                               ha="center", va="center", zorder=2))
    return artists


def _draw_both(both: LinearSet, window, ax, gid: str):
    artists = []
    P = both.clip(window)
    if both.kind == "line" and P.shape[0] == 2:
        (line,) = ax.plot(P[:, 0], P[:, 1], "--", color=BOTH, lw=2, zorder=1.5)
        line.set_gid(gid)
        artists.append(line)
        mid = P.mean(axis=0)
        artists.append(ax.text(*mid, "±", color=BOTH, fontsize=13, ha="left", va="bottom", zorder=2))
    elif P.shape[0] == 1 or (both.kind == "line" and P.shape[0]):
        (dot,) = ax.plot(P[:1, 0], P[:1, 1], "o", color=BOTH, ms=7, zorder=1.6)
        dot.set_gid(gid)
        artists.append(dot)
        artists.append(ax.text(*P[0], " ±", color=BOTH, fontsize=13, ha="left", va="bottom", zorder=2))
    return artists


def ring_geometry(window) -> tuple:
    """Centre and radius of the ring at infinity drawn around a window (just outside its corners).

    Parameters
    ----------
    window : (xmin, xmax, ymin, ymax)

    Returns
    -------
    (ndarray of shape (2,), float)
        The ring's centre (the window's middle) and radius (1.05 half-diagonals).

    Examples
    --------
    >>> centre, radius = ring_geometry((-1, 1, -1, 1))
    >>> centre, round(float(radius / np.sqrt(2)), 6)
    (array([0., 0.]), 1.05)
    """
    x0, x1, y0, y1 = (float(v) for v in window)
    centre = np.array([0.5 * (x0 + x1), 0.5 * (y0 + y1)])
    return centre, 0.5 * float(np.hypot(x1 - x0, y1 - y0)) * 1.05


def _ring_arc(centre, radius, start, end, n=64):
    t = np.linspace(start, end, max(2, int(n * max(end - start, 0.05) / np.pi) + 2))
    return centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t)


def draw_ring(arcs, window, ax=None, *, color=INFINITY, gid: str = "ring", arrows: bool = True):
    """Draw the ring at infinity around a window and light up the arcs of feasible translations.

    The ring stands for the points at infinity. A '+' CoR running off to infinity in the
    direction u approaches the translation along u turned clockwise by 90 degrees, and so does
    a '-' CoR running off in the direction -u. So a translation direction d is lit at ring
    angle angle(d) + 90 deg (where the '+' region reaches infinity) and at angle(d) - 90 deg
    (where the '-' region does), with an arrow along d; a '+' and a '-' region that wrap
    around infinity visibly meet the same lit arc.

    Parameters
    ----------
    arcs : sequence of (start, end)
        Translation directions in radians, as in ``CoRRegion.translations`` or
        ``MomentLabelRegions.directions``.
    window : (xmin, xmax, ymin, ymax)
    ax : matplotlib Axes, optional
    color : colour, optional
    gid : str, optional
        Prefix of the artists' gids: ``gid`` for the ring, ``gid + '-arc'`` for lit arcs.
    arrows : bool, optional
        Draw an arrow along each lit arc's middle translation direction.

    Returns
    -------
    list of matplotlib artists

    Examples
    --------
    Translations with directions between 0 and 90 degrees light two quarter arcs, where the '+'
    and the '-' regions would reach them:

    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> [a.get_gid() for a in draw_ring([(0.0, np.pi / 2)], (-1, 1, -1, 1))][:3]
    ['ring', 'ring-arc', None]
    """
    ax = axes(ax)
    centre, radius = ring_geometry(window)
    artists = []
    x, y = _ring_arc(centre, radius, 0.0, 2 * np.pi, 180)
    (ring,) = ax.plot(x, y, "-", color="0.6", lw=1, zorder=0.2)
    ring.set_gid(gid)
    artists.append(ring)
    for start, end in arcs:
        for shift in (np.pi / 2, -np.pi / 2):
            a, b = start + shift, end + shift
            if end - start <= 1e-9:
                px, py = centre + radius * np.array([np.cos(a), np.sin(a)])
                (mark,) = ax.plot([px], [py], "o", color=color, ms=7, zorder=1.8)
            else:
                xs, ys = _ring_arc(centre, radius, a, b)
                (mark,) = ax.plot(xs, ys, "-", color=color, lw=5, solid_capstyle="round", zorder=1.8)
            mark.set_gid(f"{gid}-arc")
            artists.append(mark)
            if arrows:
                mid = 0.5 * (start + end)
                d = np.array([np.cos(mid), np.sin(mid)])
                at = centre + radius * np.array([np.cos(mid + shift), np.sin(mid + shift)])
                arrow = FancyArrowPatch(at - 0.08 * radius * d, at + 0.08 * radius * d, arrowstyle="-|>",
                                        mutation_scale=12, color=color, lw=1.5, zorder=1.9)
                artists.append(ax.add_patch(arrow))
    ax.set_xlim(centre[0] - 1.08 * radius, centre[0] + 1.08 * radius)
    ax.set_ylim(centre[1] - 1.08 * radius, centre[1] + 1.08 * radius)
    return artists


def draw_sign_regions(plus: HalfPlaneRegion, minus: HalfPlaneRegion, both: LinearSet, arcs, window, ax=None, *,
                      gid: str = "cor", ring: bool = True, show_both: bool = True, alpha: float = 0.35):
    """Draw a '+' and a '-' region, the '±' set and the ring at infinity, all clipped to one window.

    CoR regions and moment-label regions are the same picture (the '+' labels of a wrench
    cone are the '+' CoRs of the twists it resists), so both are drawn by this function.

    Parameters
    ----------
    plus, minus : HalfPlaneRegion
        The '+' and '-' regions (their polygons already clipped to ``window``).
    both : LinearSet
        The '±' set: a dashed line or a dot.
    arcs : sequence of (start, end)
        Directions lit on the ring at infinity (see :func:`draw_ring`).
    window : (xmin, xmax, ymin, ymax)
    ax : matplotlib Axes, optional
    gid : str, optional
        Prefix of the gids: ``gid + '-plus'``, ``gid + '-minus'``, ``gid + '-both'``.
    ring : bool, optional
        Draw the ring at infinity (which sets the limits around it); otherwise the axes
        limits become the window.
    show_both : bool, optional
        Draw the '±' set.
    alpha : float, optional
        Fill opacity of the polygons.

    Returns
    -------
    list of matplotlib artists

    Raises
    ------
    ValueError
        If a region is not a HalfPlaneRegion, ``both`` not a LinearSet or ``window`` not a box.

    Examples
    --------
    The moment labels of one upward force along the y-axis (Figure 12.21(a)), without the ring:

    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping.moment_labels import moment_label_regions
    >>> m = moment_label_regions([(0, 0, 1)], window=(-2, 2, -1, 1))
    >>> artists = draw_sign_regions(m.plus, m.minus, m.both, m.directions, m.window, gid="ml", ring=False)
    >>> [a.get_gid() for a in artists if a.get_gid()], tuple(map(float, artists[0].axes.get_xlim()))
    (['ml-plus', 'ml-minus', 'ml-both'], (-2.0, 2.0))
    """
    if not isinstance(both, LinearSet):
        raise ValueError(f"both must be a LinearSet, got {type(both).__name__}")
    window = check_window(window)
    ax = axes(ax)
    artists = []
    artists += draw_region(plus, ax, alpha=alpha, gid=f"{gid}-plus")
    artists += draw_region(minus, ax, alpha=alpha, gid=f"{gid}-minus")
    if show_both:
        artists += _draw_both(both, window, ax, f"{gid}-both")
    if ring:
        artists += draw_ring(arcs, window, ax)
    else:
        x0, x1, y0, y1 = window
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    return artists


def _cell_anchor(cell: ModeCell, window):
    g = cell.geometry
    if cell.kind in ("area", "edge", "vertex"):
        return g.mean(axis=0) if g.shape[0] else None
    if cell.kind in ("arc", "direction"):
        centre, radius = ring_geometry(window)
        mid = 0.5 * (g[0] + g[1]) + np.pi / 2
        return centre + 0.92 * radius * np.array([np.cos(mid), np.sin(mid)])
    return None


def draw_cor(cor: CoR, ax=None, *, window=None, label: str | None = None, color=None):
    """Mark one CoR: a dot with its sign (or, for a translation, an arrow on the ring).

    Parameters
    ----------
    cor : CoR
    ax : matplotlib Axes, optional
    window : (xmin, xmax, ymin, ymax), optional
        Needed for a translation, whose arrow sits on the window's ring.
    label : str, optional
        Text beside the mark (default: the sign).
    color : colour, optional

    Returns
    -------
    list of matplotlib artists

    Raises
    ------
    ValueError
        If ``cor`` is not a CoR, or it is a translation and ``window`` is missing.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> [a.get_gid() for a in draw_cor(CoR((2.0, 1.0), None, "+"))]
    ['cor', None]
    >>> [a.get_gid() for a in draw_cor(CoR(None, (0.6, 0.8), "0"), window=(-1, 1, -1, 1))]   # on the ring
    ['cor', None]
    """
    if not isinstance(cor, CoR):
        raise ValueError(f"cor must be a CoR, got {type(cor).__name__}")
    ax = axes(ax)
    color = _COLOURS[cor.sign] if color is None else color
    text = cor.sign if label is None else label
    if cor.sign != "0":
        (dot,) = ax.plot(*cor.point, "o", color=color, ms=6, mec="black", zorder=3)
        dot.set_gid("cor")
        return [dot, ax.text(cor.point[0], cor.point[1], f"  {text}", color=color, fontsize=11,
                             ha="left", va="center", zorder=3)]
    if window is None:
        raise ValueError("window is needed to draw a translation (a CoR at infinity) on the ring")
    centre, radius = ring_geometry(window)
    d = np.array(cor.direction)
    at = centre + radius * np.array([-d[1], d[0]])  # d turned by +90 deg: where '+' CoRs approach it
    arrow = FancyArrowPatch(at - 0.1 * radius * d, at + 0.1 * radius * d, arrowstyle="-|>",
                            mutation_scale=14, color=color, lw=2, zorder=3)
    arrow.set_gid("cor")
    return [ax.add_patch(arrow), ax.text(*(at * 0.95 + centre * 0.05), text, color=color, fontsize=10, zorder=3)]


def draw_cor_region(region: CoRRegion, ax=None, *, cells=None, ring: bool = True, both: bool = True,
                    alpha: float = 0.35, mode_fontsize: float = 8):
    """Draw a CoR region: '+' and '-' polygons, the '±' set, the ring at infinity, mode labels.

    Parameters
    ----------
    region : CoRRegion
        From :func:`grasping.cor.cor_region` (polygons are drawn as clipped to its window).
    ax : matplotlib Axes, optional
    cells : sequence of ModeCell, optional
        From :func:`grasping.cor.cor_mode_cells`: each cell inside the window gets its mode
        written at its middle (areas, edges, vertices) or on the ring (translations).
    ring : bool, optional
        Draw the ring at infinity with the feasible translations lit (see :func:`draw_ring`).
    both : bool, optional
        Draw the '±' set (dashed line or dot).
    alpha : float, optional
        Fill opacity of the polygons.
    mode_fontsize : float, optional

    Returns
    -------
    list of matplotlib artists
        The '+' and '-' artists carry gids 'cor-plus' and 'cor-minus', the '±' set 'cor-both',
        the ring 'ring' and its lit arcs 'ring-arc'.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping.cor import cor_region
    >>> r = cor_region([[0], [0], [1]], window=(-1, 1, -1, 1))   # one contact, Figure 12.11
    >>> artists = draw_cor_region(r)
    >>> [a.get_gid() for a in artists if a.get_gid()][:3]
    ['cor-plus', 'cor-minus', 'cor-both']
    """
    if not isinstance(region, CoRRegion):
        raise ValueError(f"region must be a CoRRegion, got {type(region).__name__}")
    ax = axes(ax)
    artists = draw_sign_regions(region.plus, region.minus, region.both, region.translations, region.window, ax,
                                gid="cor", ring=ring, show_both=both, alpha=alpha)
    for cell in cells or ():
        if not isinstance(cell, ModeCell):
            raise ValueError(f"cells must hold ModeCell objects, got {type(cell).__name__}")
        anchor = _cell_anchor(cell, region.window)
        if anchor is None:
            continue
        t = ax.text(*anchor, cell.mode, fontsize=mode_fontsize, color=_COLOURS[cell.sign], ha="center",
                    va="center", zorder=4, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.7))
        t.set_gid(f"mode-{cell.kind}")
        artists.append(t)
    return artists
