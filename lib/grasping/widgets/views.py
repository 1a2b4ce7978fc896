"""Matplotlib views of the widget models: artists made once, then updated in place after every change.

A view draws a :class:`~grasping.widgets.models.CoRModel` or
:class:`~grasping.widgets.models.MomentLabelModel` on one axes and subscribes to it: each
change moves the existing artists (``set_xy``, ``set_data``, ``set_positions``) instead of
clearing the axes, so that a drag redraws quickly. Colours are those of
:mod:`grasping.plotting`. Views import matplotlib but not ipywidgets, and work on any canvas
(Agg for static pictures, ipympl's in a live notebook).
"""

from __future__ import annotations

import io
import textwrap

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator
from matplotlib.patches import Circle, FancyArrowPatch
from matplotlib.patches import Polygon as PolygonPatch

from .. import tolerances
from ..cor import LinearSet
from ..moment_labels import wrench_arrow
from ..plotting._common import BODY, BODY_EDGE, BOTH, FINGER, MINUS, NORMAL, PLUS
from ..scenes import triangle_finger
from .models import CoRModel, MomentLabelModel

__all__ = ["CoRView", "MomentLabelView", "new_figure"]

SIGN_COLOURS = {"+": PLUS, "-": MINUS, "±": BOTH, "0": BODY_EDGE, "": "0.25"}
SUPPORTED = "#1e8449"
UNSUPPORTED = "#17202a"
_LINE_COLOUR = "0.45"


