"""Browser-free models of the CoR and moment-label widgets, and the plain-data sketch answers they grade.

A model holds the contacts a widget shows and everything the library says about them: the
feasible CoR region (:class:`CoRModel`) or the moment-label regions and force-closure verdict
(:class:`MomentLabelModel`). Code drives a model directly (tests, exercise checks); a widget
subscribes to it and redraws. Nothing here imports matplotlib or ipywidgets.

Sketch answers
--------------
A student's sketch is a list of plain dicts that a notebook can store and a grader can check.

CoR sketch (:func:`grade_cor_sketch`), one dict per labelled CoR::

    {"point": [x, y], "sign": "+" | "-" | "±", "mode": "SrBSr"}
    {"direction": [dx, dy], "sign": "0", "mode": "BBB"}      # a translation (CoR at infinity)

``mode`` is the contact mode the student claims (contact labels R, Sl, Sr, B concatenated in
contact order); it may be omitted or "" to claim only the sign. "−" (U+2212) is read as "-",
and "+-" or "+/-" as "±".

Moment-label sketch (:func:`grade_moment_label_sketch`), one dict per labelled point::

    {"point": [x, y], "label": "+" | "-" | "±" | ""}

where "" claims that the point carries no label (the moments about it have both signs).

A grade is a plain dict too: the fraction of placed items the library confirms, one entry per
item (what was claimed, what the library says there, whether it is confirmed), and the list of
required features with whether each was marked.
"""

from __future__ import annotations

import copy
import math
import re

import numpy as np

from .. import tolerances
from .._validate import as_float_array, as_point_rows, as_scalar, as_unit, as_unit_rows, as_vector
from ..closure import force_closure, form_closure
from ..contact import contact_wrenches
from ..cor import CoR, cor_contact_mode, cor_mode_cells, cor_region
from ..friction import friction_cone_wrenches, label_wrench_cone
from ..kinematics import feasible_twists
from ..labels import contact_mode
from ..mechanics import gravity_wrench, spatial_inertia
from ..moment_labels import (
    as_wrench_columns,
    force_closure_by_moment_labels,
    in_wrench_cone,
    moment_label,
    moment_label_regions,
)

__all__ = [
    "CoRModel",
    "MomentLabelModel",
    "validate_cor_sketch",
    "validate_moment_label_sketch",
    "grade_cor_sketch",
    "grade_moment_label_sketch",
]

_MODE_RE = re.compile(r"^(R|Sl|Sr|B)*$")
_SIGN_ALIASES = {"+": "+", "-": "-", "\u2212": "-", "±": "±", "+-": "±", "+/-": "±", "0": "0"}
_LABEL_ALIASES = {"+": "+", "-": "-", "\u2212": "-", "±": "±", "+-": "±", "+/-": "±", "": ""}
# Directions sampled around the ring when moving contacts make the translations a polytope's cone.
RING_SAMPLES = 720


# --- small geometry ------------------------------------------------------------------------------

