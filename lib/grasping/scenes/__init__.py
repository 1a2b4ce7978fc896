"""Scenes: the concrete geometry behind the chapter's figures, chosen by us to match each caption.

Every scene function returns a plain-data :class:`Scene` whose ``geometry`` text states the
dimensions we chose; ``figure`` names the figure it stands for.
"""

from ._model import Body, Box, Circle, Contact, Finger, Polygon, Scene, disk_finger, triangle_finger
from .contacts import cone_plane_cases, contact_types, spatial_friction_cone, three_contact_spatial_grasp, two_friction_cones
from .form_closure import cube_seven_fingers, disk_with_fingers, example_12_7, pinwheel_square, three_finger_triangle
from .graphical import (
    example_12_5,
    figure_12_7,
    figure_12_9,
    figure_12_10,
    figure_12_11,
    figure_12_13,
    figure_12_20,
    figure_12_21,
)
from .grasps import (
    disk_three_contacts,
    first_order_grasps,
    grasp_abc,
    l_shape_two_contacts,
    square_five_contacts,
    square_three_contacts,
    triangle_five_fingers,
    triangle_two_fingers,
    two_form_closure_grasps,
    wrench_polygons,
)
from .kinematics import example_12_2, example_12_3, example_12_4
from .manipulation import (
    arch,
    assembly_input,
    example_12_9,
    leaning_bodies,
    meter_stick,
    peg_in_hole,
    polygon_mass_properties,
    pushed_box,
    rod_on_support,
    table_on_four_feet,
)

__all__ = [
    "Body", "Box", "Circle", "Contact", "Finger", "Polygon", "Scene", "disk_finger", "triangle_finger",
    # 12.1: kinematics, graphical methods, form closure
    "example_12_2", "example_12_3", "example_12_4", "contact_types", "figure_12_7", "figure_12_9", "figure_12_10",
    "figure_12_11", "example_12_5", "figure_12_13", "first_order_grasps", "example_12_7", "two_form_closure_grasps",
    "wrench_polygons", "pinwheel_square", "three_finger_triangle", "disk_with_fingers", "cube_seven_fingers",
    # 12.2: friction, wrench graphics, force closure
    "spatial_friction_cone", "two_friction_cones", "figure_12_20", "figure_12_21", "triangle_two_fingers",
    "three_contact_spatial_grasp", "cone_plane_cases",
    # 12.3: manipulation
    "example_12_9", "meter_stick", "arch", "peg_in_hole", "assembly_input", "polygon_mass_properties",
    # exercises
    "triangle_five_fingers", "square_five_contacts", "disk_three_contacts", "l_shape_two_contacts",
    "square_three_contacts", "grasp_abc", "rod_on_support", "pushed_box", "leaning_bodies",
    "table_on_four_feet",
]