def new_figure(figsize=(5.6, 5.4), dpi: float = 100):
    """A matplotlib Figure on an Agg canvas, made without pyplot (no global state, never shown)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def _shown(sign: str) -> str:
    return sign.replace("-", "\u2212")


class _Piece:
    """One window-clipped region drawn in place: a filled polygon, or a thick segment or dot."""

    def __init__(self, ax, sign: str, gid: str, alpha: float, hatch: bool, clip):
        color = SIGN_COLOURS[sign]
        self.sign = sign
        self.patch = PolygonPatch(np.zeros((3, 2)), closed=True, facecolor=color, edgecolor=color, alpha=alpha,
                                  lw=1.0, hatch=("//" if sign == "+" else "\\\\") if hatch else None, zorder=1.2,
                                  visible=False)
        self.patch.set_gid(gid)
        ax.add_patch(self.patch)
        (self.line,) = ax.plot([], [], "-", color=color, lw=4, alpha=0.8, solid_capstyle="round", zorder=1.3,
                               visible=False)
        self.line.set_gid(gid + "-thin")
        self.text = ax.text(0, 0, _shown(sign), color=color, fontsize=16, fontweight="bold", ha="center",
                            va="center", zorder=2, visible=False)
        clip(self.patch)
        clip(self.line)

    def set(self, P, visible: bool = True):
        k = P.shape[0] if visible else 0
        self.patch.set_visible(k >= 3)
        self.line.set_visible(k in (1, 2))
        self.text.set_visible(k >= 1)
        if k >= 3:
            self.patch.set_xy(P)
        elif k:
            self.line.set_data(P[:, 0], P[:, 1])
            self.line.set_marker("o" if k == 1 else "None")
        if k:
            self.text.set_position(tuple(self._inside(P.mean(axis=0))))

    #: Where the sign is written must stay inside the ring; set by the view.
    _inside = staticmethod(lambda q: q)


class _Pool:
    """Artists of one kind made on demand; unused ones are hidden, never removed."""

    def __init__(self, make):
        self._make = make
        self.items = []

    def take(self, count: int):
        while len(self.items) < count:
            self.items.append(self._make())
        for a in self.items[count:]:
            a.set_visible(False)
        for a in self.items[:count]:
            a.set_visible(True)
        return self.items[:count]


class _View:
    """What both views share: body, contacts with normals and fingers, the ring, probe and sketch."""

    #: Click radius (in data units, as a fraction of the window's width) for picking a contact.
    PICK = 0.04
    #: Draw each contact's inward normal as an arrow.
    show_normals = True

    def __init__(self, model, ax=None, *, reveal: bool = True, alpha: float = 0.35, hatch: bool = False,
                 normal_lines: bool = True, figsize=(5.6, 5.4)):
        self.model = model
        if ax is None:
            ax = new_figure(figsize).add_subplot(1, 1, 1)
        self.ax = ax
        self.figure = ax.figure
        self.reveal = bool(reveal)
        self.normal_lines = bool(normal_lines)
        self.selected = None
        self.probe = None
        self.window = model.window
        x0, x1, y0, y1 = self.window
        self.size = max(x1 - x0, y1 - y0)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=7)
        # few ticks and a figure-level title keep each redraw cheap (tick labels dominate a draw)
        ax.xaxis.set_major_locator(MaxNLocator(5))
        ax.yaxis.set_major_locator(MaxNLocator(5))
        ax.grid(True, color="0.92", lw=0.6, zorder=0)
        # the ring at infinity is the disk inscribed in the window; regions are clipped to it
        self.centre = np.array([0.5 * (x0 + x1), 0.5 * (y0 + y1)])
        self.radius = 0.5 * min(x1 - x0, y1 - y0)
        self.disk = Circle(tuple(self.centre), self.radius, transform=ax.transData)
        r = 1.04 * self.radius
        ax.set_xlim(self.centre[0] - r, self.centre[0] + r)
        ax.set_ylim(self.centre[1] - r, self.centre[1] + r)
        self.figure.subplots_adjust(left=0.08, right=0.98, bottom=0.06, top=0.92)
        t = np.linspace(0.0, 2.0 * np.pi, 181)
        (self.ring,) = ax.plot(self.centre[0] + self.radius * np.cos(t), self.centre[1] + self.radius * np.sin(t),
                               "-", color="0.6", lw=1, zorder=0.2)
        self.ring.set_gid("ring")
        self.body = None
        if model.body is not None:
            self.body = ax.add_patch(PolygonPatch(model.body, closed=True, facecolor=BODY, edgecolor=BODY_EDGE,
                                                  lw=1.5, alpha=0.9, zorder=0.5))
        self.plus = _Piece(ax, "+", self._gid("plus"), alpha, hatch, self._clip)
        self.minus = _Piece(ax, "-", self._gid("minus"), alpha, hatch, self._clip)
        self.plus._inside = self.minus._inside = self._pull_inside
        self.both = self._clip(ax.plot([], [], "--", color=BOTH, lw=2, zorder=1.5, visible=False)[0])
        self.both.set_gid(self._gid("both"))
        self.arcs = _Pool(lambda: ax.plot([], [], "-", color=BODY_EDGE, lw=5, solid_capstyle="round", zorder=1.8,
                                          gid="ring-arc")[0])
        self.lines = _Pool(lambda: self._clip(ax.plot([], [], "--", color=_LINE_COLOUR, lw=0.9, zorder=2.4)[0]))
        self.fingers = _Pool(lambda: ax.add_patch(PolygonPatch(np.zeros((3, 2)), closed=True, facecolor=FINGER,
                                                               edgecolor="black", lw=0.8, zorder=2.6)))
        self.arrows = _Pool(lambda: ax.add_patch(FancyArrowPatch((0, 0), (1, 0), arrowstyle="-|>", mutation_scale=12,
                                                                 color=NORMAL, lw=1.5, zorder=3, shrinkA=0,
                                                                 shrinkB=0)))
        self.names = _Pool(lambda: ax.text(0, 0, "", fontsize=9, ha="center", va="center", zorder=6))
        (self.dots,) = ax.plot([], [], "o", color="black", ms=4, zorder=5)
        (self.pick,) = ax.plot([], [], "o", mfc="none", mec="#f1c40f", mew=2.5, ms=13, zorder=5.5)
        (self.probe_mark,) = ax.plot([], [], "x", color="black", ms=9, mew=2, zorder=7)
        self.probe_text = ax.text(0.01, 0.99, "", transform=ax.transAxes, fontsize=8, ha="left", va="top", zorder=8,
                                  bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.7", alpha=0.85))
        self.sketch_marks = {s: ax.plot([], [], "o", color=SIGN_COLOURS[s], mec="black", ms=8, zorder=7.5)[0]
                             for s in ("+", "-", "±", "", "0")}
        self.sketch_text = _Pool(lambda: ax.text(0, 0, "", fontsize=9, ha="left", va="bottom", zorder=7.6,
                                                 fontweight="bold"))
        self.sketch_arrows = _Pool(lambda: ax.add_patch(FancyArrowPatch(
            (0, 0), (1, 0), arrowstyle="-|>", mutation_scale=16, color=SIGN_COLOURS["0"], lw=2.5, zorder=7.5,
            shrinkA=0, shrinkB=0, gid="sketch-translation")))
        self.title = self.figure.text(0.5, 0.985, "", fontsize=9, ha="center", va="top")
        self._callback = model.observe(self._on_change)
        self.update()

    def _gid(self, what: str) -> str:
        raise NotImplementedError

    def _clip(self, artist):
        artist.set_clip_path(self.disk)
        return artist

    def _pull_inside(self, q):
        """A label position: ``q``, or the point 85% of the way from the centre to the ring toward it."""
        d = np.asarray(q, dtype=float) - self.centre
        r = float(np.hypot(*d))
        return q if r <= 0.85 * self.radius else self.centre + d * (0.85 * self.radius / r)

    # ---- model events
    def _on_change(self, model, change):
        if change == "sketch":
            self.update_sketch()
        else:
            self.update()

    def close(self):
        """Stop following the model."""
        self.model.unobserve(self._callback)

    # ---- shared pieces
    def _update_contacts(self):
        m = self.model
        P, N = m.points, m.normals
        L = 0.09 * self.size
        for arrow, p, n in zip(self.arrows.take(len(P) if self.show_normals else 0), P, N):
            arrow.set_positions(tuple(p), tuple(p + L * n))
        for patch, p, n in zip(self.fingers.take(len(P)), P, N):
            patch.set_xy(np.asarray(triangle_finger(p, n, size=0.05 * self.size).shape.vertices))
        for text, p, n, name in zip(self.names.take(len(P)), P, N, m.names):
            text.set_position(tuple(p - 0.07 * self.size * n + 0.03 * self.size * np.array([-n[1], n[0]])))
            text.set_text(name)
        self.dots.set_data(P[:, 0], P[:, 1])
        lines = self.lines.take(len(P) if self.normal_lines else 0)
        for line, p, n in zip(lines, P, N):
            self._set_line(line, p, n)
        if self.selected is not None and self.selected < len(P):
            self.pick.set_data([P[self.selected, 0]], [P[self.selected, 1]])
        else:
            self.pick.set_data([], [])

    def _set_line(self, line, p, u):
        seg = LinearSet("line", point=np.asarray(p, float), direction=np.asarray(u, float)).clip(self.window)
        line.set_visible(seg.shape[0] == 2)
        if seg.shape[0] == 2:
            line.set_data(seg[:, 0], seg[:, 1])

    def _update_ring(self, arcs):
        arcs = list(arcs) if self.reveal else []
        marks = self.arcs.take(2 * len(arcs))
        for k, (start, end) in enumerate(arcs):
            for j, shift in enumerate((np.pi / 2, -np.pi / 2)):  # where the '+' and the '-' regions reach infinity
                t = np.linspace(start + shift, end + shift, max(2, int(32 * (end - start) / np.pi) + 2))
                mark = marks[2 * k + j]
                mark.set_data(self.centre[0] + self.radius * np.cos(t), self.centre[1] + self.radius * np.sin(t))
                mark.set_marker("o" if end - start <= tolerances.ZERO else "None")

    def _update_both(self, both):
        P = both.clip(self.window) if (both is not None and self.reveal) else np.zeros((0, 2))
        if both is not None and both.kind == "plane":
            P = np.zeros((0, 2))  # every point: nothing to single out
        self.both.set_visible(P.shape[0] > 0)
        if P.shape[0]:
            self.both.set_data(P[:, 0], P[:, 1])
            self.both.set_marker("o" if P.shape[0] == 1 else "None")
            self.both.set_linestyle("--" if P.shape[0] == 2 else "None")

    def select(self, i):
        """Highlight contact i (None: no highlight)."""
        self.selected = i
        self._update_contacts()

    def set_probe(self, point):
        """Mark ``point`` and write the model's readout there (None: clear)."""
        self.probe = None if point is None else np.asarray(point, dtype=float)
        if self.probe is None:
            self.probe_mark.set_data([], [])
            self.probe_text.set_text("")
            self.probe_text.set_visible(False)
            return
        self.probe_mark.set_data([self.probe[0]], [self.probe[1]])
        self.probe_text.set_visible(self.reveal)
        self.probe_text.set_text(self.model.describe(self.probe) if self.reveal else "")

    def translation_anchor(self, direction):
        """Where a sketched translation along ``direction`` is drawn: an arrow along it near the ring."""
        d = np.asarray(direction, dtype=float)
        d = d / np.hypot(*d)
        return self.centre + 0.72 * self.radius * d, self.centre + 0.94 * self.radius * d

    def update_sketch(self):
        """Redraw the sketch's labelled items: points as dots, translations as arrows near the ring."""
        answer = self.model.answer()
        items = [it for it in answer if "point" in it]
        moves = [it for it in answer if "direction" in it]
        by = {s: [] for s in self.sketch_marks}
        for it in items:
            by[it.get("sign", it.get("label"))].append(it["point"])
        for s, mark in self.sketch_marks.items():
            P = np.array(by[s], dtype=float).reshape(-1, 2)
            mark.set_data(P[:, 0], P[:, 1])
        for arrow, it in zip(self.sketch_arrows.take(len(moves)), moves):
            arrow.set_positions(*self.translation_anchor(it["direction"]))
        texts = self.sketch_text.take(len(items) + len(moves))
        for text, it in zip(texts, items):
            sign = it.get("sign", it.get("label"))
            words = _shown(sign) if sign else "no label"
            if it.get("mode"):
                words += " " + it["mode"]
            text.set_position((it["point"][0] + 0.015 * self.size, it["point"][1] + 0.015 * self.size))
            text.set_text(words)
            text.set_color(SIGN_COLOURS[sign])
        for text, it in zip(texts[len(items):], moves):
            tail, _ = self.translation_anchor(it["direction"])
            text.set_position((tail[0] + 0.015 * self.size, tail[1] + 0.015 * self.size))
            text.set_text("translation" + (" " + it["mode"] if it.get("mode") else ""))
            text.set_color(SIGN_COLOURS["0"])
        self._update_title()

    def _update_title(self):
        if self.reveal:
            self.title.set_text(textwrap.fill(self.model.verdict(), 80))
        else:
            n = len(self.model.answer())
            self.title.set_text(f"Sketch: {n} labelled item{'s' if n != 1 else ''}")

    def update(self):
        """Move every artist to the model's current state."""
        raise NotImplementedError

    def draw(self):
        """Redraw the canvas now (Agg) or soon (interactive canvases)."""
        self.figure.canvas.draw_idle()

    def png(self, dpi=None) -> bytes:
        """The picture as PNG bytes."""
        buf = io.BytesIO()
        self.figure.savefig(buf, format="png", dpi=dpi or self.figure.dpi)
        return buf.getvalue()

    # ---- picking on the canvas
    def contact_at(self, point):
        """The contact whose point lies within the pick radius of ``point``, or None."""
        return self.model.nearest_contact(point, within=self.PICK * self.size)

    def normal_tip_at(self, point):
        """The contact whose normal arrow's tip lies within the pick radius of ``point``, or None."""
        q = np.asarray(point, dtype=float)
        m = self.model
        if m.count == 0:
            return None
        tips = m.points + 0.09 * self.size * m.normals
        d = np.hypot(*(tips - q).T)
        k = int(np.argmin(d))
        return k if d[k] <= self.PICK * self.size else None


