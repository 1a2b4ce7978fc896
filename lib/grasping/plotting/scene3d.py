"""Drawing a spatial scene: its box bodies, a planar section, contact points, inward normals and cones."""

from __future__ import annotations

import itertools

import numpy as np

from .._validate import as_scalar, choice
from ..scenes import Box, Scene
from ._common import BODY, BODY_EDGE, NORMAL
from .friction import draw_friction_cone_3d

__all__ = ["draw_scene_3d"]

SECTION = "#aab7b8"


def _box_faces(box: Box) -> list[np.ndarray]:
    c, h = np.asarray(box.center, dtype=float), 0.5 * np.asarray(box.size, dtype=float)
    corners = {s: c + h * np.array(s) for s in itertools.product((-1, 1), repeat=3)}
    faces = []
    for axis in range(3):
        for side in (-1, 1):
            face = []
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                s = [0, 0, 0]
                s[axis], s[(axis + 1) % 3], s[(axis + 2) % 3] = side, a, b
                face.append(corners[tuple(s)])
            faces.append(np.array(face))
    return faces


def draw_scene_3d(scene: Scene, ax=None, *, normal_length: float = 0.6, labels: bool = True,
                  cones: str | None = None, cone_height: float = 0.5, section: bool = True):
    """Draw a spatial scene on 3-D axes and return the artists made.

    Bodies made of boxes are drawn translucent, with a dot at the centre of mass and, when
    the body has a mass, an arrow down for its weight; each contact as a point with an arrow of length
    ``normal_length`` that ends at the point, along the inward normal (the direction a finger
    pushes); a planar section of the body given in ``extras['section']`` (coordinates in the
    plane z = 0, as Figure 12.23's plane S) as a translucent polygon. Frictional contacts can
    show their friction cones (:func:`draw_friction_cone_3d`).

    Parameters
    ----------
    scene : grasping.scenes.Scene
        A spatial scene (3-vector contact points and normals).
    ax : matplotlib 3-D Axes, optional
        Where to draw; a new figure with 3-D axes when omitted.
    normal_length : float, optional
        Length of the drawn normals (> 0).
    labels : bool, optional
        Write each contact's name beside it.
    cones : {None, 'cone', 'inscribed', 'circumscribed'}, optional
        Draw no friction cones, the circular cones, or the cones with that four-sided pyramid,
        at every contact with mu > 0.
    cone_height : float, optional
        Extent of each cone along its normal (> 0).
    section : bool, optional
        Draw ``extras['section']`` when the scene has one.

    Returns
    -------
    list of matplotlib artists
        With gids ``'body-i'``, ``'com-i'`` and ``'weight-i'`` (bodies numbered from 1),
        ``'section'``, and per contact k
        (from 0) ``'normal-k'``, ``'point-k'`` and ``'label-k'``, then the cones' artists.

    Raises
    ------
    ValueError
        If ``scene`` is not a spatial Scene, a body is not a :class:`grasping.scenes.Box` or a
        tuple of them,
        ``ax`` is not 3-D, a length is not positive or ``cones`` is unknown.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping import scenes
    >>> artists = draw_scene_3d(scenes.cube_seven_fingers())
    >>> [a.get_gid() for a in artists][:4]
    ['body-1', 'normal-0', 'point-0', 'label-0']
    """
    if not isinstance(scene, Scene):
        raise ValueError(f"scene must be a grasping.scenes.Scene, got {type(scene).__name__}")
    if not scene.contacts or any(len(c.point) != 3 for c in scene.contacts):
        raise ValueError(f"scene {scene.name!r} is not spatial; draw_scene_3d draws scenes with 3-vector "
                         "contacts (draw planar scenes with draw_scene)")
    for i, body in enumerate(scene.bodies):
        parts = body.shape if isinstance(body.shape, tuple) else (body.shape,)
        if not parts or not all(isinstance(part, Box) for part in parts):
            raise ValueError(f"scene {scene.name!r}: body {i + 1} is a {type(body.shape).__name__}; "
                             "draw_scene_3d draws bodies made of scenes.Box")
    normal_length = as_scalar(normal_length, "normal_length", positive=True)
    cone_height = as_scalar(cone_height, "cone_height", positive=True)
    choice(cones, "cones", (None, "cone", "inscribed", "circumscribed"))
    if ax is None:
        import matplotlib.pyplot as plt

        ax = plt.figure(figsize=(5.5, 5)).add_subplot(projection="3d")
    elif getattr(ax, "name", "") != "3d":
        raise ValueError("ax must be a 3-D Axes (projection='3d')")
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    artists = []
    extent = [scene.points]
    for i, body in enumerate(scene.bodies):
        parts = body.shape if isinstance(body.shape, tuple) else (body.shape,)
        faces = [face for part in parts for face in _box_faces(part)]
        art = ax.add_collection3d(Poly3DCollection(faces, facecolor=BODY, edgecolor=BODY_EDGE, alpha=0.15, lw=0.8))
        art = art or ax.collections[-1]
        art.set_gid(f"body-{i + 1}")
        artists.append(art)
        extent.append(np.vstack(faces))
        if body.com is not None and len(body.com) == 3:
            com = np.asarray(body.com, dtype=float)
            dot = ax.scatter(*com, color="#1e8449", s=30, depthshade=False)
            dot.set_gid(f"com-{i + 1}")
            artists.append(dot)
            if body.mass is not None:  # its weight, along -z
                arrow = ax.quiver(*com, 0.0, 0.0, -normal_length, color="#1e8449", lw=1.8, arrow_length_ratio=0.25)
                arrow.set_gid(f"weight-{i + 1}")
                artists.append(arrow)
    if section and "section" in scene.extras:
        ring = np.asarray(scene.extras["section"], dtype=float)
        ring = np.column_stack([ring, np.zeros(len(ring))])
        art = ax.add_collection3d(Poly3DCollection([ring], facecolor=SECTION, edgecolor="#566573", alpha=0.3))
        art = art or ax.collections[-1]
        art.set_gid("section")
        artists.append(art)
        extent.append(ring)
    for k, c in enumerate(scene.contacts):
        p = np.asarray(c.point, dtype=float)
        n = np.asarray(c.normal, dtype=float)
        n = n / np.linalg.norm(n)
        tail = p - normal_length * n
        arrow = ax.quiver(*tail, *(normal_length * n), color=NORMAL, lw=1.8, arrow_length_ratio=0.25)
        arrow.set_gid(f"normal-{k}")
        dot = ax.scatter(*p, color="black", s=12, depthshade=False)
        dot.set_gid(f"point-{k}")
        artists += [arrow, dot]
        extent.append(tail[None, :])
        if labels and c.name:
            text = ax.text(*(p - 1.15 * normal_length * n), c.name, fontsize=10, ha="center", va="center")
            text.set_gid(f"label-{k}")
            artists.append(text)
    if cones is not None:
        for c in scene.contacts:
            if c.mu > 0:
                artists += draw_friction_cone_3d(c.normal, c.mu, ax, point=c.point, height=cone_height,
                                                 pyramid=None if cones == "cone" else cones)
                n = np.asarray(c.normal, dtype=float) / np.linalg.norm(c.normal)
                rim = np.asarray(c.point, dtype=float) + cone_height * n  # and a ball round its rim
                r = c.mu * cone_height * (np.sqrt(2.0) if cones == "circumscribed" else 1.0)
                extent.append(np.vstack([rim - r, rim + r]))
    pts = np.vstack(extent)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.08 * max(float(np.max(hi - lo)), 1e-9)
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_zlim(lo[2] - pad, hi[2] + pad)
    ax.set_box_aspect(tuple(np.maximum(hi - lo + 2 * pad, 0.25 * float(np.max(hi - lo + 2 * pad)))))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    return artists
