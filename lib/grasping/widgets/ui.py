"""The notebook widgets: a model, its view, sliders and buttons, and (with ipympl) a canvas to click and drag.

With ``%matplotlib widget`` the picture is ipympl's live canvas: drag a contact's dot to move
it, drag the tip of its normal to turn it, click to read the CoR (or moment label) there, and
use the tool buttons to add or remove contacts and to place sketch labels. Otherwise (inline
or Agg, as under nbgrader's autograde) the picture is a PNG that is redrawn whenever a
control changes; nothing waits for a browser, so a notebook runs top to bottom headless.
"""

from __future__ import annotations

import base64
import html

import ipywidgets as W
import numpy as np

from ..scenes import Scene
from .models import CoRModel, MomentLabelModel
from .views import CoRView, MomentLabelView, new_figure

__all__ = ["CoRWidget", "MomentLabelWidget", "ipympl_active"]


def ipympl_active() -> bool:
    """True when matplotlib's backend is ipympl's (``%matplotlib widget``).

    Returns
    -------
    bool
        False under Agg or the inline backend: the widgets then show static pictures.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ipympl_active()
    False
    """
    import matplotlib

    backend = str(matplotlib.get_backend()).lower()
    return "ipympl" in backend or backend == "widget"


def _in_ipython() -> bool:
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with ipywidgets
        return False
    return get_ipython() is not None


def _nice_step(span: float) -> float:
    """A power of ten giving a slider about 200 to 2000 steps across ``span``."""
    return float(10.0 ** np.floor(np.log10(span / 200.0)))


def _slider(description, lo, hi, step, value, fmt=".2f"):
    # bounds on the step grid, so that round values (0, 1.25, ...) are not snapped off by the browser
    lo, hi = np.floor(lo / step) * step, np.ceil(hi / step) * step
    return W.FloatSlider(value=float(np.clip(value, lo, hi)), min=float(lo), max=float(hi), step=step,
                         description=description, readout_format=fmt, continuous_update=True,
                         layout=W.Layout(width="300px"))