class CoRView(_View):
    """The feasible CoR region of a :class:`CoRModel`, its ring at infinity, contacts, probe and sketch.

    Parameters
    ----------
    model : CoRModel
    ax : matplotlib Axes, optional
        Default: a new Agg figure (``new_figure``).
    reveal : bool, optional
        Show the library's answer (regions, ring, readouts, verdict); False for a sketch
        exercise, where only the contacts and the student's items are drawn.
    alpha, hatch : optional
        Fill opacity and hatching of the '+' and '-' regions.
    normal_lines : bool, optional
        Draw each contact normal's line across the window (dashed).

    Examples
    --------
    >>> from grasping import scenes
    >>> from grasping.widgets.models import CoRModel
    >>> m = CoRModel.from_scene(scenes.example_12_5())
    >>> v = CoRView(m)
    >>> v.plus.patch.get_visible(), v.minus.patch.get_visible()
    (True, True)
    >>> m.add_contact([-0.5, 0.25], [np.cos(np.pi / 6), np.sin(np.pi / 6)])   # form closure
    3
    >>> v.plus.patch.get_visible(), v.minus.patch.get_visible(), v.title.get_text()[:12]
    (False, False, 'Form closure')
    """

    def __init__(self, model, ax=None, **options):
        if not isinstance(model, CoRModel):
            raise ValueError(f"model must be a CoRModel, got {type(model).__name__}")
        super().__init__(model, ax, **options)

    def _gid(self, what):
        return f"cor-{what}"

    def update(self):
        m = self.model
        self._update_contacts()
        self.plus.set(m.plus.polygon if not m.plus.empty else np.zeros((0, 2)), self.reveal)
        self.minus.set(m.minus.polygon if not m.minus.empty else np.zeros((0, 2)), self.reveal)
        self._update_both(m.both)
        self._update_ring(m.translations)
        if self.probe is not None:
            self.set_probe(self.probe)
        self.update_sketch()