def _dist_segment(q: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    d = b - a
    dd = float(d @ d)
    t = 0.0 if dd == 0.0 else min(1.0, max(0.0, float((q - a) @ d) / dd))
    return float(np.hypot(*(q - a - t * d)))


def _dist_to_piece(q: np.ndarray, P: np.ndarray) -> float:
    """Distance from q to a window-clipped piece: polygon (k >= 3, CCW), segment (2), point (1), nothing (0)."""
    k = P.shape[0]
    if k == 0:
        return math.inf
    if k == 1:
        return float(np.hypot(*(q - P[0])))
    if k == 2:
        return _dist_segment(q, P[0], P[1])
    E = np.roll(P, -1, axis=0) - P
    R = q - P
    if np.all(E[:, 0] * R[:, 1] - E[:, 1] * R[:, 0] >= 0.0):
        return 0.0
    return min(_dist_segment(q, P[i], P[(i + 1) % k]) for i in range(k))


def _grow_window(window, points, margin: float) -> tuple:
    """The window enlarged to hold every point with a margin around it."""
    x0, x1, y0, y1 = window
    if len(points):
        P = np.asarray(points, dtype=float).reshape(-1, 2)
        x0, x1 = min(x0, float(P[:, 0].min()) - margin), max(x1, float(P[:, 0].max()) + margin)
        y0, y1 = min(y0, float(P[:, 1].min()) - margin), max(y1, float(P[:, 1].max()) + margin)
    return (float(x0), float(x1), float(y0), float(y1))


def _circle_polygon(center, radius: float, count: int = 72) -> np.ndarray:
    t = np.linspace(0.0, 2.0 * np.pi, count, endpoint=False)
    return np.column_stack([center[0] + radius * np.cos(t), center[1] + radius * np.sin(t)])


def _body_polygon(body):
    """Body outline as CCW vertices (k, 2), from vertices, a scenes Polygon or Circle, or None."""
    if body is None:
        return None
    from ..scenes import Circle, Polygon

    if isinstance(body, Circle):
        return _circle_polygon(as_vector(body.center, "body.center", sizes=(2,)),
                               as_scalar(body.radius, "body.radius", positive=True))
    verts = body.vertices if isinstance(body, Polygon) else body
    V = as_point_rows(verts, "body", dims=(2,))
    if V.shape[0] < 3:
        raise ValueError(f"body must have at least 3 vertices, got {V.shape[0]}")
    x, y = V[:, 0], V[:, 1]
    area = 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
    if abs(area) <= tolerances.ZERO:
        raise ValueError("body must enclose an area (its vertices are collinear)")
    return V if area > 0 else V[::-1].copy()


def _arcs_from_mask(ok: np.ndarray, angles: np.ndarray) -> tuple:
    """Runs of True in a circular boolean sample as (start, end) arcs in radians."""
    if ok.all():
        return ((0.0, 2.0 * np.pi),)
    if not ok.any():
        return ()
    step = angles[1] - angles[0]
    first = int(np.flatnonzero(~ok)[0])
    order = np.roll(np.arange(ok.size), -first)
    arcs, start = [], None
    for k, idx in enumerate(order):
        if ok[idx] and start is None:
            start = k
        if not ok[idx] and start is not None:
            arcs.append((start, k - 1))
            start = None
    if start is not None:
        arcs.append((start, ok.size - 1))
    out = []
    for a, b in arcs:
        s = float(angles[order[a]])
        out.append((s, s + (b - a) * step))
    return tuple(sorted(out))


# --- shared contact editing ----------------------------------------------------------------------

class _ContactModel:
    """Contacts (points, inward normals, names) that can be edited, with change listeners."""

    def __init__(self, points, normals, *, body=None, names=None, window=None):
        P, N = self._check_contacts(points, normals)
        self._points, self._normals = P, N
        self._body = _body_polygon(body)
        j = P.shape[0]
        if names is None:
            names = [str(i + 1) for i in range(j)]
        names = [str(s) for s in names]
        if len(names) != j:
            raise ValueError(f"names must give one name per contact ({j}), got {len(names)}")
        self._names = names
        self._listeners = []
        self._cache = {}
        self.version = 0
        self._sketch = []
        self._window = None if window is None else _check_box(window, "window")

    # ---- validation
    @staticmethod
    def _check_contacts(points, normals):
        P = as_point_rows(points, "points", dims=(2,), allow_empty=True)
        N = as_unit_rows(normals, "normals", dims=(2,), allow_empty=True)
        if P.shape != N.shape:
            raise ValueError(f"points and normals must have the same shape, got {P.shape} and {N.shape}")
        return P + 0.0, N + 0.0

    def _index(self, i) -> int:
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)):
            raise ValueError(f"i must be a contact index (an integer), got {i!r}")
        j = self._points.shape[0]
        if not -j <= int(i) < j:
            raise ValueError(f"i must be a contact index in 0..{j - 1}, got {i}")
        return int(i) % j

    # ---- listeners
    def observe(self, callback):
        """Call ``callback(model, change)`` after every change ('contacts', 'sketch', 'settings').

        Returns the callback, so that it can be passed to :meth:`unobserve` later.
        """
        if not callable(callback):
            raise ValueError(f"callback must be callable, got {callback!r}")
        self._listeners.append(callback)
        return callback

    def unobserve(self, callback):
        """Stop calling ``callback``."""
        self._listeners = [c for c in self._listeners if c is not callback]

    def _changed(self, change: str):
        self.version += 1
        if change != "sketch":
            self._cache.clear()
        for callback in list(self._listeners):
            callback(self, change)

    def _cached(self, key, compute):
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

    # ---- contacts
    @property
    def points(self) -> np.ndarray:
        """Contact points, shape (j, 2) (a copy)."""
        return self._points.copy()

    @property
    def normals(self) -> np.ndarray:
        """Unit inward normals, shape (j, 2) (a copy)."""
        return self._normals.copy()

    @property
    def names(self) -> list:
        """Contact names, in contact order."""
        return list(self._names)

    @property
    def body(self):
        """The body outline as CCW vertices (k, 2), or None."""
        return None if self._body is None else self._body.copy()

    @property
    def count(self) -> int:
        """Number of contacts."""
        return int(self._points.shape[0])

    @property
    def window(self) -> tuple:
        """The box (xmin, xmax, ymin, ymax) regions are clipped to; fixed once chosen."""
        if self._window is None:
            self._window = self._default_window()
        return self._window

    def normal_angle(self, i) -> float:
        """Direction of contact i's inward normal, in degrees counterclockwise from +x."""
        n = self._normals[self._index(i)]
        return float(np.degrees(np.arctan2(n[1], n[0])))

    def move_contact(self, i, point):
        """Move contact i to ``point`` (its normal is kept)."""
        k = self._index(i)
        self._points[k] = as_vector(point, "point", sizes=(2,))
        self._changed("contacts")

    def turn_normal(self, i, angle):
        """Point contact i's normal along ``angle`` degrees (counterclockwise from +x)."""
        k = self._index(i)
        a = np.radians(as_scalar(angle, "angle"))
        self._normals[k] = (float(np.cos(a)) + 0.0, float(np.sin(a)) + 0.0)
        self._changed("contacts")

    def set_contact(self, i, point=None, normal=None):
        """Set contact i's point and/or normal (either may be None to keep it) in one change."""
        k = self._index(i)
        p = self._points[k] if point is None else as_vector(point, "point", sizes=(2,))
        n = self._normals[k] if normal is None else as_unit(normal, "normal", sizes=(2,))
        self._points[k], self._normals[k] = p, n
        self._changed("contacts")

    def _new_contact_row(self, point, normal, snap):
        p = as_vector(point, "point", sizes=(2,))
        if normal is None and self._body is not None:
            q, n = self.nearest_boundary(p)
            if snap:
                p = q
            return p, n
        n = np.array([0.0, 1.0]) if normal is None else as_unit(normal, "normal", sizes=(2,))
        return p, n

    def _append(self, p, n, name):
        self._points = np.vstack([self._points, p[None, :]])
        self._normals = np.vstack([self._normals, n[None, :]])
        if name is None:
            used = set(self._names)
            k = len(self._names) + 1
            while str(k) in used:
                k += 1
            name = str(k)
        self._names.append(str(name))

    def _delete(self, k):
        self._points = np.delete(self._points, k, axis=0)
        self._normals = np.delete(self._normals, k, axis=0)
        del self._names[k]

    def nearest_contact(self, point, *, within=math.inf):
        """Index of the contact nearest ``point`` (None if none lies within ``within``)."""
        q = as_vector(point, "point", sizes=(2,))
        if self.count == 0:
            return None
        d = np.hypot(*(self._points - q).T)
        k = int(np.argmin(d))
        return k if d[k] <= within else None

    def nearest_boundary(self, point):
        """The point of the body's outline nearest ``point`` and the inward normal of that edge.

        Raises
        ------
        ValueError
            If the model has no body.
        """
        if self._body is None:
            raise ValueError("the model has no body outline to find a boundary point on")
        q = as_vector(point, "point", sizes=(2,))
        V = self._body
        best = None
        for a, b in zip(V, np.roll(V, -1, axis=0)):
            d = b - a
            t = min(1.0, max(0.0, float((q - a) @ d) / float(d @ d)))
            foot = a + t * d
            dist = float(np.hypot(*(q - foot)))
            if best is None or dist < best[0]:
                inward = np.array([-d[1], d[0]]) / float(np.hypot(*d))  # left of a CCW edge
                best = (dist, foot, inward)
        return best[1] + 0.0, best[2] + 0.0

    # ---- sketch
    def _validate_sketch(self, sketch) -> list:
        """The sketch items checked and normalised (each model knows its own kind of item)."""
        raise NotImplementedError

    def _add_to_sketch(self, item: dict):
        self._sketch.append(self._validate_sketch([item])[0])
        self._changed("sketch")

    def load_sketch(self, sketch):
        """Replace the sketch by stored plain data (as returned by :meth:`answer`)."""
        self._sketch = self._validate_sketch(sketch)
        self._changed("sketch")

    def answer(self) -> list:
        """The sketch as plain data (a deep copy): the list of placed, labelled items."""
        return copy.deepcopy(self._sketch)

    def erase(self, k):
        """Remove sketch item k."""
        n = len(self._sketch)
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not -n <= k < n:
            raise ValueError(f"k must index a sketch item (0..{len(self._sketch) - 1}), got {k!r}")
        del self._sketch[int(k)]
        self._changed("sketch")

    def erase_near(self, point, within: float) -> bool:
        """Remove the sketch item nearest ``point`` if it lies within ``within``; True if one was removed."""
        q = as_vector(point, "point", sizes=(2,))
        within = as_scalar(within, "within", minimum=0.0)
        best, best_d = None, math.inf
        for k, item in enumerate(self._sketch):
            if "point" in item:
                d = float(np.hypot(*(np.asarray(item["point"]) - q)))
                if d < best_d:
                    best, best_d = k, d
        if best is None or best_d > within:
            return False
        self.erase(best)
        return True

    def clear_sketch(self):
        """Remove every sketch item."""
        self._sketch = []
        self._changed("sketch")


def _check_box(window, name: str) -> tuple:
    w = as_float_array(window, name)
    if w.shape != (4,) or not (w[0] < w[1] and w[2] < w[3]):
        raise ValueError(f"{name} must be (xmin, xmax, ymin, ymax) with xmin < xmax and ymin < ymax, got {window!r}")
    return tuple(float(v) for v in w)


def _disk_window(points, pad: float = 0.25, cap=None) -> tuple:
    """A square box whose inscribed disk holds every point, with ``pad`` times the radius to spare.

    ``cap`` (points) limits the radius to three times what those points alone would need, so
    that a far-away corner of a region does not shrink the body to a speck.
    """
    def disk(pts):
        P = np.vstack([np.asarray(p, dtype=float).reshape(-1, 2) for p in pts if np.size(p)] or [np.zeros((1, 2))])
        P = P[np.all(np.abs(P) < 1e6, axis=1)]
        if P.shape[0] == 0:
            P = np.zeros((1, 2))
        c = 0.5 * (P.min(axis=0) + P.max(axis=0))
        return c, float(np.hypot(*(P - c).T).max())

    c, r = disk(points)
    if cap is not None:
        c_cap, r_cap = disk(cap)
        if r > 3.0 * max(r_cap, 0.5):
            c, r = c_cap, 3.0 * max(r_cap, 0.5)
    r = max(1.0, r * (1.0 + pad))
    return (float(c[0] - r), float(c[0] + r), float(c[1] - r), float(c[1] + r))


def _scene_parts(scene):
    from ..scenes import Scene

    if not isinstance(scene, Scene):
        raise ValueError(f"scene must be a grasping.scenes.Scene, got {type(scene).__name__}")
    contacts = [c for c in scene.contacts if c.body == 1]  # the widgets show the first body alone
    if not contacts:
        raise ValueError(f"scene {scene.name!r} has no contacts on its first body")
    P = np.array([c.point for c in contacts], dtype=float)
    if P.shape[1] != 2:
        raise ValueError(f"scene {scene.name!r} is spatial; the widgets draw planar scenes")
    N = np.array([c.normal for c in contacts], dtype=float)
    body = scene.bodies[0] if scene.bodies else None
    return P, N, [c.name or str(i + 1) for i, c in enumerate(contacts)], body, contacts


# --- the CoR model -------------------------------------------------------------------------------

