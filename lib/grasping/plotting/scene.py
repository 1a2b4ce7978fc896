"""Drawing a scene: its bodies, fingers, contact points and inward normals."""

from __future__ import annotations

import numpy as np

from .._validate import as_scalar
from ..scenes import Scene
from ._common import BODY, BODY_EDGE, FINGER, NORMAL, axes, shape_patch

__all__ = ["draw_scene"]


def draw_scene(scene: Scene, ax=None, *, normal_length: float = 0.5, labels: bool = True,
               weight: float | None = None):
    """Draw a planar scene and return the artists made.

    Parameters
    ----------
    scene : grasping.scenes.Scene
    ax : matplotlib Axes, optional
        Where to draw; a new figure when omitted.
    normal_length : float, optional
        Length of the drawn inward normals.
    labels : bool, optional
        Write each contact's name beside it.
    weight : float, optional
        Draw, for every body with a mass and a centre of mass, a ring at the centre of mass and
        its weight as an arrow of this length pointing down (labelled "m g"); default none.

    Returns
    -------
    list of matplotlib artists
        Weights have the gid ``'weight-i'`` (bodies numbered from 1).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from grasping import scenes
    >>> [a.get_gid() for a in draw_scene(scenes.pushed_box(), weight=0.4) if a.get_gid()]
    ['weight-1']
    """
    if not isinstance(scene, Scene):
        raise ValueError(f"scene must be a grasping.scenes.Scene, got {type(scene).__name__}")
    if any(len(c.point) != 2 for c in scene.contacts):
        raise ValueError(f"scene {scene.name!r} is spatial; draw_scene draws planar scenes only "
                         "(draw a planar view of it, or its friction cones with draw_friction_cone_3d)")
    if weight is not None:
        weight = as_scalar(weight, "weight", positive=True)
    ax = axes(ax)
    artists = []
    for body in scene.bodies:
        artists.append(ax.add_patch(shape_patch(body.shape, facecolor=BODY, edgecolor=BODY_EDGE, lw=1.5, zorder=1)))
    for i, body in enumerate(scene.bodies):
        if weight is None or body.mass is None or body.com is None:
            continue
        com = np.asarray(body.com, dtype=float)[:2]
        arrow = ax.annotate("", xy=com - [0.0, weight], xytext=com,
                            arrowprops=dict(arrowstyle="-|>", color="black", lw=1.5), zorder=5)
        arrow.set_gid(f"weight-{i + 1}")
        artists.append(arrow)
        artists.append(ax.plot(*com, "o", color="black", mfc="white", ms=7, zorder=6)[0])
        artists.append(ax.text(com[0] + 0.1 * weight, com[1] - 0.6 * weight, "m g", fontsize=9, zorder=6))
    for finger in scene.fingers:
        artists.append(ax.add_patch(shape_patch(finger.shape, facecolor=FINGER, edgecolor="black", lw=1, zorder=3)))
    for c in scene.contacts:
        p = np.asarray(c.point, dtype=float)[:2]
        n = np.asarray(c.normal, dtype=float)[:2]
        n = n / np.linalg.norm(n)
        artists.append(
            ax.annotate(
                "", xy=p + normal_length * n, xytext=p,
                arrowprops=dict(arrowstyle="-|>", color=NORMAL, lw=1.5), zorder=4,
            )
        )
        artists.append(ax.plot(*p, "o", color="black", ms=3, zorder=5)[0])
        if labels and c.name:
            off = -0.25 * normal_length * n + 0.12 * np.array([-n[1], n[0]])
            artists.append(ax.text(*(p + off), c.name, fontsize=9, ha="center", va="center", zorder=6))
    ax.autoscale_view()
    ax.margins(0.08)
    return artists
