"""Plotting: matplotlib drawings of scenes and of the chapter's graphical constructions.

Every function takes ``ax=None`` (a new figure when omitted) and returns the list of artists it
made; none keeps state.
"""

from .cor import draw_cor, draw_cor_region, draw_region, draw_ring, draw_sign_regions, ring_geometry
from .friction import draw_friction_cone_3d, draw_friction_cones
from .mechanics import draw_assembly, plot_meter_stick
from .scene import draw_scene
from .scene3d import draw_scene_3d
from .twists import draw_contact_twist_space, draw_twist_cone, draw_twist_polygon, draw_twist_rays
from .wrenches import draw_force_lines, draw_moment_labels, draw_wrench, draw_wrench_cone, draw_wrench_set, wrench_cone_faces

__all__ = [
    "draw_scene", "draw_scene_3d",
    "draw_twist_cone", "draw_twist_polygon", "draw_contact_twist_space", "draw_twist_rays",
    "draw_cor", "draw_cor_region", "draw_region", "draw_ring", "draw_sign_regions", "ring_geometry",
    "draw_wrench", "draw_force_lines", "draw_moment_labels", "draw_wrench_cone", "wrench_cone_faces", "draw_wrench_set",
    "draw_friction_cones", "draw_friction_cone_3d",
    "plot_meter_stick", "draw_assembly",
]