class CoRModel(_ContactModel):
    """The feasible CoRs of a planar body against its contacts, recomputed after every edit.

    With stationary contacts the feasible twists form the cone {V : F^T V >= 0}, and
    ``plus``, ``minus``, ``both`` and ``translations`` are exactly those of
    :func:`grasping.cor.cor_region` for the current contacts. When some contacts move
    (``other_twists``), the feasible twists are the polytope {V : F_i^T (V - V_i) >= 0}: the
    rotations are then shown at the angular speed ``speed`` (|omega_z|), the slice of the
    polytope on the planes omega_z = +speed and omega_z = -speed, and the ring shows the
    translation directions d that some speed makes feasible (sampled every 0.5 degrees).

    Parameters
    ----------
    points, normals : array_like, shape (j, 2)
        Contact points and inward normals (j may be 0).
    other_twists : array_like, shape (j, 3), optional
        Planar twist of the partner at each contact (moving fingers); default all stationary.
    body : array_like of vertices, scenes.Polygon or scenes.Circle, optional
        The body's outline (for drawing and for placing new contacts on its boundary).
    names : list of str, optional
        Contact names (default '1', '2', ...).
    window : (xmin, xmax, ymin, ymax), optional
        Box the regions are clipped to; default a square around the body, the contacts and
        the region's corners, fixed from then on so that the picture does not jump.
    speed : float, optional
        |omega_z| of the rotations shown with moving contacts (> 0, default 1).

    Examples
    --------
    Example 12.5: the '+' corner (0, 0.5) of the region has contact mode SrBSr.

    >>> from grasping import scenes
    >>> m = CoRModel.from_scene(scenes.example_12_5())
    >>> m.sign_at([0, 0.5]), m.modes_at([0, 0.5])["+"], m.closed
    ('+', 'SrBSr', False)
    >>> m.add_contact([-0.5, 0.25], [np.cos(np.pi / 6), np.sin(np.pi / 6)])   # Figure 12.13 (right)
    3
    >>> m.closed, m.sign_at([0, 0.5])
    (True, '')
    """

    def __init__(self, points, normals, *, other_twists=None, body=None, names=None, window=None,
                 speed: float = 1.0):
        super().__init__(points, normals, body=body, names=names, window=window)
        self._others = self._check_others(other_twists, self.count)
        self._speed = as_scalar(speed, "speed", positive=True)
        self.window  # fixed now, from the contacts as given, so that later edits do not move the picture

    @classmethod
    def from_scene(cls, scene, *, window=None, moving: bool = True, **options):
        """A model of a scene's first body and the planar contacts whose normals point into it.

        Moving fingers come from ``scene.extras['other_twists']`` when ``moving`` is True.
        """
        P, N, names, body, contacts = _scene_parts(scene)
        others = scene.extras.get("other_twists") if moving else None
        if others is not None:
            keep = [i for i, c in enumerate(scene.contacts) if c.body == 1]
            others = np.asarray(others, dtype=float)[keep]
            if not np.any(others):
                others = None
        return cls(P, N, other_twists=others, body=None if body is None else body.shape, names=names,
                   window=window, **options)

    @staticmethod
    def _check_others(other_twists, j):
        if other_twists is None:
            return None
        W = as_point_rows(other_twists, "other_twists", dims=(3,), allow_empty=True)
        if W.shape[0] != j:
            raise ValueError(f"other_twists must have one twist per contact ({j}), got {W.shape[0]}")
        return W + 0.0

    # ---- settings and edits
    @property
    def other_twists(self):
        """Partner twists (j, 3), or None when every contact is stationary."""
        return None if self._others is None else self._others.copy()

    @property
    def moving(self) -> bool:
        """True when some partner moves."""
        return self._others is not None and bool(np.any(self._others != 0.0))

    @property
    def speed(self) -> float:
        """|omega_z| of the rotations drawn with moving contacts."""
        return self._speed

    def set_speed(self, speed):
        """Set |omega_z| for the moving-contact slice (> 0)."""
        self._speed = as_scalar(speed, "speed", positive=True)
        self._changed("settings")

    def set_other_twist(self, i, twist):
        """Set the planar twist of contact i's partner (zeros: stationary)."""
        k = self._index(i)
        W = np.zeros((self.count, 3)) if self._others is None else self._others
        W[k] = as_vector(twist, "twist", sizes=(3,))
        self._others = W
        self._changed("contacts")

    def set_contacts(self, points, normals, other_twists=None, names=None):
        """Replace every contact at once."""
        P, N = self._check_contacts(points, normals)
        W = self._check_others(other_twists, P.shape[0])
        names = [str(i + 1) for i in range(P.shape[0])] if names is None else [str(s) for s in names]
        if len(names) != P.shape[0]:
            raise ValueError(f"names must give one name per contact ({P.shape[0]}), got {len(names)}")
        self._points, self._normals, self._others, self._names = P, N, W, names
        self._changed("contacts")

    def add_contact(self, point, normal=None, *, other_twist=None, name=None, snap: bool = True):
        """Add a contact; returns its index.

        Without ``normal`` it takes the inward normal of the body edge nearest ``point`` (and,
        with ``snap``, moves onto that edge); without a body the normal is (0, 1).
        """
        p, n = self._new_contact_row(point, normal, snap)
        w = None if other_twist is None else as_vector(other_twist, "other_twist", sizes=(3,))
        self._append(p, n, name)
        if self._others is not None or w is not None:
            prev = np.zeros((self.count - 1, 3)) if self._others is None else self._others
            self._others = np.vstack([prev, (np.zeros(3) if w is None else w)[None, :]])
        self._changed("contacts")
        return self.count - 1

    def remove_contact(self, i):
        """Remove contact i."""
        k = self._index(i)
        self._delete(k)
        if self._others is not None:
            self._others = np.delete(self._others, k, axis=0)
        self._changed("contacts")

    # ---- what the library says
    @property
    def F(self) -> np.ndarray:
        """The contacts' normal wrenches as columns (3 x j)."""
        if self.count == 0:
            return np.zeros((3, 0))
        return contact_wrenches(self._points, self._normals)

    def _b(self) -> np.ndarray:
        """Normal speeds b_i = F_i^T V_i of the partners (zeros when stationary)."""
        if not self.moving:
            return np.zeros(self.count)
        return np.einsum("ij,ji->i", self._others, self.F)

    def _default_window(self) -> tuple:
        own = [self._points] + ([self._body] if self._body is not None else [])
        corners = [R.vertices for R in self._slices_in((-1.0, 1.0, -1.0, 1.0))]
        return _disk_window(own + corners, pad=0.45, cap=own)

    @property
    def region(self):
        """The :class:`grasping.cor.CoRRegion` of the stationary contacts (None when some move)."""
        if self.moving:
            return None
        return self._cached("region", lambda: cor_region(self.F, window=self.window))

    def _slices_in(self, window):
        """The '+' CoRs on the plane omega_z = +speed and the '-' CoRs on omega_z = -speed."""
        F, b = self.F, self._b()
        if not np.any(b):
            r = cor_region(F, window=window)
            return r.plus, r.minus
        up = F.copy()
        up[0] -= b / self._speed  # speed (1, y, -x) feasible: (m - b/speed) + f_x y - f_y x >= 0
        down = F.copy()
        down[0] += b / self._speed
        return cor_region(up, window=window).plus, cor_region(down, window=window).minus

    def _slices(self):
        return self._cached("slices", lambda: self._slices_in(self.window))

    @property
    def plus(self):
        """The feasible '+' CoRs (a :class:`grasping.cor.HalfPlaneRegion`)."""
        return self.region.plus if not self.moving else self._slices()[0]

    @property
    def minus(self):
        """The feasible '-' CoRs (a :class:`grasping.cor.HalfPlaneRegion`)."""
        return self.region.minus if not self.moving else self._slices()[1]

    @property
    def both(self):
        """The '±' CoRs (a :class:`grasping.cor.LinearSet`); None with moving contacts (plus ∩ minus)."""
        return None if self.moving else self.region.both

    @property
    def translations(self) -> tuple:
        """Arcs (start, end) in radians of the feasible translation directions."""
        if not self.moving:
            return self.region.translations
        return self._cached("translations", self._moving_translations)

    def _translation_speeds(self, D: np.ndarray):
        """For unit directions D (k, 2): the speeds lam with lam n_i . d >= b_i for all i, as [lo, hi].

        Returns (lo, hi, ok); ok is False where no lam > 0 works.
        """
        nd = D @ self._normals.T
        b = self._b()
        tol = tolerances.ZERO
        lo = np.where(nd > tol, b / np.where(nd > tol, nd, 1.0), -np.inf).max(axis=1, initial=0.0)
        hi = np.where(nd < -tol, b / np.where(nd < -tol, nd, 1.0), np.inf).min(axis=1, initial=np.inf)
        flat_ok = np.all((np.abs(nd) > tol) | (b[None, :] <= tol), axis=1)
        return lo, hi, flat_ok & (hi > 0.0) & (lo <= hi)

    def _moving_translations(self) -> tuple:
        angles = np.linspace(0.0, 2.0 * np.pi, RING_SAMPLES, endpoint=False)
        _, _, ok = self._translation_speeds(np.column_stack([np.cos(angles), np.sin(angles)]))
        return _arcs_from_mask(ok, angles)

    @property
    def form_closure(self):
        """:func:`grasping.closure.form_closure` of the contacts (None when some move)."""
        if self.moving:
            return None
        return self._cached("closure", lambda: form_closure(self.F))

    @property
    def closed(self) -> bool:
        """True when no motion is possible: form closure, or with moving contacts no feasible twist."""
        if self.moving:
            return self._cached("empty", lambda: feasible_twists(self._points, self._normals, self._others).empty)
        return bool(self.form_closure)

    def verdict(self) -> str:
        """One sentence on whether the body can move."""
        if self.moving:
            if self.closed:
                return "No feasible motion: the moving contacts cannot all be kept without penetration."
            return f"Moving contacts: feasible rotations shown at |ω| = {self._speed:g}."
        if self.count == 0:
            return "Not in form closure: there are no contacts."
        if self.closed:
            return "Form closure: no motion is feasible."
        return "Not in form closure: the shaded CoRs (and lit directions) are feasible motions."

    def _twist(self, point, sign: str) -> np.ndarray:
        x, y = point
        s = 1.0 if sign == "+" else -1.0
        return s * self._speed * np.array([1.0, y, -x]) + 0.0

    def modes_at(self, point) -> dict:
        """The contact mode of the '+' and of the '-' CoR at ``point`` (None: infeasible).

        Stationary contacts: :func:`grasping.cor.cor_contact_mode`; moving contacts: the
        mode of the rotation at speed ``speed`` (:func:`grasping.labels.contact_mode`).
        """
        q = as_vector(point, "point", sizes=(2,))
        out = {}
        for s in ("+", "-"):
            if self.count == 0:
                out[s] = ""
            elif self.moving:
                out[s] = contact_mode(self._twist(q, s), self._points, self._normals, self._others)
            else:
                out[s] = cor_contact_mode(CoR(tuple(q), sign=s), self._points, self._normals)
        return out

    def translation_mode(self, direction):
        """The contact mode of the translation along ``direction`` (None: infeasible).

        With moving contacts the speed is 1 if that keeps every contact, else the feasible
        speed nearest 1.
        """
        d = as_unit(direction, "direction", sizes=(2,))
        if self.count == 0:
            return ""
        if not self.moving:
            return contact_mode(np.array([0.0, d[0], d[1]]), self._points, self._normals)
        lo, hi, ok = self._translation_speeds(d[None, :])
        if not ok[0]:
            return None
        lam = float(np.clip(1.0, lo[0], hi[0]))
        return contact_mode(np.array([0.0, lam * d[0], lam * d[1]]), self._points, self._normals, self._others)

    def sign_at(self, point) -> str:
        """Which CoR signs are feasible at ``point``: '+', '-', '±' (both) or '' (neither)."""
        m = self.modes_at(point)
        plus, minus = m["+"] is not None, m["-"] is not None
        return "±" if plus and minus else ("+" if plus else ("-" if minus else ""))

    def describe(self, point) -> str:
        """A one-line readout of the CoR at ``point``: feasible signs with their contact modes."""
        q = as_vector(point, "point", sizes=(2,))
        m = self.modes_at(q)
        parts = []
        for s, shown in (("+", "+"), ("-", "−")):
            parts.append(f"'{shown}' {m[s] if m[s] is not None else 'infeasible'}")
        return f"CoR ({q[0]:.2f}, {q[1]:.2f}): " + ", ".join(parts)

    def mode_cells(self):
        """:func:`grasping.cor.cor_mode_cells` of the stationary contacts, clipped to the window."""
        if self.moving:
            raise ValueError("mode cells are defined for stationary contacts only (this model has moving ones)")
        if self.count == 0:
            return ()
        return self._cached("cells", lambda: cor_mode_cells(self._points, self._normals, self.window,
                                                            include_zero=False))

    def snap(self, point, within: float, *, to: str = "cells") -> np.ndarray:
        """``point`` moved onto the nearest corner or line piece within ``within`` (else unchanged).

        Sketching exactly on a contact normal or at a corner by hand is hopeless; snapping
        puts the point there when it is close. ``to='cells'`` snaps to the corners and edges of
        the feasible region's mode cells; ``to='lines'`` to the contact points, the crossings
        of the contact normal lines and the lines themselves, which gives nothing away about
        feasibility. Moving contacts: the point is returned unchanged.
        """
        q = as_vector(point, "point", sizes=(2,))
        within = as_scalar(within, "within", minimum=0.0)
        if to not in ("cells", "lines"):
            raise ValueError(f"to must be 'cells' or 'lines', got {to!r}")
        if self.moving or self.count == 0:
            return q
        if to == "cells":
            cells = self.mode_cells()
            corners = [c.geometry[0] for c in cells if c.kind == "vertex" and c.geometry.shape[0]]
            pieces = [c.geometry for c in cells if c.kind == "edge" and c.geometry.shape[0] == 2]
        else:
            corners = list(self._points)
            P, N = self._points, self._normals
            for i in range(len(P)):
                for k in range(i + 1, len(P)):
                    det = float(N[i, 0] * N[k, 1] - N[i, 1] * N[k, 0])
                    if abs(det) > tolerances.RANK:
                        r = P[k] - P[i]
                        t = float(r[0] * N[k, 1] - r[1] * N[k, 0]) / det
                        corners.append(P[i] + t * N[i])
            reach = 4.0 * max(self.window[1] - self.window[0], self.window[3] - self.window[2])
            pieces = [np.array([p - reach * n, p + reach * n]) for p, n in zip(P, N)]
        if corners:
            C = np.array(corners)
            d = np.hypot(*(C - q).T)
            k = int(np.argmin(d))
            if d[k] <= within:
                return C[k] + 0.0
        best, best_d = None, within
        for G in pieces:
            u = G[1] - G[0]
            t = min(1.0, max(0.0, float((q - G[0]) @ u) / float(u @ u)))
            foot = G[0] + t * u
            dist = float(np.hypot(*(q - foot)))
            if dist <= best_d:
                best, best_d = foot, dist
        return q if best is None else best + 0.0

    # ---- sketch
    def place(self, point, sign, mode: str = ""):
        """Add a labelled CoR to the sketch: ``sign`` '+', '-' or '±' and the claimed ``mode``."""
        self._add_to_sketch({"point": point, "sign": sign, "mode": mode})

    def place_translation(self, direction, mode: str = ""):
        """Add a labelled translation (a CoR at infinity, sign '0') to the sketch."""
        self._add_to_sketch({"direction": direction, "sign": "0", "mode": mode})

    def _validate_sketch(self, sketch) -> list:
        return validate_cor_sketch(sketch)

    def grade(self, *, tol: float = 0.1, required="signs") -> dict:
        """Grade the current sketch against the library (see :func:`grade_cor_sketch`)."""
        if self.moving:
            raise ValueError("sketches are graded against stationary contacts only")
        return grade_cor_sketch(self._sketch, self._points, self._normals, window=self.window, tol=tol,
                                required=required)


