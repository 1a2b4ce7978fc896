"""Scenes of Section 12.3 (manipulation) and its exercises: Figures 12.25 to 12.28 and 12.35 to 12.37."""

from __future__ import annotations

import numpy as np

from .._validate import as_scalar
from ..mechanics import pushed_box_input
from ._model import Body, Box, Circle, Contact, Finger, Polygon, Scene, disk_finger

__all__ = [
    "polygon_mass_properties",
    "assembly_input",
    "example_12_9",
    "meter_stick",
    "arch",
    "peg_in_hole",
    "rod_on_support",
    "pushed_box",
    "leaning_bodies",
    "table_on_four_feet",
]


def polygon_mass_properties(vertices, density: float = 1.0):
    """Mass, centre of mass and scalar inertia about the centre of mass of a uniform polygon.

    Parameters
    ----------
    vertices : array_like, shape (v, 2)
        The polygon's vertices, counterclockwise.
    density : float, optional
        Mass per unit area.

    Returns
    -------
    (mass, com, inertia) : float, tuple of 2 floats, float

    Examples
    --------
    >>> mass, com, inertia = polygon_mass_properties([(0, 0), (2, 0), (2, 1), (0, 1)])
    >>> mass, com, round(inertia, 12)          # 2 (2^2 + 1^2) / 12
    (2.0, (1.0, 0.5), 0.833333333333)
    """
    v = np.asarray(vertices, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3 or not np.all(np.isfinite(v)):
        raise ValueError(f"vertices must be at least three finite 2-D points, got shape {v.shape}")
    x, y = v[:, 0], v[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = cross.sum() / 2
    if area <= 0:
        raise ValueError("vertices must be counterclockwise and enclose a positive area")
    cx = ((x + xn) * cross).sum() / (6 * area)
    cy = ((y + yn) * cross).sum() / (6 * area)
    polar = ((x * x + x * xn + xn * xn + y * y + y * yn + yn * yn) * cross).sum() / 12  # about the origin
    mass = density * area
    inertia = density * (polar - area * (cx * cx + cy * cy))
    return float(mass), (float(cx) + 0.0, float(cy) + 0.0), float(inertia)


def assembly_input(scene: Scene):
    """The (bodies, contacts) of a scene in the form :func:`grasping.assembly.assembly_stands` takes.

    Parameters
    ----------
    scene : Scene
        A planar scene whose bodies have a mass and a centre of mass, and whose contacts
        name the two bodies they join (``body``, ``other``; 0 is the ground).

    Returns
    -------
    bodies : list of (mass, com)
        One entry per body, in scene order (bodies are numbered from 1).
    contacts : list of (body, other, point, normal, mu)
        One entry per contact; ``normal`` points into ``body``.

    Examples
    --------
    >>> from grasping.assembly import assembly_stands
    >>> bodies, contacts = assembly_input(arch())
    >>> len(bodies), len(contacts), bool(assembly_stands(bodies, contacts))
    (3, 8, True)
    """
    bodies = [(b.mass, b.com) for b in scene.bodies]
    contacts = [(c.body, c.other, c.point, c.normal, c.mu) for c in scene.contacts]
    return bodies, contacts


def example_12_9() -> Scene:
    """Figure 12.25 / Example 12.9: a block carried by two fingers, one with mu = 1, one frictionless.

    Returns
    -------
    Scene
        One body (mass 1, com at the origin), contacts 1 (lower, mu = 1) and 2 (upper,
        frictionless); ``extras['inertia']`` = 13/3 and ``extras['F']`` the book's F1, F2, F3.

    Examples
    --------
    >>> s = example_12_9()
    >>> s.bodies[0].com, round(s.extras["inertia"], 12)
    ((0.0, 0.0), 4.333333333333)
    """
    verts = ((-4, -1), (4, -1), (4, 0), (1, 0), (1, 2), (-1, 2), (-1, 0), (-4, 0))
    mass, com, inertia = polygon_mass_properties(verts, density=1 / 12)
    contacts = (
        Contact((-3.0, -1.0), (0.0, 1.0), mu=1.0, name="1"),
        Contact((1.0, 1.0), (-1.0, 0.0), mu=0.0, name="2"),
    )
    s = 1 / np.sqrt(2)
    return Scene(
        name="example_12_9",
        title="A block carried by two fingers",
        figure="Figure 12.25",
        geometry=(
            "The block is an inverted T: the slab [-4, 4] x [-1, 0] with the square [-1, 1] x [0, 2] on "
            "top, uniform, mass 1, so its centre of mass is the origin (as equation (12.33) needs) and "
            "its inertia about it is 13/3. The lower finger touches the bottom at (-3, -1), normal (0, 1), "
            "mu = 1; the upper finger presses on the right face of the square at (1, 1), normal (-1, 0), "
            "frictionless. Units: lengths in the book's grid units, g = 9.81."
        ),
        bodies=(Body(Polygon(verts), name="block", mass=mass, com=com),),
        fingers=(disk_finger((-3.0, -1.0), (0.0, 1.0), 0.25, "lower finger"),
                 disk_finger((1.0, 1.0), (-1.0, 0.0), 0.25, "upper finger")),
        contacts=contacts,
        extras={
            "inertia": inertia,
            "F": np.array([[-4 * s, -2 * s, 1.0], [-s, s, -1.0], [s, s, 0.0]]),  # the book's F1, F2, F3 as columns
        },
    )


def meter_stick(x_left: float = 10.0, x_right: float = 60.0, x_com: float = 50.0, mu: float = 0.5) -> Scene:
    """Figure 12.26 / Example 12.10: a meter stick balanced on two fingers (lengths in cm).

    Parameters
    ----------
    x_left, x_right, x_com : float, optional
        The fingers and the stick's centre of mass (book: 10, 60, 50 cm).
    mu : float, optional
        Friction coefficient drawn at both fingers.

    Returns
    -------
    Scene

    Examples
    --------
    >>> meter_stick().points.tolist()
    [[10.0, 0.0], [60.0, 0.0]]
    """
    x_left, x_right, x_com = (as_scalar(v, n) for v, n in ((x_left, "x_left"), (x_right, "x_right"), (x_com, "x_com")))
    mu = as_scalar(mu, "mu", minimum=0.0)
    length, thick = 100.0, 1.5
    x0 = x_com - length / 2
    stick = Polygon(((x0, 0.0), (x0 + length, 0.0), (x0 + length, thick), (x0, thick)))
    contacts = (
        Contact((x_left, 0.0), (0.0, 1.0), mu=mu, name="left"),
        Contact((x_right, 0.0), (0.0, 1.0), mu=mu, name="right"),
    )
    return Scene(
        name="meter_stick",
        title="The meter-stick trick",
        figure="Figure 12.26",
        geometry=(
            f"A uniform stick 100 cm long (drawn {thick} cm thick), its centre of mass at x = {x_com:g} cm, "
            f"lying on two fingertips at the same height: the left at x = {x_left:g} cm (fixed), the right at "
            f"x = {x_right:g} cm (moving left). Normals (0, 1), mu = {mu:g} at both."
        ),
        bodies=(Body(stick, name="meter stick", mass=0.15, com=(x_com, thick / 2)),),
        fingers=(
            Finger(Circle((x_left, -2.0), 2.0), name="left finger"),
            Finger(Circle((x_right, -2.0), 2.0), name="right finger", velocity=(0.0, -1.0, 0.0)),
        ),
        contacts=contacts,
    )


def arch(mu: float = 0.6) -> Scene:
    """Figure 12.27 / Example 12.11: an arch of three stones; contacts ordered as the book's 16 cone edges.

    Contacts 1-2: stone 1 on the ground; 3-4: stone 1 under the keystone 3 (normals into stone 1);
    5-6: stone 2 under the keystone (into stone 2); 7-8: stone 2 on the ground. Their two friction
    cone edges each are the book's k_1 ... k_16 in order.

    Parameters
    ----------
    mu : float, optional
        Friction coefficient at every contact (>= 0).

    Returns
    -------
    Scene
        Three bodies with masses and centres of mass; contacts carry ``body`` and ``other``.

    Examples
    --------
    >>> [c.other for c in arch().contacts]
    [0, 0, 3, 3, 3, 3, 0, 0]
    """
    mu = as_scalar(mu, "mu", minimum=0.0)
    left = ((-3.0, 0.0), (-2.0, 0.0), (-1.0, 2.0), (-1.5, 3.0), (-3.0, 3.0))
    right = ((2.0, 0.0), (3.0, 0.0), (3.0, 3.0), (1.5, 3.0), (1.0, 2.0))
    key = ((-1.0, 2.0), (1.0, 2.0), (1.5, 3.0), (-1.5, 3.0))
    bodies = []
    for verts, name in ((left, "stone 1"), (right, "stone 2"), (key, "stone 3 (keystone)")):
        mass, com, _ = polygon_mass_properties(verts)
        bodies.append(Body(Polygon(verts), name=name, mass=mass, com=com))
    s = 1 / np.sqrt(1.25)
    n13, n23 = (-s, -0.5 * s), (s, -0.5 * s)
    up = (0.0, 1.0)
    contacts = (
        Contact((-3.0, 0.0), up, mu, "1", body=1, other=0),
        Contact((-2.0, 0.0), up, mu, "2", body=1, other=0),
        Contact((-1.0, 2.0), n13, mu, "3", body=1, other=3),
        Contact((-1.5, 3.0), n13, mu, "4", body=1, other=3),
        Contact((1.0, 2.0), n23, mu, "5", body=2, other=3),
        Contact((1.5, 3.0), n23, mu, "6", body=2, other=3),
        Contact((2.0, 0.0), up, mu, "7", body=2, other=0),
        Contact((3.0, 0.0), up, mu, "8", body=2, other=0),
    )
    return Scene(
        name="arch",
        title="An arch of three stones",
        figure="Figure 12.27",
        geometry=(
            "Stone 1: the pentagon (-3, 0), (-2, 0), (-1, 2), (-1.5, 3), (-3, 3); stone 2 its mirror image; "
            "the keystone 3: the trapezoid (-1, 2), (1, 2), (1.5, 3), (-1.5, 3), wider at the top, resting "
            "on the slanted faces of stones 1 and 2. Uniform stones of unit density (mass = area). Each "
            "face contact is modelled by point contacts at its two ends: eight contacts, sixteen friction "
            f"cone edges, mu = {mu:g} everywhere."
        ),
        bodies=tuple(bodies),
        contacts=contacts,
    )


def peg_in_hole(mu: float = 0.5) -> Scene:
    """Figure 12.28 / Example 12.12: a tilted peg in two-point contact with a hole.

    ``extras`` holds ``F_jam`` (a push the contacts can balance) and ``F_insert`` (one they cannot).

    Parameters
    ----------
    mu : float, optional
        Friction coefficient at both contacts (>= 0).

    Returns
    -------
    Scene

    Examples
    --------
    >>> peg_in_hole().normals.tolist()
    [[0.96, 0.28], [-1.0, 0.0]]
    """
    mu = as_scalar(mu, "mu", minimum=0.0)
    c, s = 0.96, 0.28  # the peg's axis is (-s, c): tilted 16.26 degrees to the left
    width, length = 1.0, 3.0
    br = np.array([4 / 3, -1.0])
    bl = br - width * np.array([c, s])
    axis = np.array([-s, c])
    tl, tr = bl + length * axis, br + length * axis
    peg = tuple((float(p[0]), float(p[1])) for p in (bl, br, tr, tl))
    mass, com, _ = polygon_mass_properties(peg)
    wall_l = Polygon(((-2.0, -3.0), (0.0, -3.0), (0.0, 0.0), (-2.0, 0.0)))
    wall_r = Polygon(((4 / 3, -3.0), (10 / 3, -3.0), (10 / 3, 0.0), (4 / 3, 0.0)))
    floor = Polygon(((-2.0, -3.5), (10 / 3, -3.5), (10 / 3, -3.0), (-2.0, -3.0)))
    contacts = (
        Contact((0.0, 0.0), (c, s), mu, "1"),
        Contact((4 / 3, -1.0), (-1.0, 0.0), mu, "2"),
    )
    return Scene(
        name="peg_in_hole",
        title="A peg in two-point contact with a hole",
        figure="Figure 12.28",
        geometry=(
            "The hole is 4/3 wide, between the walls x = 0 and x = 4/3, its mouth at y = 0. The peg, 1 wide "
            "and 3 long, is tilted so its axis is (-0.28, 0.96): its left side rests on the hole's corner "
            "(0, 0) (normal (0.96, 0.28) into the peg) and its lower right corner touches the right wall at "
            f"(4/3, -1) (normal (-1, 0)). mu = {mu:g}. F_insert pushes straight down through the peg's "
            "centre; F_jam pushes straight down at its upper left corner. Gravity is left out."
        ),
        bodies=(Body(Polygon(peg), name="peg", mass=mass, com=com),),
        fingers=(Finger(wall_l, "hole, left"), Finger(wall_r, "hole, right"), Finger(floor, "hole, bottom")),
        contacts=contacts,
        extras={
            "F_insert": np.array([-com[0], 0.0, -1.0]),
            "F_jam": np.array([-tl[0], 0.0, -1.0]) + 0.0,
            "insert_point": com,
            "jam_point": (float(tl[0]), float(tl[1])),
        },
    )


def rod_on_support(support_x: float = 1.0, mu: float = 0.5, half_length: float = 2.0) -> Scene:
    """Figure 12.35 / Exercise 12.22: a zero-thickness rod resting on one frictional support.

    Parameters
    ----------
    support_x : float, optional
        Where the support touches the rod (the com is at 0).
    mu : float, optional
        The support's friction coefficient.
    half_length : float, optional
        Half the rod's length (> |support_x|).

    Returns
    -------
    Scene

    Examples
    --------
    >>> rod_on_support().extras["support_x"]
    1.0
    """
    support_x = as_scalar(support_x, "support_x")
    mu = as_scalar(mu, "mu", minimum=0.0)
    half_length = as_scalar(half_length, "half_length", positive=True)
    if abs(support_x) >= half_length:
        raise ValueError(f"support_x must lie on the rod (|support_x| < {half_length:g}), got {support_x:g}")
    thick = 0.03
    rod = Polygon(((-half_length, 0.0), (half_length, 0.0), (half_length, thick), (-half_length, thick)))
    return Scene(
        name="rod_on_support",
        title="A thin rod on a single frictional support",
        figure="Figure 12.35",
        geometry=(
            f"The rod lies on the x-axis from -{half_length:g} to {half_length:g} with its centre of mass at "
            f"the origin, mass 1; it has no thickness (drawn {thick} thick). The stationary support touches it "
            f"from below at ({support_x:g}, 0), normal (0, 1), mu = {mu:g}."
        ),
        bodies=(Body(rod, name="rod", mass=1.0, com=(0.0, 0.0)),),
        fingers=(disk_finger((support_x, 0.0), (0.0, 1.0), 0.15, "support"),),
        contacts=(Contact((support_x, 0.0), (0.0, 1.0), mu, "support"),),
        extras={"support_x": support_x, "mu": mu, "com_x": 0.0, "half_length": half_length},
    )


def pushed_box(width: float = 1.0, height: float = 1.0, push_height: float = 0.8, mu: float = 0.3) -> Scene:
    """Figure 12.36 / Exercise 12.23: a frictionless finger pushes a box to the right over a table.

    Parameters
    ----------
    width, height : float, optional
        Box size.
    push_height : float, optional
        Height of the finger contact (0 < push_height <= height).
    mu : float, optional
        Table friction.

    Returns
    -------
    Scene
        Contacts: the finger, the left corner, the right corner (the order of
        :func:`grasping.mechanics.pushed_box_outcomes`).

    Examples
    --------
    >>> [c.name for c in pushed_box().contacts]
    ['finger', 'left corner', 'right corner']
    """
    width, height, push_height, mu = pushed_box_input(width, height, push_height, mu)
    box = Polygon(((0.0, 0.0), (width, 0.0), (width, height), (0.0, height)))
    table = Polygon(((-0.6, -0.2), (width + 0.6, -0.2), (width + 0.6, 0.0), (-0.6, 0.0)))
    return Scene(
        name="pushed_box",
        title="A finger pushes a box over a table",
        figure="Figure 12.36",
        geometry=(
            f"The box [0, {width:g}] x [0, {height:g}], uniform, mass 1, on a table with friction mu = {mu:g} "
            f"at its two lower corners (normals (0, 1)). A frictionless finger touches its left side at height "
            f"{push_height:g} and moves right."
        ),
        bodies=(Body(box, name="box", mass=1.0, com=(width / 2, height / 2)),),
        fingers=(
            Finger(table, "table"),
            Finger(disk_finger((0.0, push_height), (1.0, 0.0), 0.1).shape, "finger", velocity=(0.0, 1.0, 0.0)),
        ),
        contacts=(
            Contact((0.0, push_height), (1.0, 0.0), 0.0, "finger"),
            Contact((0.0, 0.0), (0.0, 1.0), mu, "left corner"),
            Contact((width, 0.0), (0.0, 1.0), mu, "right corner"),
        ),
        extras={"width": width, "height": height, "push_height": push_height, "mu": mu},
    )


def leaning_bodies(x_lean: float = 1.0, y_lean: float = 2.0, x_right: float = 2.5, height: float = 2.5,
                   m1: float = 1.0, m2: float = 4.0, mu: float = 0.5) -> Scene:
    """Figure 12.37 / Exercise 12.24: a plank (body 1) leaning on a box (body 2), both on the ground.

    Contacts, as the exercise lists them: (0, 0) plank on the ground; (x_L, y) plank against the
    box's left face (normal (-1, 0) into the plank); (x_L, 0) and (x_R, 0) box on the ground.

    Parameters
    ----------
    x_lean, y_lean : float, optional
        The plank's top end (x_L, y) (both > 0).
    x_right, height : float, optional
        The box's right side x_R (> x_L) and height (>= y).
    m1, m2 : float, optional
        Masses of the plank and the box (> 0).
    mu : float, optional
        Friction at all four contacts.

    Returns
    -------
    Scene

    Examples
    --------
    >>> [(c.body, c.other) for c in leaning_bodies().contacts]
    [(1, 0), (1, 2), (2, 0), (2, 0)]
    """
    x_lean = as_scalar(x_lean, "x_lean", positive=True)
    y_lean = as_scalar(y_lean, "y_lean", positive=True)
    x_right = as_scalar(x_right, "x_right")
    height = as_scalar(height, "height")
    if x_right <= x_lean or height < y_lean:
        raise ValueError(
            f"the box must lie right of x_lean and reach y_lean: got x_right={x_right:g}, height={height:g}"
        )
    m1 = as_scalar(m1, "m1", positive=True)
    m2 = as_scalar(m2, "m2", positive=True)
    mu = as_scalar(mu, "mu", minimum=0.0)
    u = np.array([x_lean, y_lean]) / np.hypot(x_lean, y_lean)
    side = 0.06 * np.array([-u[1], u[0]])
    plank = tuple(tuple(p) for p in (np.zeros(2), np.array([x_lean, y_lean]), np.array([x_lean, y_lean]) + side, side))
    box = Polygon(((x_lean, 0.0), (x_right, 0.0), (x_right, height), (x_lean, height)))
    up = (0.0, 1.0)
    return Scene(
        name="leaning_bodies",
        title="One body leaning on another",
        figure="Figure 12.37",
        geometry=(
            f"Body 1 is a uniform plank from (0, 0) to (x_L, y) = ({x_lean:g}, {y_lean:g}) (zero thickness, drawn "
            f"thin), mass {m1:g}, centre of mass at its middle. Body 2 is the uniform box [{x_lean:g}, {x_right:g}] "
            f"x [0, {height:g}], mass {m2:g}. The plank's top end touches the box's left face. mu = {mu:g} at all "
            "four contacts."
        ),
        bodies=(
            Body(Polygon(plank), name="body 1", mass=m1, com=(x_lean / 2, y_lean / 2)),
            Body(box, name="body 2", mass=m2, com=((x_lean + x_right) / 2, height / 2)),
        ),
        contacts=(
            Contact((0.0, 0.0), up, mu, "1", body=1, other=0),
            Contact((x_lean, y_lean), (-1.0, 0.0), mu, "2", body=1, other=2),
            Contact((x_lean, 0.0), up, mu, "3", body=2, other=0),
            Contact((x_right, 0.0), up, mu, "4", body=2, other=0),
        ),
    )


# --- Exercise 12.21 ----------------------------------------------------------------------------

def table_on_four_feet(mu: float = 0.4, mass: float = 20.0, com=(0.1, -0.05, 0.75)) -> Scene:
    """Exercise 12.21 (no figure in the book): a table standing on four feet with friction.

    Our geometry: a 1.3 x 0.9 table top (0.05 thick, its upper face 0.75 above the floor
    z = 0) on four legs whose feet
    touch the floor at (+-0.6, +-0.4, 0); each foot is a point contact with normal +z (into the
    table) and friction coefficient ``mu``. The table is one body, drawn as five boxes (top
    and legs), with its mass and centre of mass.

    Parameters
    ----------
    mu : float, optional
        Friction coefficient at every foot (>= 0).
    mass : float, optional
        The table's mass (> 0).
    com : array_like, shape (3,), optional
        Its centre of mass.

    Returns
    -------
    Scene
        Spatial; one body (a tuple of :class:`Box`), four contacts named 1 to 4.

    Raises
    ------
    ValueError
        If ``mu`` is negative, ``mass`` not positive or ``com`` not a finite 3-vector.

    Examples
    --------
    >>> s = table_on_four_feet()
    >>> s.points.tolist()[0], s.bodies[0].mass, len(s.bodies[0].shape)
    ([0.6, 0.4, 0.0], 20.0, 5)
    """
    from .._validate import as_vector

    mu = as_scalar(mu, "mu", minimum=0.0)
    mass = as_scalar(mass, "mass", positive=True)
    com = tuple(float(v) for v in as_vector(com, "com", sizes=(3,)))
    feet = [(0.6, 0.4, 0.0), (-0.6, 0.4, 0.0), (-0.6, -0.4, 0.0), (0.6, -0.4, 0.0)]
    top = Box((0.0, 0.0, 0.725), (1.3, 0.9, 0.05))
    legs = tuple(Box((x, y, 0.35), (0.05, 0.05, 0.7)) for x, y, _ in feet)
    return Scene(
        name="table_on_four_feet",
        title="A table on four feet",
        figure="Exercise 12.21",
        geometry=(
            "Spatial. A 1.3 x 0.9 table top (0.05 thick, its upper face at height 0.75) on four legs; "
            "the feet touch the floor z = 0 at "
            + ", ".join(str(f) for f in feet)
            + f", each a point contact with normal (0, 0, 1) into the table and mu = {mu:g}. "
            f"Mass {mass:g}, centre of mass {com}; gravity acts along -z."
        ),
        bodies=(Body((top,) + legs, name="table", mass=mass, com=com),),
        contacts=tuple(Contact(f, (0.0, 0.0, 1.0), mu=mu, name=str(i + 1)) for i, f in enumerate(feet)),
    )