class MomentLabelView(_View):
    """The moment labels of a :class:`MomentLabelModel`: regions, lines of force, the load, the verdict.

    Each friction-cone edge is drawn as an arrow from its contact with its directed line of
    force across the window; the wrench the contacts must supply (if any) is drawn as an
    arrow on its own line of force, green when the composite cone holds it.

    Parameters
    ----------
    model : MomentLabelModel
    ax, reveal, alpha, hatch : optional
        As for :class:`CoRView` (``reveal=False`` hides regions, verdict and readouts).

    Examples
    --------
    >>> from grasping import scenes
    >>> from grasping.widgets.models import MomentLabelModel
    >>> m = MomentLabelModel.from_scene(scenes.example_12_9())
    >>> v = MomentLabelView(m)
    >>> v.load_arrow.get_visible(), v.load_arrow.get_facecolor() == v.load_arrow.get_edgecolor()
    (True, True)
    >>> m.set_acceleration([-2 * 9.81, 0])
    >>> v.title.get_text().endswith("(balanced).")
    True
    """

    def __init__(self, model, ax=None, **options):
        if not isinstance(model, MomentLabelModel):
            raise ValueError(f"model must be a MomentLabelModel, got {type(model).__name__}")
        options.setdefault("normal_lines", False)
        self._built = False
        super().__init__(model, ax, **options)

    show_normals = False  # the friction-cone edges stand in for the normals

    def _gid(self, what):
        return f"ml-{what}"

    def _ensure(self):
        if self._built:
            return
        ax = self.ax
        self._edge_arrows = _Pool(lambda: ax.add_patch(FancyArrowPatch((0, 0), (1, 0), arrowstyle="-|>",
                                                                       mutation_scale=11, color=NORMAL, lw=1.3,
                                                                       zorder=3.1, shrinkA=0, shrinkB=0)))
        self._force_lines = _Pool(lambda: self._clip(ax.plot([], [], "--", color=_LINE_COLOUR, lw=0.9, zorder=2.5,
                                                             gid="force-line")[0]))
        self.load_arrow = ax.add_patch(FancyArrowPatch((0, 0), (1, 0), arrowstyle="-|>", mutation_scale=18,
                                                       color=UNSUPPORTED, lw=2.5, zorder=4, shrinkA=0, shrinkB=0,
                                                       visible=False))
        self.load_arrow.set_gid("required-wrench")
        self.load_line = self._clip(ax.plot([], [], "-.", color=UNSUPPORTED, lw=1.2, zorder=3.9, visible=False)[0])
        (self.com_mark,) = ax.plot([], [], marker="o", color="black", mfc="white", ms=8, mew=1.5, zorder=4.5)
        self._built = True

    def update(self):
        self._ensure()
        m = self.model
        self._update_contacts()
        R = m.regions
        self.plus.set(R.plus.polygon if not R.plus.empty else np.zeros((0, 2)), self.reveal)
        self.minus.set(R.minus.polygon if not R.minus.empty else np.zeros((0, 2)), self.reveal)
        self._update_both(R.both if R.both.kind != "plane" else None)
        self._update_ring(R.directions)
        F = m.wrenches
        owner = m.edge_contacts
        P = m.points
        L = 0.1 * self.size
        arrows = self._edge_arrows.take(F.shape[1])
        lines = self._force_lines.take(F.shape[1])
        for arrow, line, w, i in zip(arrows, lines, F.T, owner):
            f = w[1:] / np.hypot(w[1], w[2])
            arrow.set_positions(tuple(P[i]), tuple(P[i] + L * f))
            self._set_line(line, P[i], f)
        self._update_load()
        if self.probe is not None:
            self.set_probe(self.probe)
        self.update_sketch()

    def _update_load(self):
        m = self.model
        W = m.required_wrench
        com = m.com if m.gravity or np.any(m.acceleration != 0) else None
        self.com_mark.set_data(*(([com[0]], [com[1]]) if com is not None else ([], [])))
        show = W is not None and self.reveal and np.hypot(W[1], W[2]) > 0
        self.load_arrow.set_visible(bool(show))
        self.load_line.set_visible(bool(show))
        if not show:
            return
        base, head = wrench_arrow(W)
        f = (head - base) / np.hypot(*(head - base))
        anchor = self.centre if com is None else np.asarray(com, dtype=float)
        foot = base + float((anchor - base) @ f) * f  # slide the arrow to the point of its line nearest the com
        colour = SUPPORTED if m.supported else UNSUPPORTED
        self.load_arrow.set_positions(tuple(foot - 0.12 * self.size * f), tuple(foot + 0.12 * self.size * f))
        self.load_arrow.set_color(colour)
        self.load_line.set_color(colour)
        self._set_line(self.load_line, foot, f)