# --- the moment-label model ----------------------------------------------------------------------

class MomentLabelModel(_ContactModel):
    """Friction cones of planar contacts as lines of force, their moment labels and force closure.

    The composite wrench cone is spanned by the friction-cone edges of every contact
    (:func:`grasping.friction.friction_cone_wrenches`), or, when a contact ``mode`` is given,
    by the edges each contact can transmit with its label
    (:func:`grasping.friction.label_wrench_cone`: R both edges, Sl/Sr one, B none). Its
    moment labels are :func:`grasping.moment_labels.moment_label_regions` of those wrenches.
    An optional external wrench (gravity at the centre of mass, any ``F_ext``) and a linear
    acceleration of the body give the wrench the contacts must supply,
    ``G (0, a_x, a_y) - F_ext`` (equation 12.31 with omega = 0), tested against the cone.

    Parameters
    ----------
    points, normals : array_like, shape (j, 2)
    mu : float or sequence of j floats, optional
        Friction coefficients (>= 0), default 0.
    body : array_like of vertices, scenes.Polygon or scenes.Circle, optional
    names : list of str, optional
    window : (xmin, xmax, ymin, ymax), optional
    mode : str, optional
        A contact mode such as 'SlR' (one label per contact); default: full friction cones.
    mass : float, optional
        Body mass (> 0); with ``com`` it adds gravity m g along -y.
    com : array_like, shape (2,), optional
    g : float, optional
        Gravitational acceleration (default 9.81).
    F_ext : array_like, shape (3,), optional
        A further external wrench (m_z, f_x, f_y) on the body.
    acceleration : array_like, shape (2,), optional
        Linear acceleration (a_x, a_y) of the body (needs ``mass`` and ``com``), default 0.

    Examples
    --------
    Example 12.9: the fingers cannot hold the block at rest, but can while accelerating to the
    left at 2g.

    >>> from grasping import scenes
    >>> m = MomentLabelModel.from_scene(scenes.example_12_9())
    >>> m.supported, bool(m.force_closure)
    (False, False)
    >>> m.set_acceleration([-2 * 9.81, 0.0])
    >>> m.supported
    True
    """

    def __init__(self, points, normals, mu=0.0, *, body=None, names=None, window=None, mode=None, mass=None,
                 com=None, g: float = 9.81, F_ext=None, acceleration=(0.0, 0.0), inertia=None):
        super().__init__(points, normals, body=body, names=names, window=window)
        self._mu = self._check_mu(mu, self.count)
        self._mode = self._check_mode(mode, self.count)
        if (mass is None) != (com is None):
            raise ValueError("mass and com must be given together (gravity acts at the centre of mass)")
        self._mass = None if mass is None else as_scalar(mass, "mass", positive=True)
        self._com = None if com is None else as_vector(com, "com", sizes=(2,)) + 0.0
        self._inertia = None if inertia is None else as_scalar(inertia, "inertia", positive=True)
        self._g = as_scalar(g, "g", minimum=0.0)
        self._gravity = self._mass is not None
        self._F_ext = None if F_ext is None else as_vector(F_ext, "F_ext", sizes=(3,)) + 0.0
        self._accel = self._check_accel(acceleration)
        if np.any(self._accel != 0) and self._mass is None:
            raise ValueError("acceleration needs mass and com")
        self.window  # fixed now (see CoRModel)

    @classmethod
    def from_scene(cls, scene, *, window=None, gravity=None, **options):
        """A model of a scene's first body and the planar contacts (with their mu) pointing into it.

        With ``gravity`` (default: when the body has a mass and a centre of mass) the body's
        weight is the external wrench.
        """
        P, N, names, body, contacts = _scene_parts(scene)
        mu = [c.mu for c in contacts]
        if gravity is None:
            gravity = body is not None and body.mass is not None and body.com is not None
        if gravity:
            if body is None or body.mass is None or body.com is None:
                raise ValueError(f"gravity needs a body with mass and com; scene {scene.name!r} has none")
            options.setdefault("mass", body.mass)
            options.setdefault("com", body.com[:2])
            if "inertia" in scene.extras:
                options.setdefault("inertia", scene.extras["inertia"])
        return cls(P, N, mu, body=None if body is None else body.shape, names=names, window=window, **options)

    @staticmethod
    def _check_mu(mu, j):
        a = as_float_array(mu, "mu")
        if a.ndim == 0:
            a = np.full(j, float(a))
        if a.shape != (j,):
            raise ValueError(f"mu must be one number or {j} numbers (one per contact), got shape {a.shape}")
        if np.any(a < 0):
            raise ValueError(f"mu must be >= 0, got {a[a < 0][0]:g}")
        return a + 0.0

    @staticmethod
    def _check_mode(mode, j):
        if mode is None:
            return None
        if not isinstance(mode, str) or not _MODE_RE.match(mode):
            raise ValueError(f"mode must be a string of contact labels R, Sl, Sr, B, got {mode!r}")
        labels = re.findall(r"Sl|Sr|R|B", mode)
        if len(labels) != j:
            raise ValueError(f"mode must give one label per contact ({j}), got {mode!r}")
        return labels

    @staticmethod
    def _check_accel(a):
        return as_vector(a, "acceleration", sizes=(2,)) + 0.0

    # ---- settings and edits
    @property
    def mu(self) -> np.ndarray:
        """Friction coefficient of each contact (a copy)."""
        return self._mu.copy()

    def set_mu(self, mu, i=None):
        """Set the friction coefficient of contact i, or of every contact when ``i`` is None."""
        v = as_scalar(mu, "mu", minimum=0.0)
        if i is None:
            self._mu[:] = v
        else:
            self._mu[self._index(i)] = v
        self._changed("contacts")

    @property
    def mode(self):
        """The contact mode whose cones are drawn (a string), or None for the full friction cones."""
        return None if self._mode is None else "".join(self._mode)

    def set_mode(self, mode):
        """Draw the cones a contact mode allows ('SlR', ...), or the full cones with None."""
        self._mode = self._check_mode(mode, self.count)
        self._changed("settings")

    @property
    def mass(self):
        """Body mass, or None."""
        return self._mass

    @property
    def com(self):
        """Centre of mass (a copy), or None."""
        return None if self._com is None else self._com.copy()

    @property
    def gravity(self) -> bool:
        """Whether the body's weight is applied (needs mass and com)."""
        return self._gravity

    def set_gravity(self, on: bool):
        """Switch the body's weight on or off."""
        if on and self._mass is None:
            raise ValueError("on: gravity needs the model's mass and com")
        self._gravity = bool(on)
        self._changed("settings")

    @property
    def acceleration(self) -> np.ndarray:
        """The body's linear acceleration (a_x, a_y)."""
        return self._accel.copy()

    def set_acceleration(self, acceleration):
        """Set the body's linear acceleration (a_x, a_y); needs mass and com unless zero."""
        a = self._check_accel(acceleration)
        if np.any(a != 0) and self._mass is None:
            raise ValueError("acceleration needs the model's mass and com")
        self._accel = a
        self._changed("settings")

    def set_external_wrench(self, F_ext):
        """Set a further external wrench (m_z, f_x, f_y), or None for none."""
        self._F_ext = None if F_ext is None else as_vector(F_ext, "F_ext", sizes=(3,)) + 0.0
        self._changed("settings")

    def set_contacts(self, points, normals, mu=0.0, names=None):
        """Replace every contact at once (this clears a contact mode)."""
        P, N = self._check_contacts(points, normals)
        m = self._check_mu(mu, P.shape[0])
        names = [str(i + 1) for i in range(P.shape[0])] if names is None else [str(s) for s in names]
        if len(names) != P.shape[0]:
            raise ValueError(f"names must give one name per contact ({P.shape[0]}), got {len(names)}")
        self._points, self._normals, self._mu, self._names, self._mode = P, N, m, names, None
        self._changed("contacts")

    def add_contact(self, point, normal=None, *, mu=None, name=None, snap: bool = True):
        """Add a contact (see :meth:`CoRModel.add_contact`); ``mu`` defaults to the last contact's.

        Returns its index. A contact mode, if set, gets 'R' for the new contact.
        """
        p, n = self._new_contact_row(point, normal, snap)
        m = (float(self._mu[-1]) if self.count else 0.0) if mu is None else as_scalar(mu, "mu", minimum=0.0)
        self._append(p, n, name)
        self._mu = np.append(self._mu, m)
        if self._mode is not None:
            self._mode.append("R")
        self._changed("contacts")
        return self.count - 1

    def remove_contact(self, i):
        """Remove contact i."""
        k = self._index(i)
        self._delete(k)
        self._mu = np.delete(self._mu, k)
        if self._mode is not None:
            del self._mode[k]
        self._changed("contacts")

    # ---- what the library says
    @property
    def wrenches(self) -> np.ndarray:
        """The generators of the composite wrench cone as columns (3 x e)."""
        return self._cached("F", self._wrenches)

    def _wrenches(self):
        if self.count == 0:
            return np.zeros((3, 0))
        if self._mode is None:
            return friction_cone_wrenches(self._points, self._normals, self._mu)[0]
        cols = [label_wrench_cone(lab, p, n, mu)
                for lab, p, n, mu in zip(self._mode, self._points, self._normals, self._mu)]
        return np.hstack(cols) if cols else np.zeros((3, 0))

    @property
    def edge_contacts(self) -> np.ndarray:
        """The contact index of each column of :attr:`wrenches`."""
        def compute():
            if self.count == 0:
                return np.zeros(0, dtype=int)
            if self._mode is None:
                return friction_cone_wrenches(self._points, self._normals, self._mu)[1]
            return np.concatenate([np.full(label_wrench_cone(lab, p, n, mu).shape[1], i, dtype=int)
                                   for i, (lab, p, n, mu) in enumerate(zip(self._mode, self._points,
                                                                           self._normals, self._mu))])
        return self._cached("owner", compute)

    def _default_window(self) -> tuple:
        own = [self._points] + ([self._body] if self._body is not None else [])
        if self._com is not None:
            own.append(self._com)
        R = moment_label_regions(self.wrenches, window=(-1.0, 1.0, -1.0, 1.0))
        return _disk_window(own + [R.plus.vertices, R.minus.vertices], pad=0.3, cap=own)

    @property
    def regions(self):
        """The :class:`grasping.moment_labels.MomentLabelRegions` of the composite cone."""
        return self._cached("regions", lambda: moment_label_regions(self.wrenches, window=self.window))

    @property
    def force_closure(self):
        """:func:`grasping.closure.force_closure` of the contacts with their mu (full cones)."""
        def compute():
            if self.count == 0:
                return form_closure(np.zeros((3, 0)))
            return force_closure(self._points, self._normals, self._mu)
        return self._cached("closure", compute)

    @property
    def closure_by_labels(self):
        """:func:`grasping.moment_labels.force_closure_by_moment_labels` of :attr:`wrenches`."""
        return self._cached("labels_closure", lambda: force_closure_by_moment_labels(self.wrenches))

    @property
    def external_wrench(self):
        """The external wrench on the body (gravity plus ``F_ext``), or None when there is none."""
        W = None
        if self._gravity and self._mass is not None:
            W = gravity_wrench(self._mass, self._com, self._g)
        if self._F_ext is not None:
            W = self._F_ext.copy() if W is None else W + self._F_ext
        return W

    @property
    def required_wrench(self):
        """The wrench the contacts must supply, G (0, a) - F_ext; None with no load and no acceleration."""
        F_ext = self.external_wrench
        moving = bool(np.any(self._accel != 0))
        if F_ext is None and not moving:
            return None
        W = np.zeros(3) if F_ext is None else -F_ext
        if moving:
            # only the linear acceleration enters (alpha = 0), so the inertia value does not matter
            G = spatial_inertia(self._mass, self._inertia or 1.0, self._com)
            W = W + G @ np.array([0.0, self._accel[0], self._accel[1]])
        return W + 0.0

    @property
    def supported(self):
        """Whether the required wrench lies in the composite cone (None when nothing is required)."""
        W = self.required_wrench
        if W is None:
            return None
        return self._cached("supported", lambda: in_wrench_cone(W, self.wrenches) if self.count else False)

    def verdict(self) -> str:
        """One or two sentences: force closure, and whether the load can be balanced."""
        fc = self.force_closure
        text = "Force closure: the contacts can resist any wrench." if fc else "Not in force closure."
        if self._mode is not None:
            text += f" Cones drawn for contact mode {self.mode}."
        W = self.required_wrench
        if W is not None:
            ok = self.supported
            tiny = np.abs(W) <= tolerances.ZERO * max(1.0, float(np.abs(W).max()))  # no "-0" or "1e-17" shown
            w = ", ".join(f"{v:.3g}" for v in np.where(tiny, 0.0, W))
            text += (f" Required contact wrench ({w}): "
                     + ("inside the composite cone (balanced)." if ok else "outside the composite cone."))
        return text

    def label_at(self, point) -> str:
        """The moment label of ``point`` (:func:`grasping.moment_labels.moment_label`)."""
        q = as_vector(point, "point", sizes=(2,))
        if self.wrenches.shape[1] == 0:
            return "±"  # no wrench: every (empty) moment condition holds
        return moment_label(q, self.wrenches)

    def describe(self, point) -> str:
        """A one-line readout of the moment label at ``point``."""
        q = as_vector(point, "point", sizes=(2,))
        lab = self.label_at(q).replace("-", "−")
        return f"Point ({q[0]:.2f}, {q[1]:.2f}): label '{lab}'" if lab else \
            f"Point ({q[0]:.2f}, {q[1]:.2f}): no label (moments of both signs)"

    # ---- sketch
    def place(self, point, label):
        """Add a labelled point to the sketch: ``label`` '+', '-', '±' or '' (no label)."""
        self._add_to_sketch({"point": point, "label": label})

    def _validate_sketch(self, sketch) -> list:
        return validate_moment_label_sketch(sketch)

    def grade(self, *, tol: float = 0.1, required="labels") -> dict:
        """Grade the current sketch against the library (see :func:`grade_moment_label_sketch`)."""
        return grade_moment_label_sketch(self._sketch, self.wrenches, window=self.window, tol=tol,
                                         required=required)