class _Widget(W.VBox):
    """Shared layout and wiring: picture, contact controls, probe, sketch tools, status lines."""

    _view_class = None
    _tools_extra = ()

    def __init__(self, model, *, sketch: bool, reveal, editable, interactive, figsize, answer):
        self.model = model
        self.sketch_mode = bool(sketch)
        reveal = (not self.sketch_mode) if reveal is None else bool(reveal)
        editable = (not self.sketch_mode) if editable is None else bool(editable)
        self.interactive = ipympl_active() if interactive is None else bool(interactive)
        self._editable, self._reveal = editable, reveal
        if answer is not None:
            model.load_sketch(answer)
        if self.interactive:
            # ipympl's canvas and manager, made directly: pyplot never holds this figure, so it goes
            # when the widget goes (no "more than 20 figures" warning in a long session), and the
            # canvas is shown inside this widget, not by pyplot
            import matplotlib
            from matplotlib.figure import Figure

            before = matplotlib.get_backend()
            from ipympl.backend_nbagg import Canvas, FigureManager

            if matplotlib.get_backend() != before:  # importing ipympl's backend selects it for pyplot:
                matplotlib.use(before)               # leave the notebook's own backend as it was

            fig = Figure(figsize=figsize)
            canvas = Canvas(fig)
            FigureManager(canvas, 0)
            canvas.header_visible = False
            canvas.footer_visible = False
            canvas.toolbar_visible = False
            canvas.resizable = False
            self.picture = canvas
        else:
            fig = new_figure(figsize)
            self.picture = W.Image(format="png", layout=W.Layout(width=f"{int(figsize[0] * 100)}px"))
        self.picture.add_class("grasping-picture")
        self.figure = fig
        self.view = self._view_class(model, fig.add_subplot(1, 1, 1), reveal=reveal)
        self._syncing = False
        self._drag = None
        x0, x1, y0, y1 = model.window
        step = _nice_step(max(x1 - x0, y1 - y0))
        fmt = f".{max(0, -int(np.floor(np.log10(step))))}f"

        # contacts
        self.contact = W.Dropdown(description="contact", layout=W.Layout(width="220px"))
        self.x = _slider("x", x0, x1, step, 0.0, fmt)
        self.y = _slider("y", y0, y1, step, 0.0, fmt)
        self.angle = _slider("normal (°)", -180.0, 180.0, 0.1, 0.0, ".1f")
        self.add_button = W.Button(description="add contact", icon="plus", layout=W.Layout(width="130px"))
        self.remove_button = W.Button(description="remove contact", icon="minus", layout=W.Layout(width="140px"))
        self.contact.observe(self._on_select, "value")
        for s in (self.x, self.y):
            s.observe(self._on_point_slider, "value")
        self.angle.observe(self._on_angle_slider, "value")
        self.add_button.on_click(self._on_add)
        self.remove_button.on_click(self._on_remove)
        # probe
        cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
        self.probe_x = _slider("probe x", x0, x1, step, cx, fmt)
        self.probe_y = _slider("probe y", y0, y1, step, cy, fmt)
        for s in (self.probe_x, self.probe_y):
            s.observe(self._on_probe_slider, "value")
        # status lines, found by the browser tests through their classes
        self.status = W.HTML()
        self.status.add_class("grasping-status")
        self.readout = W.HTML()
        self.readout.add_class("grasping-readout")
        self.sketch_status = W.HTML()
        self.sketch_status.add_class("grasping-sketch")
        # sketch
        self.place_button = W.Button(description="place at probe", icon="map-marker", layout=W.Layout(width="140px"))
        self.undo_button = W.Button(description="undo", icon="undo", layout=W.Layout(width="90px"))
        self.clear_button = W.Button(description="clear", icon="trash", layout=W.Layout(width="90px"))
        self.place_button.on_click(lambda _: self._place(self._probe_point()))
        self.undo_button.on_click(self._on_undo)
        self.clear_button.on_click(lambda _: self.model.clear_sketch())
        # canvas tools
        tools = []
        if editable:
            tools += [("move / inspect", "move"), ("add contact", "add"), ("remove contact", "remove")]
        else:
            tools += [("inspect", "move")]
        if self.sketch_mode:
            tools += [("place label", "place"), ("erase label", "erase")]
        self.tool = W.ToggleButtons(options=tools, value="place" if self.sketch_mode else "move",
                                    style={"button_width": "125px"})
        self.tool.add_class("grasping-tool")

        rows = [self.picture]
        if self.interactive:
            rows.append(self.tool)
            self._connect(canvas)
        rows.append(self.status)
        if reveal:
            rows.append(self.readout)
        if editable:
            rows += [W.HBox([self.contact, self.add_button, self.remove_button]),
                     W.HBox([self.x, self.y]), self.angle]
        rows += self._extra_controls()
        rows.append(W.HBox([self.probe_x, self.probe_y]))
        if self.sketch_mode:
            rows += [W.HBox(self._label_controls() + [self.place_button, self.undo_button, self.clear_button]),
                     self.sketch_status]
        super().__init__(rows)
        self.add_class("grasping-widget")
        self.view.set_probe(self._probe_point())
        model.observe(self._on_model)
        self._sync_controls()
        self._refresh_text()
        self._redraw()

    # ---- hooks for the two widgets
    def _extra_controls(self):
        return []

    def _label_controls(self):
        return []

    def _place(self, point, clicked: bool = False):
        raise NotImplementedError

    # ---- drawing
    def _redraw(self):
        if self.interactive:
            self.figure.canvas.draw_idle()
        else:
            self.picture.value = self.view.png()

    def png(self) -> bytes:
        """The current picture as PNG bytes."""
        return self.view.png()

    def _repr_mimebundle_(self, **kwargs):
        data = super()._repr_mimebundle_(**kwargs)
        if data is not None:  # a static copy for outputs seen without a live kernel (nbgrader feedback)
            data["image/png"] = base64.b64encode(self.png()).decode("ascii")
        return data

    def answer(self, *, picture: bool = True) -> list:
        """The sketch as plain data; with ``picture`` also show a PNG of it (kept in saved outputs).

        Returns
        -------
        list of dict
            See :mod:`grasping.widgets.models` for the format.
        """
        data = self.model.answer()
        if picture and _in_ipython():
            from IPython.display import Image, display

            display(Image(self.png()))
        return data

    # ---- model -> controls
    def _on_model(self, model, change):
        if change != "sketch":
            self._sync_controls()
        self._refresh_text()
        self._redraw()

    def _sync_controls(self):
        self._syncing = True
        try:
            m = self.model
            options = [(f"{name}", i) for i, name in enumerate(m.names)]
            current = self.contact.value
            self.contact.options = options
            if m.count:
                k = current if isinstance(current, int) and current < m.count else 0
                self.contact.value = k
                p = m.points[k]
                self.x.value = float(np.clip(p[0], self.x.min, self.x.max))
                self.y.value = float(np.clip(p[1], self.y.min, self.y.max))
                self.angle.value = m.normal_angle(k)
                self.view.select(k if self._editable else None)
            else:
                self.view.select(None)
            for s in (self.x, self.y, self.angle, self.remove_button):
                s.disabled = m.count == 0
            self._sync_extra()
        finally:
            self._syncing = False

    def _sync_extra(self):
        pass

    def _refresh_text(self):
        m = self.model
        if self._reveal:
            self.status.value = f"<b>{html.escape(m.verdict(), quote=False)}</b>"
            self.readout.value = html.escape(m.describe(self._probe_point()), quote=False)
        else:
            self.status.value = "<b>Sketch mode</b>: place labelled points; <code>answer()</code> returns them."
        items = m.answer()
        words = [self._item_words(it) for it in items]
        self.sketch_status.value = (f"{len(items)} labelled item{'s' if len(items) != 1 else ''}"
                                    + (": " + html.escape("; ".join(words), quote=False) if words else ""))

    @staticmethod
    def _item_words(item):
        raise NotImplementedError

    # ---- controls -> model
    def _selected(self):
        k = self.contact.value
        return k if isinstance(k, int) and k < self.model.count else None

    def _on_select(self, change):
        if self._syncing:
            return
        self._sync_controls()
        self._redraw()

    def _on_point_slider(self, change):
        k = self._selected()
        if self._syncing or k is None:
            return
        q = np.array([self.x.value, self.y.value])
        if np.all(np.abs(q - self.model.points[k]) <= 0.5 * self.x.step):
            return  # the browser rounding a value the model set onto the slider's grid: not an edit
        self.model.move_contact(k, q)

    def _on_angle_slider(self, change):
        k = self._selected()
        if self._syncing or k is None:
            return
        if abs((self.angle.value - self.model.normal_angle(k) + 180.0) % 360.0 - 180.0) <= 0.5 * self.angle.step:
            return
        self.model.turn_normal(k, self.angle.value)

    def _on_add(self, _):
        x0, x1, y0, y1 = self.model.window
        k = self.model.add_contact(self._probe_point() if self.model.body is not None else
                                   (0.5 * (x0 + x1), 0.5 * (y0 + y1)))
        self.contact.value = k

    def _on_remove(self, _):
        k = self._selected()
        if k is not None:
            self.model.remove_contact(k)

    def _on_undo(self, _):
        if self.model.answer():
            self.model.erase(len(self.model.answer()) - 1)

    def _probe_point(self):
        return np.array([self.probe_x.value, self.probe_y.value])

    def _on_probe_slider(self, change):
        if self._syncing:
            return
        self.set_probe(self._probe_point())

    def set_probe(self, point):
        """Read the CoR (or label) at ``point``: mark it and write the readout."""
        p = np.asarray(point, dtype=float)
        self._syncing = True
        try:
            self.probe_x.value = float(np.clip(p[0], self.probe_x.min, self.probe_x.max))
            self.probe_y.value = float(np.clip(p[1], self.probe_y.min, self.probe_y.max))
        finally:
            self._syncing = False
        self.view.set_probe(p)
        if self._reveal:
            self.readout.value = html.escape(self.model.describe(p), quote=False)
        self._redraw()

    def close(self):
        """Close the widget: stop following the model and close the picture and every control."""
        self.view.close()
        for child in self._controls():
            child.close()
        super().close()

    def _controls(self):
        """Every ipywidget this widget made (shown or not), with their layouts and styles."""
        toolbar = getattr(getattr(self.figure.canvas, "manager", None), "toolbar", None)
        todo = [self.picture, toolbar, self.layout, *self.children,
                *(v for v in vars(self).values() if isinstance(v, W.Widget))]
        seen, out = {id(self)}, []
        while todo:
            w = todo.pop()
            if not isinstance(w, W.Widget) or id(w) in seen:
                continue
            seen.add(id(w))
            out.append(w)
            todo.extend(getattr(w, "children", ()))
            todo.extend(getattr(w, name, None) for name in ("layout", "style"))
        return out

    # ---- canvas events (ipympl)
    def _connect(self, canvas):
        canvas.mpl_connect("button_press_event", self._on_press)
        canvas.mpl_connect("motion_notify_event", self._on_motion)
        canvas.mpl_connect("button_release_event", self._on_release)

    def _on_press(self, event):
        if event.inaxes is not self.view.ax or event.xdata is None:
            return
        q = np.array([event.xdata, event.ydata])
        tool = self.tool.value
        if tool == "move":
            k = self.view.contact_at(q) if self._editable else None
            if k is not None:
                self._drag = ("point", k)
            else:
                k = self.view.normal_tip_at(q) if self._editable else None
                self._drag = ("normal", k) if k is not None else None
            if self._drag is not None:
                self.contact.value = self._drag[1]
            else:
                self.set_probe(q)
        elif tool == "add":
            self.contact.value = self.model.add_contact(q)
        elif tool == "remove":
            k = self.view.contact_at(q)
            if k is not None:
                self.model.remove_contact(k)
        elif tool == "place":
            self._place(q, clicked=True)
        elif tool == "erase":
            self.model.erase_near(q, 3 * self.view.PICK * self.view.size)

    def _on_motion(self, event):
        if event.xdata is None or event.inaxes is not self.view.ax:
            return
        q = np.array([event.xdata, event.ydata])
        if self._drag is None:
            if self._reveal and self.tool.value == "move":  # hovering: read the point, leave the picture
                self.readout.value = html.escape(self.model.describe(q), quote=False) + " (pointer)"
            return
        kind, k = self._drag
        if kind == "point":
            self.model.move_contact(k, q)
        else:
            d = q - self.model.points[k]
            if np.hypot(*d) > 0:
                self.model.turn_normal(k, float(np.degrees(np.arctan2(d[1], d[0]))))

    def _on_release(self, event):
        self._drag = None