# --- sketch validation ---------------------------------------------------------------------------

def _items(sketch, name):
    if isinstance(sketch, dict) or isinstance(sketch, (str, bytes)):
        raise ValueError(f"{name} must be a list of dicts, got {type(sketch).__name__}")
    try:
        items = list(sketch)
    except TypeError:
        raise ValueError(f"{name} must be a list of dicts, got {type(sketch).__name__}") from None
    for k, item in enumerate(items):
        if not isinstance(item, dict):
            raise ValueError(f"{name}[{k}] must be a dict, got {type(item).__name__}")
    return items


def _xy(value, name) -> list:
    """A point as two plain floats, rounded to 12 decimals (round-off of snapping drops out)."""
    v = as_vector(value, name, sizes=(2,))
    return [round(float(v[0]), 12) + 0.0, round(float(v[1]), 12) + 0.0]


def validate_cor_sketch(sketch) -> list:
    """Check a CoR sketch and return it normalised (signs '+', '-', '±', '0'; floats; modes as str).

    Parameters
    ----------
    sketch : list of dict
        ``{"point": [x, y], "sign": "+" | "-" | "±", "mode": "SrBSr"}`` or, for a translation,
        ``{"direction": [dx, dy], "sign": "0", "mode": ...}``; ``mode`` optional.

    Returns
    -------
    list of dict
        New dicts with keys "point" (plain floats rounded to 12 decimals; or "direction", a
        unit vector), "sign" and "mode".

    Raises
    ------
    ValueError
        Naming the item and key that is wrong.

    Examples
    --------
    >>> validate_cor_sketch([{"point": (0, 0.5), "sign": "+", "mode": "SrBSr"}, {"point": [1, 2], "sign": "−"}])
    [{'point': [0.0, 0.5], 'sign': '+', 'mode': 'SrBSr'}, {'point': [1.0, 2.0], 'sign': '-', 'mode': ''}]
    """
    out = []
    for k, item in enumerate(_items(sketch, "sketch")):
        sign = item.get("sign")
        if sign not in _SIGN_ALIASES:
            raise ValueError(f"sketch[{k}]['sign'] must be '+', '-', '±' or '0', got {sign!r}")
        sign = _SIGN_ALIASES[sign]
        mode = item.get("mode", "") or ""
        if not isinstance(mode, str) or not _MODE_RE.match(mode):
            raise ValueError(f"sketch[{k}]['mode'] must be contact labels R, Sl, Sr, B run together, got {mode!r}")
        if sign == "0":
            if "direction" not in item or "point" in item:
                raise ValueError(f"sketch[{k}]: a translation (sign '0') needs a 'direction' and no 'point'")
            d = as_vector(item["direction"], f"sketch[{k}]['direction']", sizes=(2,))
            if abs(float(np.hypot(*d)) - 1.0) > tolerances.ZERO:  # keep stored unit vectors bit for bit
                d = as_unit(d, f"sketch[{k}]['direction']", sizes=(2,))
            out.append({"direction": [float(d[0]) + 0.0, float(d[1]) + 0.0], "sign": "0", "mode": mode})
        else:
            if "point" not in item:
                raise ValueError(f"sketch[{k}] needs a 'point' [x, y]")
            out.append({"point": _xy(item["point"], f"sketch[{k}]['point']"), "sign": sign, "mode": mode})
    return out


def validate_moment_label_sketch(sketch) -> list:
    """Check a moment-label sketch and return it normalised.

    Parameters
    ----------
    sketch : list of dict
        ``{"point": [x, y], "label": "+" | "-" | "±" | ""}``.

    Returns
    -------
    list of dict

    Raises
    ------
    ValueError
        Naming the item and key that is wrong.

    Examples
    --------
    >>> validate_moment_label_sketch([{"point": [-0.5, 0], "label": "+"}, {"point": [3, 3], "label": ""}])
    [{'point': [-0.5, 0.0], 'label': '+'}, {'point': [3.0, 3.0], 'label': ''}]
    """
    out = []
    for k, item in enumerate(_items(sketch, "sketch")):
        label = item.get("label")
        if label not in _LABEL_ALIASES:
            raise ValueError(f"sketch[{k}]['label'] must be '+', '-', '±' or '', got {label!r}")
        if "point" not in item:
            raise ValueError(f"sketch[{k}] needs a 'point' [x, y]")
        out.append({"point": _xy(item["point"], f"sketch[{k}]['point']"), "label": _LABEL_ALIASES[label]})
    return out


# --- grading -------------------------------------------------------------------------------------

def _check_tol(tol) -> float:
    return as_scalar(tol, "tol", positive=True)