class CoRWidget(_Widget):
    """Feasible CoRs of a planar body, drawn live as its contacts are edited; a CoR sketch pad.

    Parameters
    ----------
    scene : grasping.scenes.Scene, optional
        The body (its first) and contacts; moving fingers come from
        ``scene.extras['other_twists']``. Or give ``points`` and ``normals`` (and ``body``).
    points, normals : array_like, shape (j, 2), optional
    body : vertices, scenes.Polygon or scenes.Circle, optional
    other_twists : array_like, shape (j, 3), optional
        Twists of moving partners (see :class:`~grasping.widgets.models.CoRModel`).
    window : (xmin, xmax, ymin, ymax), optional
    sketch : bool, optional
        Sketch mode: the student places labelled CoRs ('+', '-', '±' and a contact mode)
        and translations (the sign 'translation': the direction slider, or a click, whose
        direction from the middle of the picture is the direction of motion), each drawn as
        an arrow near the ring; :meth:`answer` returns them.
    reveal : bool, optional
        Show the library's region, ring, readouts and verdict (default: not in sketch mode).
    editable : bool, optional
        Let contacts be moved, turned, added and removed (default: not in sketch mode).
    interactive : bool, optional
        Use ipympl's canvas (default: when the backend is ipympl's).
    answer : list of dict, optional
        A stored sketch to start from.
    figsize : (float, float), optional

    Attributes
    ----------
    model : CoRModel
        Drive it from code; the widget follows.
    view : grasping.widgets.views.CoRView

    Examples
    --------
    >>> from grasping import scenes
    >>> w = CoRWidget(scenes.example_12_5(), interactive=False)
    >>> w.model.sign_at([0, 0.5]), "Not in form closure" in w.status.value
    ('+', True)
    >>> w.model.add_contact([-0.5, 0.25], [np.cos(np.pi / 6), np.sin(np.pi / 6)])
    3
    >>> "Form closure" in w.status.value
    True
    """

    _view_class = CoRView

    def __init__(self, scene=None, *, points=None, normals=None, body=None, other_twists=None, window=None,
                 sketch: bool = False, reveal=None, editable=None, interactive=None, answer=None,
                 figsize=(5.6, 5.4), speed: float = 1.0):
        if scene is not None:
            if not isinstance(scene, Scene):
                raise ValueError(f"scene must be a grasping.scenes.Scene, got {type(scene).__name__}")
            model = CoRModel.from_scene(scene, window=window, speed=speed)
        else:
            if points is None or normals is None:
                raise ValueError("points and normals must be given when there is no scene")
            model = CoRModel(points, normals, other_twists=other_twists, body=body, window=window, speed=speed)
        self.sign = W.ToggleButtons(options=[("+", "+"), ("\u2212", "-"), ("±", "±"), ("translation", "0")],
                                    value="+", style={"button_width": "40px"})
        self.sign.add_class("grasping-sign")
        self.mode = W.Text(description="mode", placeholder="e.g. SrBSr", layout=W.Layout(width="200px"))
        # a translation is a CoR at infinity: its direction comes from this slider (or from a click:
        # the direction from the middle of the picture to the clicked point)
        self.direction = _slider("direction (°)", -180.0, 180.0, 1.0, 0.0, ".0f")
        self.direction.add_class("grasping-direction")
        self.speed = _slider("|ω|", 0.1, 5.0, 0.05, model.speed)
        self.speed.observe(lambda c: None if self._syncing else self.model.set_speed(self.speed.value), "value")
        super().__init__(model, sketch=sketch, reveal=reveal, editable=editable, interactive=interactive,
                         figsize=figsize, answer=answer)

    def _extra_controls(self):
        return [self.speed] if self.model.moving else []

    def _label_controls(self):
        return [self.sign, self.mode, self.direction]

    def _place(self, point, clicked: bool = False):
        if self.sign.value == "0":
            self._place_translation(point if clicked else None)
            return
        # snapping to the library's cells would give the answer away, so a hidden sketch snaps to the lines
        q = self.model.snap(point, 0.5 * self.view.PICK * self.view.size, to="cells" if self._reveal else "lines")
        mode = self.mode.value.strip()
        try:
            self.model.place(q, self.sign.value, mode)
        except ValueError as err:
            self.sketch_status.value = f"<span style='color:#c0392b'>{html.escape(str(err), quote=False)}</span>"

    def _place_translation(self, point=None):
        """A translation along the direction slider, or toward ``point`` from the picture's middle."""
        if point is not None:
            d = np.asarray(point, dtype=float) - self.view.centre
            if np.hypot(*d) <= 1e-9 * self.view.size:
                return
            self.direction.value = float(np.clip(np.degrees(np.arctan2(d[1], d[0])), -180.0, 180.0))
        t = np.radians(self.direction.value)
        try:
            self.model.place_translation(np.round([np.cos(t), np.sin(t)], 12), self.mode.value.strip())
        except ValueError as err:
            self.sketch_status.value = f"<span style='color:#c0392b'>{html.escape(str(err), quote=False)}</span>"

    @staticmethod
    def _item_words(item):
        if "direction" in item:
            d = item["direction"]
            s = f"translation toward {np.degrees(np.arctan2(d[1], d[0])):.0f}°"
            return s + (f" {item['mode']}" if item["mode"] else "")
        where = item.get("point", item.get("direction"))
        s = f"{item['sign'].replace('-', chr(0x2212))} at ({where[0]:.2f}, {where[1]:.2f})"
        return s + (f" {item['mode']}" if item["mode"] else "")