def _in_arcs(angle: float, arcs, slack: float) -> bool:
    for s, e in arcs:
        a = (angle - s) % (2.0 * np.pi)
        if a <= (e - s) + slack or a >= 2.0 * np.pi - slack:
            return True
    return False


def _summary(results, features) -> dict:
    placed = len(results)
    confirmed = sum(1 for r in results if r["ok"])
    complete = all(f["marked"] for f in features)
    return {
        "placed": placed,
        "confirmed": confirmed,
        "fraction": confirmed / placed if placed else 1.0,
        "points": results,
        "required": features,
        "complete": complete,
        "passed": confirmed == placed and complete,
    }


def grade_cor_sketch(sketch, points, normals, *, window=None, tol: float = 0.1, angle_tol: float = 3.0,
                     required="signs") -> dict:
    """Grade a CoR sketch against the library, for a body against stationary contacts.

    An item claiming sign '+' (or '-') at q is confirmed when a feasible CoR of that sign lies
    within ``tol`` of q (:func:`grasping.cor.cor_region`); '±' needs a point of the '±' set
    within ``tol``. A claimed mode must be the mode of a cell of
    :func:`grasping.cor.cor_mode_cells` with that sign lying within ``tol`` of q (for '±',
    of either sign), so a point placed near a normal line or a corner can claim the edge's
    or the corner's mode. A translation item is confirmed when its direction lies within
    ``angle_tol`` degrees of a feasible direction and, if a mode is claimed, when that is
    the contact mode of the translation (or of a direction within ``angle_tol``).

    Parameters
    ----------
    sketch : list of dict
        See :func:`validate_cor_sketch`.
    points, normals : array_like, shape (j, 2)
        The stationary contacts.
    window : (xmin, xmax, ymin, ymax), optional
        Box of the picture (it is enlarged as needed to hold every sketched point); required
        cells are those inside it. Default: the window of ``cor_region``.
    tol : float, optional
        Distance in the plane within which a claim may be confirmed (default 0.1).
    angle_tol : float, optional
        Degrees, for translation directions (default 3).
    required : None, 'signs', 'vertices', 'modes', 'cells' or list of dict, optional
        Features the sketch must mark with a confirmed item: 'signs' (default) one item of
        each sign whose region shows in the window; 'vertices' an item of the right sign
        within ``tol`` of every corner of the '+' and '-' regions in the window (one
        anywhere in a region without corners), which pins down the regions' shape;
        'modes' every (sign, mode) pair of the finite cells in the window; 'cells' every
        finite cell in the window, each with an item of its sign and mode within ``tol`` of
        it; or a list of ``{"sign": s, "mode": m}`` (mode optional). '±' items count for
        both signs.

    Returns
    -------
    dict
        ``placed``, ``confirmed``, ``fraction`` (confirmed / placed; 1.0 for an empty
        sketch), ``points`` (per item: the claim, ``sign_ok``, ``mode_ok`` (None when no mode
        was claimed), ``ok`` and the ``library`` modes at the exact point), ``required``
        (per feature: the feature and ``marked``), ``complete`` and ``passed`` (every item
        confirmed and every feature marked).

    Raises
    ------
    ValueError
        On a malformed sketch, bad contacts, a non-positive ``tol`` or an unknown ``required``.

    Examples
    --------
    Example 12.5: the '+' corner (0, 0.5) is SrBSr; a '-' CoR at (0, 0) is infeasible.

    >>> from grasping import scenes
    >>> s = scenes.example_12_5()
    >>> g = grade_cor_sketch([{"point": [0, 0.5], "sign": "+", "mode": "SrBSr"},
    ...                       {"point": [0, -1], "sign": "-"}], s.points, s.normals)
    >>> [p["ok"] for p in g["points"]], g["fraction"], g["complete"]
    ([True, False], 0.5, False)
    """
    items = validate_cor_sketch(sketch)
    P = as_point_rows(points, "points", dims=(2,))
    N = as_unit_rows(normals, "normals", dims=(2,))
    if P.shape != N.shape:
        raise ValueError(f"points and normals must have the same shape, got {P.shape} and {N.shape}")
    tol = _check_tol(tol)
    slack = np.radians(as_scalar(angle_tol, "angle_tol", minimum=0.0))
    F = contact_wrenches(P, N)
    base = cor_region(F).window if window is None else _check_box(window, "window")
    win = _grow_window(base, [it["point"] for it in items if "point" in it], 2.0 * tol + 0.5)
    region = cor_region(F, window=win)
    cells = cor_mode_cells(P, N, win, include_zero=False)
    finite = [c for c in cells if c.kind in ("area", "edge", "vertex")]

    results = []
    for it in items:
        sign, mode = it["sign"], it["mode"]
        res = dict(it)
        if sign == "0":
            d = np.asarray(it["direction"])
            ang = float(np.arctan2(d[1], d[0])) % (2.0 * np.pi)
            res["sign_ok"] = _in_arcs(ang, region.translations, slack)
            lib = contact_mode(np.array([0.0, d[0], d[1]]), P, N)
            res["library"] = {"0": lib}
            if mode:
                near = [c.mode for c in cells if c.sign == "0" and c.kind in ("arc", "direction")
                        and _in_arcs(ang, [tuple(c.geometry)], slack)]
                res["mode_ok"] = res["sign_ok"] and (mode == lib or mode in near)
            else:
                res["mode_ok"] = None
        else:
            q = np.asarray(it["point"])
            if sign == "±":
                res["sign_ok"] = _dist_to_piece(q, region.both.clip(win)) <= tol
            else:
                piece = region.plus if sign == "+" else region.minus
                res["sign_ok"] = (not piece.empty) and _dist_to_piece(q, piece.polygon) <= tol
            res["library"] = {s: cor_contact_mode(CoR(tuple(q), sign=s), P, N) for s in ("+", "-")}
            if mode:
                signs = ("+", "-") if sign == "±" else (sign,)
                res["mode_ok"] = res["sign_ok"] and any(
                    c.sign in signs and c.mode == mode and _dist_to_piece(q, c.geometry) <= tol for c in finite)
            else:
                res["mode_ok"] = None
        res["ok"] = bool(res["sign_ok"]) and res["mode_ok"] is not False
        results.append(res)

    def claims(r, sign):
        return r["ok"] and (r["sign"] == sign or (r["sign"] == "±" and sign in ("+", "-")))

    # the cells the picture shows: those with something inside the (unenlarged) window
    visible = [c for c in cor_mode_cells(P, N, base, include_zero=False)
               if c.kind in ("area", "edge", "vertex") and c.geometry.shape[0]]
    features = []
    if required is None:
        pass
    elif isinstance(required, str):
        if required == "signs":
            base_region = cor_region(F, window=base)
            for s, piece in (("+", base_region.plus), ("-", base_region.minus)):
                if not piece.empty and piece.polygon.shape[0]:
                    features.append({"feature": {"sign": s}, "marked": any(claims(r, s) for r in results)})
        elif required == "modes":
            pairs = sorted({(c.sign, c.mode) for c in visible})
            for s, m in pairs:
                features.append({"feature": {"sign": s, "mode": m},
                                 "marked": any(claims(r, s) and r["mode"] == m for r in results)})
        elif required == "vertices":
            base_region = cor_region(F, window=base)
            for s, piece in (("+", base_region.plus), ("-", base_region.minus)):
                if piece.empty:
                    continue
                for v in np.asarray(piece.vertices, dtype=float).reshape(-1, 2):
                    x0, x1, y0, y1 = base
                    if not (x0 <= v[0] <= x1 and y0 <= v[1] <= y1):
                        continue
                    marked = any(claims(r, s) and "point" in r and np.linalg.norm(np.asarray(r["point"]) - v) <= tol
                                 for r in results)
                    features.append({"feature": {"sign": s, "vertex": [float(v[0]), float(v[1])]}, "marked": marked})
                if not any(f["feature"]["sign"] == s for f in features) and piece.polygon.shape[0]:
                    features.append({"feature": {"sign": s}, "marked": any(claims(r, s) for r in results)})
        elif required == "cells":
            for c in visible:
                marked = any(claims(r, c.sign) and r["mode"] == c.mode and "point" in r
                             and _dist_to_piece(np.asarray(r["point"]), c.geometry) <= tol for r in results)
                features.append({"feature": {"sign": c.sign, "mode": c.mode, "kind": c.kind}, "marked": marked})
        else:
            raise ValueError(
                f"required must be None, 'signs', 'vertices', 'modes', 'cells' or a list of dicts, got {required!r}")
    else:
        for k, f in enumerate(_items(required, "required")):
            s = _SIGN_ALIASES.get(f.get("sign"))
            if s is None:
                raise ValueError(f"required[{k}]['sign'] must be '+', '-', '±' or '0', got {f.get('sign')!r}")
            m = f.get("mode", "") or ""
            marked = any((claims(r, s) or (s in ("±", "0") and r["ok"] and r["sign"] == s))
                         and (not m or r["mode"] == m) for r in results)
            features.append({"feature": {"sign": s, **({"mode": m} if m else {})}, "marked": marked})
    return _summary(results, features)