class MomentLabelWidget(_Widget):
    """Friction cones as lines of force, their moment labels and the force-closure verdict, live.

    Parameters
    ----------
    scene : grasping.scenes.Scene, optional
        Contacts with their mu, and the first body (with its mass and centre of mass, gravity
        is the external wrench). Or give ``points``, ``normals``, ``mu`` (and ``body``).
    points, normals : array_like, shape (j, 2), optional
    mu : float or sequence, optional
    body : vertices, scenes.Polygon or scenes.Circle, optional
    mode : str, optional
        Draw the cones of a contact mode ('SlR', ...) instead of the full friction cones.
    mass, com, F_ext, acceleration, g : optional
        The load (see :class:`~grasping.widgets.models.MomentLabelModel`).
    sketch, reveal, editable, interactive, answer, figsize, window : optional
        As for :class:`CoRWidget`; sketch labels are '+', '-', '±' or no label.

    Examples
    --------
    Example 12.9: accelerating the fingers to the left at 2g lets them carry the block.

    >>> from grasping import scenes
    >>> w = MomentLabelWidget(scenes.example_12_9(), interactive=False)
    >>> "outside the composite cone" in w.status.value
    True
    >>> w.accel_x.value = -2.0            # in units of g
    >>> "inside the composite cone" in w.status.value
    True
    """

    _view_class = MomentLabelView

    def __init__(self, scene=None, *, points=None, normals=None, mu=0.0, body=None, mode=None, mass=None, com=None,
                 F_ext=None, acceleration=(0.0, 0.0), g: float = 9.81, window=None, sketch: bool = False,
                 reveal=None, editable=None, interactive=None, answer=None, figsize=(5.6, 5.4)):
        extra = dict(mode=mode, F_ext=F_ext, acceleration=acceleration, g=g)
        if scene is not None:
            if not isinstance(scene, Scene):
                raise ValueError(f"scene must be a grasping.scenes.Scene, got {type(scene).__name__}")
            if mass is not None:
                extra.update(mass=mass, com=com)
            model = MomentLabelModel.from_scene(scene, window=window, **extra)
        else:
            if points is None or normals is None:
                raise ValueError("points and normals must be given when there is no scene")
            model = MomentLabelModel(points, normals, mu, body=body, window=window, mass=mass, com=com, **extra)
        self.mu = _slider("μ", 0.0, 2.0, 0.01, float(model.mu[0]) if model.count else 0.0)
        self.same_mu = W.Checkbox(value=bool(model.count and np.all(model.mu == model.mu[0])),
                                  description="same μ for every contact", indent=False)
        self.mu.observe(self._on_mu, "value")
        self.mode_text = W.Text(value=model.mode or "", description="mode", placeholder="full cones, or e.g. SlR",
                                continuous_update=False, layout=W.Layout(width="240px"))
        self.mode_text.observe(self._on_mode, "value")
        self.gravity = W.Checkbox(value=model.gravity, description="gravity", indent=False,
                                  disabled=model.mass is None)
        self.gravity.observe(lambda c: None if self._syncing else self.model.set_gravity(self.gravity.value), "value")
        g_ = g if g > 0 else 1.0
        a = model.acceleration / g_
        self.accel_x = _slider("a_x (g)", -6.0, 6.0, 0.05, a[0])
        self.accel_y = _slider("a_y (g)", -6.0, 6.0, 0.05, a[1])
        self._g = g_
        for s in (self.accel_x, self.accel_y):
            s.observe(self._on_accel, "value")
            s.disabled = model.mass is None
        self.label = W.ToggleButtons(options=[("+", "+"), ("\u2212", "-"), ("±", "±"), ("no label", "")], value="+",
                                     style={"button_width": "60px"})
        super().__init__(model, sketch=sketch, reveal=reveal, editable=editable, interactive=interactive,
                         figsize=figsize, answer=answer)

    def _extra_controls(self):
        rows = [W.HBox([self.mu, self.same_mu])] if self._editable else []
        if self._reveal or self._editable:
            rows.append(self.mode_text)
        if self.model.mass is not None:
            rows.append(W.HBox([self.gravity, self.accel_x, self.accel_y]))
        return rows

    def _label_controls(self):
        return [self.label]

    def _sync_extra(self):
        k = self._selected()
        if k is not None:
            self.mu.value = float(np.clip(self.model.mu[k], self.mu.min, self.mu.max))

    def _on_mu(self, change):
        if self._syncing:
            return
        self.model.set_mu(self.mu.value, None if self.same_mu.value else self._selected())

    def _on_mode(self, change):
        text = self.mode_text.value.strip()
        try:
            self.model.set_mode(text or None)
        except ValueError as err:
            self.status.value = f"<span style='color:#c0392b'>{html.escape(str(err), quote=False)}</span>"

    def _on_accel(self, change):
        if self._syncing:
            return
        self.model.set_acceleration([self.accel_x.value * self._g, self.accel_y.value * self._g])

    def _place(self, point, clicked: bool = False):
        self.model.place(point, self.label.value)

    @staticmethod
    def _item_words(item):
        p = item["point"]
        lab = item["label"].replace("-", chr(0x2212)) or "no label"
        return f"{lab} at ({p[0]:.2f}, {p[1]:.2f})"