def _blank_near(q: np.ndarray, F: np.ndarray, tol: float) -> bool:
    """Whether a point without a label lies within tol of q (checked at q and 16 points around it)."""
    t = np.linspace(0.0, 2.0 * np.pi, 16, endpoint=False)
    probes = np.vstack([q, q + tol * np.column_stack([np.cos(t), np.sin(t)])])
    return any(moment_label(p, F) == "" for p in probes)


def grade_moment_label_sketch(sketch, wrenches, *, window=None, tol: float = 0.1, required="labels") -> dict:
    """Grade a moment-label sketch against the library's labels of the cone pos(wrenches).

    A '+' (or '-') item at q is confirmed when a point of the library's '+' (or '-') region
    (:func:`grasping.moment_labels.moment_label_regions`) lies within ``tol`` of q; '±' needs
    a point where every line of force passes within ``tol``; '' (no label) needs an unlabelled
    point at q or on the circle of radius ``tol`` around it.

    Parameters
    ----------
    sketch : list of dict
        See :func:`validate_moment_label_sketch`.
    wrenches : 3 x j array or list of 3-vectors
        The generators of the composite wrench cone (e.g. friction-cone edge wrenches).
    window : (xmin, xmax, ymin, ymax), optional
        Box of the picture; required labels are those whose region shows in it.
    tol : float, optional
        Distance within which a claim may be confirmed (default 0.1).
    required : None, 'labels' or list of dict, optional
        'labels' (default): one confirmed item for each kind of label the window shows: '+'
        and '-' where their regions show, '±' where every line of force meets, and '' where
        points carry no label (so in force closure the sketch must mark an unlabelled point;
        an empty sketch is never complete while the window shows anything); or a list of
        ``{"label": s}``.

    Returns
    -------
    dict
        As :func:`grade_cor_sketch`, with per-item ``label``, ``ok`` and the ``library``
        label at the exact point.

    Raises
    ------
    ValueError
        On a malformed sketch, bad wrenches, a non-positive ``tol`` or an unknown ``required``.

    Examples
    --------
    Figure 12.21(c): three lines of force leave the '+' triangle (0, 0), (-1, 2), (-1, -2).

    >>> from grasping import scenes
    >>> F = scenes.figure_12_21("c").extras["wrenches"]
    >>> g = grade_moment_label_sketch([{"point": [-0.6, 0], "label": "+"}], F)
    >>> g["fraction"], g["complete"]                 # right, but the unlabelled points are not marked
    (1.0, False)
    >>> g = grade_moment_label_sketch([{"point": [-0.6, 0], "label": "+"}, {"point": [1, 0], "label": ""}], F)
    >>> g["fraction"], g["complete"]
    (1.0, True)
    >>> grade_moment_label_sketch([{"point": [2, 0], "label": "-"}], F)["points"][0]["ok"]
    False
    """
    items = validate_moment_label_sketch(sketch)
    F = as_wrench_columns(wrenches)
    tol = _check_tol(tol)
    base = moment_label_regions(F).window if window is None else _check_box(window, "window")
    win = _grow_window(base, [it["point"] for it in items], 2.0 * tol + 0.5)
    R = moment_label_regions(F, window=win)
    results = []
    for it in items:
        q = np.asarray(it["point"])
        lab = it["label"]
        res = dict(it)
        if lab in ("+", "-"):
            piece = R.plus if lab == "+" else R.minus
            res["ok"] = (not piece.empty) and _dist_to_piece(q, piece.polygon) <= tol
        elif lab == "±":
            res["ok"] = _dist_to_piece(q, R.both.clip(win)) <= tol
        else:
            res["ok"] = _blank_near(q, F, tol)
        res["library"] = moment_label(q, F) if F.shape[1] else "±"
        results.append(res)
    features = []
    if required is None:
        pass
    elif isinstance(required, str):
        if required != "labels":
            raise ValueError(f"required must be None, 'labels' or a list of dicts, got {required!r}")
        # every kind of label the picture shows: '+' and '-' regions, the '±' set, unlabelled points
        shown = moment_label_regions(F, window=base)
        kinds = [s for s, piece in (("+", shown.plus), ("-", shown.minus)) if not piece.empty and piece.polygon.shape[0]]
        if shown.both.kind not in ("empty", "plane") and shown.both.clip(base).shape[0]:
            kinds.append("±")
        x0, x1, y0, y1 = base
        grid = [(x, y) for x in np.linspace(x0, x1, 41) for y in np.linspace(y0, y1, 41)]
        if any(moment_label(q, F) == "" for q in grid):  # unlabelled points fill open wedges or strips
            kinds.append("")
        for s in kinds:
            features.append({"feature": {"label": s}, "marked": any(r["ok"] and r["label"] == s for r in results)})
    else:
        for k, f in enumerate(_items(required, "required")):
            s = _LABEL_ALIASES.get(f.get("label"))
            if s is None:
                raise ValueError(f"required[{k}]['label'] must be '+', '-', '±' or '', got {f.get('label')!r}")
            features.append({"feature": {"label": s}, "marked": any(r["ok"] and r["label"] == s for r in results)})
    return _summary(results, features)
