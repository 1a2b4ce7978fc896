"""Manipulation of one planar body (Section 12.3): the book's Examples 12.9 and 12.12, Exercises 12.22 and 12.23,
an ambiguous and an inconsistent problem, and the case analysis checked against independent solvers."""

import itertools

import numpy as np
import pytest
from scipy.optimize import nnls

from grasping.contact import contact_wrench
from grasping.friction import friction_cone_wrenches, label_wrench_cone
from grasping.labels import contact_label
from grasping.mechanics import (
    MotionContact,
    balancing_weights,
    dynamic_grasp_range,
    dynamic_mode_solutions,
    gravity_wrench,
    peg_outcome,
    peg_wedged,
    pushed_box_outcomes,
    quasistatic_mode_solutions,
    rod_balancing_places,
    rod_contact_forces,
    spatial_inertia,
)
from grasping.scenes import manipulation as scenes

G = 9.81
S2 = np.sqrt(2.0)


# --- Example 12.9: a block carried by two fingers -----------------------------------------------

def ex9(a_x=0.0):
    """The scene's contacts with both fingers accelerating along x at a_x."""
    scene = scenes.example_12_9()
    contacts = [MotionContact(c.point, c.normal, c.mu, accel=(0.0, a_x, 0.0)) for c in scene.contacts]
    body = dict(mass=scene.bodies[0].mass, inertia=scene.extras["inertia"], com=scene.bodies[0].com, g=G)
    return contacts, body


def book_k(a_x, m=1.0):
    """The book's closed-form weights for the RR mode of Example 12.9."""
    return np.array([-(a_x + G) * m / (2 * S2), (a_x + 5 * G) * m / (2 * S2), -(a_x - 3 * G) * m / 2])


def test_example_12_9_scene_gives_the_books_wrenches_and_body():
    scene = scenes.example_12_9()
    F, owner = friction_cone_wrenches(scene.points, scene.normals, scene.mu)
    book = np.array([[-4, -1, 1], [-2, 1, 1], [S2, -S2, 0]]).T / S2    # F1, F2, F3 of the book
    assert np.allclose(F, book) and np.allclose(scene.extras["F"], book)
    assert owner.tolist() == [0, 0, 1]
    # com at the origin (as (12.33) needs) and inertia 13/3 by parallel axes: slab 8 x 1 (area 8, centroid
    # y = -1/2) plus square 2 x 2 (area 4, centroid y = 1), mass 1 spread over area 12.
    assert scene.bodies[0].mass == pytest.approx(1.0) and np.allclose(scene.bodies[0].com, 0.0, atol=1e-12)
    slab = 8 * (64 + 1) / 12 + 8 * 0.25
    square = 4 * (4 + 4) / 12 + 4 * 1.0
    assert scene.extras["inertia"] == pytest.approx((slab + square) / 12)


def test_example_12_9_stationary_fingers_cannot_hold_the_block():
    contacts, body = ex9(0.0)
    assert dynamic_mode_solutions(contacts, modes="RR", **body) == []
    # the book's reason: (0, 0, m g) is not in pos(F1, F2, F3)
    F, _ = friction_cone_wrenches(scenes.example_12_9().points, scenes.example_12_9().normals, [1, 0])
    assert balancing_weights(F, [0, 0, -G]) is None
    assert nnls(F, np.array([0, 0, G]))[1] > 1e-3


def test_example_12_9_at_rest_the_block_slips_on_both_fingers():
    """Hand solution of mode SlSl at rest. Sl below: force along F2 = (-2, 1, 1)/sqrt2 with weight k2, and the
    lower point (-3, -1) keeps a_y - 3 alpha = 0; the frictionless upper finger pushes with k3 (1, -1, 0) and
    (1, 1) keeps a_x - alpha = 0. With G = diag(13/3, 1, 1) and u = k2/sqrt2: 13/3 alpha = -2u + k3,
    a_x = u - k3, a_y = u - g. Hence alpha = -3g/25, a = (-3g/25, -9g/25), k2 = 16 sqrt2 g/25, k3 = 19g/25;
    the lower slip t.a = -2 alpha > 0 and the upper one -4 alpha > 0 are both to the left."""
    contacts, body = ex9(0.0)
    sols = dynamic_mode_solutions(contacts, **body)
    assert [s.mode for s in sols] == ["SlSl"]
    s = sols[0]
    assert np.allclose(s.acceleration, [-3 * G / 25, -3 * G / 25, -9 * G / 25])
    assert np.allclose(s.k, [16 * S2 * G / 25, 19 * G / 25])


def test_example_12_9_fingers_accelerating_left_at_2g_give_the_books_weights():
    contacts, body = ex9(-2 * G)
    sols = dynamic_mode_solutions(contacts, **body)
    assert [s.mode for s in sols] == ["RR"]                   # the dynamic grasp is the only solution
    assert np.allclose(sols[0].k, book_k(-2 * G))              # (g, 3g, 5g sqrt2) / (2 sqrt2)
    assert np.allclose(sols[0].acceleration, [0, -2 * G, 0])   # the block moves with the fingers
    assert np.allclose(sols[0].wrench, [0, -2 * G, G])         # the book's total wrench (0, -2mg, mg)


def test_example_12_9_dynamic_grasp_range_is_minus_5g_to_minus_g():
    scene = scenes.example_12_9()
    lo, hi = dynamic_grasp_range(scene.points, scene.normals, scene.mu, mass=1, inertia=13 / 3, com=(0, 0), g=G)
    assert lo == pytest.approx(-5 * G) and hi == pytest.approx(-G)
    # the closed-form weights vanish exactly at the ends and are nonnegative in between
    assert book_k(lo)[1] == pytest.approx(0, abs=1e-9) and book_k(hi)[0] == pytest.approx(0, abs=1e-9)
    assert np.all(book_k(-3 * G) > 0)
    # a heavier block: the range does not depend on the mass
    lo2, hi2 = dynamic_grasp_range(scene.points, scene.normals, scene.mu, mass=7, inertia=91 / 3, com=(0, 0), g=G)
    assert (lo2, hi2) == pytest.approx((lo, hi))


@pytest.mark.parametrize("a_x", np.linspace(-6.5, 0.5, 15) * G)
def test_example_12_9_mode_enumeration_agrees_with_the_closed_form_weights(a_x):
    contacts, body = ex9(a_x)
    rr = dynamic_mode_solutions(contacts, modes="RR", **body)
    k = book_k(a_x)
    assert bool(rr) == bool(np.all(k >= -1e-12))
    if rr:
        assert np.allclose(rr[0].k, k)


def square_mode_solution(labels, contacts, body, a_f):
    """An independent solver for one mode: equations, then sign checks (no linear programming).

    Each label gives as many kinematic equations as wrench generators, save R at a frictionless contact
    (two equations, one generator), so the system for (Vdot, k) is square or overdetermined: solve it by least
    squares, accept it if it is exact, and test the inequalities k >= 0, slip and separation > 0.
    """
    Gm = spatial_inertia(body["mass"], body["inertia"], body["com"])
    F_ext = gravity_wrench(body["mass"], body["com"], body["g"])
    gens = [label_wrench_cone(lab, c.point, c.normal, c.mu) for lab, c in zip(labels, contacts)]
    W = np.hstack(gens)
    e = W.shape[1]
    rows, rhs, checks = [np.hstack([Gm, -W])], [F_ext], []
    for lab, c in zip(labels, contacts):
        p, n = np.array(c.point), np.array(c.normal)
        J = np.array([[-p[1], 1, 0], [p[0], 0, 1]], dtype=float)
        ref = J @ a_f
        Jf = np.hstack([J, np.zeros((2, e))])
        t = np.array([-n[1], n[0]])
        if lab == "R":
            rows.append(Jf)
            rhs.append(ref)
        elif lab in ("Sl", "Sr"):
            rows.append((n @ Jf)[None])
            rhs.append([n @ ref])
            checks.append(((t if lab == "Sl" else -t) @ Jf, (t if lab == "Sl" else -t) @ ref))
        else:
            checks.append((n @ Jf, n @ ref))
    A, b = np.vstack(rows), np.concatenate([np.atleast_1d(r) for r in rhs])
    assert np.linalg.matrix_rank(A) == A.shape[1]     # the mode's solution, if any, is unique
    x = np.linalg.lstsq(A, b, rcond=None)[0]
    if np.abs(A @ x - b).max() > 1e-8:
        return None
    if np.any(x[3:] < -1e-9) or any(row @ x - r <= 1e-9 for row, r in checks):
        return None
    return x


@pytest.mark.parametrize("a_x", [0.0, -0.5 * G, -2 * G, -4.9 * G, -6 * G, 1.5 * G])
def test_example_12_9_every_mode_agrees_with_an_independent_square_solver(a_x):
    contacts, body = ex9(a_x)
    found = {s.mode: s for s in dynamic_mode_solutions(contacts, **body)}
    brute = {}
    for labels in itertools.product(("R", "Sl", "Sr", "B"), repeat=2):
        x = square_mode_solution(labels, contacts, body, np.array([0.0, a_x, 0.0]))
        if x is not None:
            brute["".join(labels)] = x
    assert set(found) == set(brute) and found
    for mode, x in brute.items():
        assert np.allclose(found[mode].acceleration, x[:3], atol=1e-7)


def test_dynamic_solutions_satisfy_newton_euler_coulomb_and_their_own_labels():
    """Check each reported solution with independent code: (12.31) residual, forces in the friction cone,
    and grasping.labels.contact_label of the relative acceleration giving back the mode's label."""
    for a_x in (0.0, -2 * G, -5.5 * G):
        contacts, body = ex9(a_x)
        Gm = spatial_inertia(body["mass"], body["inertia"], body["com"])
        for s in dynamic_mode_solutions(contacts, **body):
            # contact_wrench takes a direction (it normalises), so scale by the force's size
            wrench = sum(np.linalg.norm(f) * contact_wrench(c.point, f) if np.linalg.norm(f) > 0 else np.zeros(3)
                         for c, f in zip(contacts, s.forces))
            assert np.allclose(gravity_wrench(1.0, (0, 0), G) + wrench, Gm @ s.acceleration, atol=1e-8)
            for c, f, lab in zip(contacts, s.forces, s.labels):
                n = np.array(c.normal)
                fn, ft = f @ n, f @ np.array([-n[1], n[0]])
                assert fn >= -1e-9 and abs(ft) <= c.mu * fn + 1e-9
                assert contact_label(s.acceleration, c.point, c.normal, other_twist=c.accel) == lab


# --- an ambiguous and an inconsistent problem ------------------------------------------------------

def test_wedged_block_is_ambiguous_it_may_stay_or_fall():
    """A unit block (mass 1, I = 2/3) between the walls x = -1 and x = 1, touching them at (-1, 0) and (1, 0)
    with mu = 1, at rest, in gravity.

    RR: normal forces N = N on both walls, friction f1 + f2 = m g with |f_i| <= mu N: any N >= m g / (2 mu)
    holds it (the least: N = g/2, friction g/2 at each wall). SrSl (both slide down, the left wall's t = (0, 1),
    the right's t = (0, -1)): with k = 0 the block falls freely, a = (0, 0, -g); any squeeze with
    2 mu N < m g also works. Mixed modes fail: R at one wall and sliding at the other makes the block pivot,
    alpha < 0, whose moment balance needs |f| > mu N at the pivot; B is impossible because every motion the
    other wall allows is tangent to this wall. So exactly two modes: the problem is ambiguous."""
    walls = [MotionContact((-1, 0), (1, 0), 1.0), MotionContact((1, 0), (-1, 0), 1.0)]
    sols = {s.mode: s for s in dynamic_mode_solutions(walls, mass=1, inertia=2 / 3, com=(0, 0), g=G)}
    assert set(sols) == {"RR", "SrSl"}
    assert np.allclose(sols["RR"].acceleration, 0)
    assert np.allclose(sols["RR"].forces, [[G / 2, G / 2], [-G / 2, G / 2]])
    assert np.allclose(sols["SrSl"].acceleration, [0, 0, -G]) and np.allclose(sols["SrSl"].forces, 0)


def test_wedged_block_is_ambiguous_quasistatically_too():
    """Quasistatically (walls still) RR and SrSl balance as above, and so do RSl and SrR: pivoting about one
    wall while sliding down the other, the sliding wall's friction mu N and the pivot's force (N, mu N) (on the
    cone's edge) carry the weight, 2 mu N = m g, with zero net moment. Nothing else: B needs a motion away
    from a wall, and the other wall only allows vertical motion at its contact."""
    walls = [MotionContact((-1, 0), (1, 0), 1.0), MotionContact((1, 0), (-1, 0), 1.0)]
    sols = {s.mode: s for s in quasistatic_mode_solutions(walls, mass=1, com=(0, 0), g=G)}
    assert set(sols) == {"RR", "RSl", "SrR", "SrSl"}
    assert np.allclose(sols["RSl"].forces, [[G / 2, G / 2], [-G / 2, G / 2]])
    # pivoting about the left wall: the twist is a clockwise rotation about (-1, 0)
    w, vx, vy = sols["RSl"].twist
    assert w < 0 and np.allclose([-vy / w, vx / w], [-1, 0])


def painleve(mu, sliding="Sl", applied=None):
    rod = [MotionContact((-np.cos(np.pi / 4), -np.sin(np.pi / 4)), (0, 1), mu, sliding=sliding)]
    return dynamic_mode_solutions(rod, mass=1.0, inertia=1 / 3, com=(0, 0), g=G, applied=applied)


def test_painleve_rod_is_inconsistent_for_large_friction():
    """Painleve's rod: length 2, mass 1, I = 1/3, its lower end at (-c, -s) (45 degrees) on the ground and
    slipping to the left, not rotating. Sliding (Sl), friction pushes +x: f = (mu N, N), moment about the com
    N (mu s - c), and the end's vertical acceleration is N - g + (-c) N (mu s - c) / I = N (5/2 - 3 mu / 2) - g.
    For mu > 5/3 the bracket is negative: staying on the ground (= 0) needs N < 0, and breaking (N = 0) gives
    -g < 0, a penetration. No mode is consistent. For mu = 1 the bracket is 1: N = g, a = (0, g, 0)."""
    assert painleve(2.0) == []
    assert painleve(5 / 3 + 0.01) == []
    sols = painleve(1.0)
    assert [s.mode for s in sols] == ["Sl"]
    assert np.allclose(sols[0].forces, [[G, G]]) and np.allclose(sols[0].acceleration, [0, G, 0])
    for mu in (0.3, 1.6):
        N = G / (2.5 - 1.5 * mu)
        (s,) = painleve(mu)
        assert s.forces[0] == pytest.approx([mu * N, N])
        assert s.acceleration[0] == pytest.approx(3 * N * (mu - 1) / np.sqrt(2))      # alpha = N (mu s - c) / I


def test_painleve_rod_pulled_up_breaks_contact():
    """Pulling up at the com with 2 m g: with N = 0 the end accelerates up at g (B), and sliding would need
    N = (g - 2g) / (5/2 - 3 mu/2) < 0 for mu = 1: B is the only solution."""
    sols = painleve(1.0, applied=[0, 0, 2 * G])
    assert [s.mode for s in sols] == ["B"]
    assert np.allclose(sols[0].acceleration, [0, 0, G]) and sols[0].k.size == 0


# --- Example 12.12: peg in hole --------------------------------------------------------------------

def in_cone_nnls(F, w):
    """Independent membership test: w in pos(F) iff the nonnegative least-squares residual vanishes."""
    return nnls(np.asarray(F, float), np.asarray(w, float))[1] < 1e-9


def test_peg_scene_geometry_matches_the_caption():
    scene = scenes.peg_in_hole()
    peg = np.array(scene.bodies[0].shape.vertices)
    # the lower right corner is the wall contact; the left side passes through the hole's corner (0, 0)
    assert np.allclose(peg[1], scene.contacts[1].point)
    bl, tl = peg[0], peg[3]
    u, v = tl - bl, -bl
    assert abs(u[0] * v[1] - u[1] * v[0]) < 1e-9
    assert np.linalg.norm(peg[1] - peg[0]) == pytest.approx(1.0) and np.linalg.norm(tl - bl) == pytest.approx(3.0)


def test_example_12_12_one_wrench_jams_the_other_inserts():
    scene = scenes.peg_in_hole(0.5)
    F, _ = friction_cone_wrenches(scene.points, scene.normals, scene.mu)
    jam, insert = scene.extras["F_jam"], scene.extras["F_insert"]
    assert peg_outcome(jam, scene.points, scene.normals, scene.mu) == "jam"
    assert peg_outcome(insert, scene.points, scene.normals, scene.mu) == "proceeds"
    assert in_cone_nnls(F, -jam) and not in_cone_nnls(F, -insert)


def test_peg_vertical_push_jams_left_of_a_hand_derived_line():
    """A vertical push down through x needs the contacts to supply (x, 0, 1). Contact 1 is at the origin (no
    moment); contact 2's edges (-1, +-1/2) at (4/3, -1) have moments -1/3 and -5/3, so the contacts make only
    m <= 0, the least negative with the upper edge of contact 1, (0.82, 0.76), and the upper edge of
    contact 2: 0.82 k1 = k3, 0.76 k1 + k3 / 2 = 1, m = -k3 / 3 = -0.82 / 3.51. Jam iff x <= -0.2336."""
    scene = scenes.peg_in_hole(0.5)
    x_star = -0.82 / 3.51
    for x in (x_star - 0.01, x_star - 0.5, -2.0):
        assert peg_outcome([-x, 0, -1], scene.points, scene.normals, 0.5) == "jam"
    for x in (x_star + 0.01, 0.0, 0.43, 2.0):
        assert peg_outcome([-x, 0, -1], scene.points, scene.normals, 0.5) == "proceeds"


def test_peg_wedges_when_the_cones_see_each_other():
    """The line between the contacts, (0.8, -0.6), is 53.13 degrees from normal 1 and 36.87 from normal 2: both
    cones contain it once mu > tan 53.13 = 4/3; then every wrench, even the inserting push, can be balanced."""
    scene = scenes.peg_in_hole()
    d = np.subtract(scene.contacts[1].point, scene.contacts[0].point)
    d /= np.linalg.norm(d)
    angle = np.arccos(d @ np.array(scene.contacts[0].normal))
    assert np.tan(angle) == pytest.approx(4 / 3)
    assert not peg_wedged(scene.points, scene.normals, 4 / 3 - 0.01)
    assert peg_wedged(scene.points, scene.normals, 4 / 3 + 0.01)
    insert = scene.extras["F_insert"]
    assert peg_outcome(insert, scene.points, scene.normals, 1.4) == "jam"


# --- Exercise 12.22: the rod ------------------------------------------------------------------------

def hand_rod(x, side, s, m=1.0, g=G):
    """Vertical balance N1 + sigma N2 = m g and moments s N1 + sigma x N2 = 0 about the com (sigma = +1 below,
    -1 above); friction plays no part since every force is vertical.
    N1 = m g x / (x - s), N2 = -sigma m g s / (x - s)."""
    if x == s:
        return None
    sigma = 1.0 if side == "bottom" else -1.0
    N1, N2 = m * g * x / (x - s), -sigma * m * g * s / (x - s)
    return (N1, N2) if N1 >= -1e-12 and N2 >= -1e-12 else None


@pytest.mark.parametrize("s", [1.0, -0.6])
@pytest.mark.parametrize("mu", [0.0, 0.5])
def test_exercise_12_22_where_the_second_contact_balances_the_rod(s, mu):
    xs = np.round(np.linspace(-2, 2, 41), 12)
    xs = xs[xs != s]
    for side in ("bottom", "top"):
        got = rod_balancing_places(xs, side, support_x=s, mu=mu, g=G)
        want = np.array([hand_rod(x, side, s) is not None for x in xs])
        assert np.array_equal(got, want), side
    # in words, for s > 0: below, on the far side of the com (x <= 0); above, beyond the support (x > s)
    below = rod_balancing_places(xs, "bottom", support_x=s, mu=mu)
    above = rod_balancing_places(xs, "top", support_x=s, mu=mu)
    if s > 0:
        assert np.array_equal(below, xs <= 0) and np.array_equal(above, xs > s)
    else:
        assert np.array_equal(below, xs >= 0) and np.array_equal(above, xs < s)


def test_exercise_12_22_force_magnitudes():
    for x, side in [(-1.0, "bottom"), (-0.1, "bottom"), (0.0, "bottom"), (1.2, "top"), (3.0, "top")]:
        f1, f2 = rod_contact_forces(x, side, support_x=1.0, mu=0.5, g=G)
        N1, N2 = hand_rod(x, side, 1.0)
        assert np.allclose(f1, [0, N1]) and np.allclose(f2, [0, N2 if side == "bottom" else -N2])
    # from above, the forces grow without bound as the contact nears the support
    near = rod_contact_forces(1.01, "top", support_x=1.0, mu=0.5, g=G)
    assert near[0][1] == pytest.approx(101 * G)
    assert rod_contact_forces(0.5, "top", support_x=1.0, mu=0.5) is None


def test_rod_scene_matches_the_caption():
    scene = scenes.rod_on_support()
    assert len(scene.contacts) == 1 and scene.contacts[0].mu > 0 and scene.bodies[0].com == (0.0, 0.0)


# --- Exercise 12.23: the pushed box -----------------------------------------------------------------

@pytest.mark.parametrize("w,h,yp", [(1.0, 1.0, 0.8), (1.0, 2.0, 1.5), (2.0, 1.0, 0.5)])
def test_exercise_12_23_slide_tip_or_both(w, h, yp):
    mu_star = w / (2 * yp)        # the hand derivation of pushed_box_outcomes' docstring
    assert set(pushed_box_outcomes(w, h, yp, 0.8 * mu_star)) == {"slide"}
    assert set(pushed_box_outcomes(w, h, yp, 1.25 * mu_star)) == {"tip"}
    assert set(pushed_box_outcomes(w, h, yp, mu_star)) == {"slide", "tip", "slide and tip"}


def test_exercise_12_23_forces_and_motions():
    w, h, yp, m = 1.0, 2.0, 1.5, 2.0
    slide = pushed_box_outcomes(w, h, yp, 0.2, mass=m, speed=0.5)["slide"]
    assert slide.forces[0] == pytest.approx([0.2 * m * G, 0])          # push = mu m g
    assert slide.twist == pytest.approx([0, 0.5, 0])                     # the box moves with the finger
    tip = pushed_box_outcomes(w, h, yp, 0.5, mass=m, speed=0.5)["tip"]
    assert tip.forces[0] == pytest.approx([m * G * w / (2 * yp), 0])    # push = m g w / (2 yp)
    assert tip.forces[1] == pytest.approx([0, 0]) and tip.forces[2][1] == pytest.approx(m * G)
    wz, vx, vy = tip.twist
    assert wz == pytest.approx(-0.5 / yp) and np.allclose([-vy / wz, vx / wz], [w, 0])   # about the right corner


def test_pushed_box_scene_slides_and_its_steeper_cone_tips():
    scene = scenes.pushed_box()
    e = scene.extras
    assert set(pushed_box_outcomes(e["width"], e["height"], e["push_height"], e["mu"])) == {"slide"}
    mu_tip = 1.5 * e["width"] / (2 * e["push_height"])   # by hand: tipping once mu * push_height > width / 2
    assert set(pushed_box_outcomes(e["width"], e["height"], e["push_height"], mu_tip)) == {"tip"}


# --- Example 12.10 through the general quasistatic case analysis ------------------------------------

def test_meter_stick_start_only_slr_balances():
    fingers = [MotionContact((10, 0), (0, 1), 0.4), MotionContact((60, 0), (0, 1), 0.4, twist=(0, -1, 0))]
    sols = quasistatic_mode_solutions(fingers, mass=0.15, com=(50, 0), g=G)
    assert [s.mode for s in sols] == ["SlR"]
    assert sols[0].twist == pytest.approx([0, -1, 0])        # the stick rides on the right finger
    # kinetic friction at the left finger: mu N_left with N_left = 0.2 m g
    assert sols[0].forces[0] == pytest.approx([0.4 * 0.2 * 0.15 * G, 0.2 * 0.15 * G])


def test_quasistatic_solutions_carry_their_labels():
    fingers = [MotionContact((10, 0), (0, 1), 0.4), MotionContact((60, 0), (0, 1), 0.4, twist=(0, -1, 0))]
    for com in (20.0, 35.0, 50.0):
        for s in quasistatic_mode_solutions(fingers, mass=1, com=(com, 0), g=G):
            for c, lab in zip(fingers, s.labels):
                assert contact_label(s.twist, c.point, c.normal, other_twist=c.twist) == lab
    centred = {s.mode for s in quasistatic_mode_solutions(fingers, mass=1, com=(35, 0), g=G)}
    assert centred == {"SlR", "RSr", "SlSr"}       # with equal loads every slipping mode balances


# --- input checks ------------------------------------------------------------------------------------

@pytest.mark.parametrize(
    "kwargs, word",
    [
        (dict(point=(0, 0), normal=(0, 0)), "normal"),
        (dict(point=(0, np.nan), normal=(0, 1)), "point"),
        (dict(point=(0, 0), normal=(0, 1), mu=-0.1), "mu"),
        (dict(point=(0, 0), normal=(0, 1), sliding="S"), "sliding"),
        (dict(point=(0, 0), normal=(0, 1), accel=(0, 1)), "accel"),
    ],
)
def test_motion_contact_rejects_bad_input(kwargs, word):
    with pytest.raises(ValueError, match=word):
        MotionContact(**kwargs)


def test_modes_are_read_label_by_label_as_mode_labels_reads_them():
    # Example 12.10's meter stick: of the modes named by two-letter labels only SlR balances
    fingers = [MotionContact([0.1, 0], [0, 1], 0.5), MotionContact([0.6, 0], [0, 1], 0.5, twist=(0, -0.01, 0))]
    asked = ["SlR", "RSr", "SlSr", "BR", ("Sl", "R")]
    found = quasistatic_mode_solutions(fingers, mass=0.2, com=[0.5, 0], modes=asked)
    assert [(s.mode, s.labels) for s in found] == [("SlR", ("Sl", "R"))] * 2


def test_mode_solutions_reject_bad_input():
    c = [MotionContact((0, 0), (0, 1), 0.5)]
    with pytest.raises(ValueError, match="mass"):
        dynamic_mode_solutions(c, mass=0, inertia=1, com=(0, 0))
    with pytest.raises(ValueError, match="inertia"):
        dynamic_mode_solutions(c, mass=1, inertia=-1, com=(0, 0))
    with pytest.raises(ValueError, match="mode"):
        dynamic_mode_solutions(c, mass=1, inertia=1, com=(0, 0), modes="RR")
    with pytest.raises(ValueError, match="mode"):
        dynamic_mode_solutions(c, mass=1, inertia=1, com=(0, 0), modes="X")
    with pytest.raises(ValueError, match="R, Sl, Sr, B"):   # a mode string, but 'S' has no planar side
        dynamic_mode_solutions(c, mass=1, inertia=1, com=(0, 0), modes="S")
    with pytest.raises(ValueError, match="applied"):
        quasistatic_mode_solutions(c, mass=1, com=(0, 0), applied=[1, 2])
    with pytest.raises(ValueError, match="contacts"):
        quasistatic_mode_solutions([((0, 0), (0, 1))], mass=1, com=(0, 0))
    with pytest.raises(ValueError, match="contacts"):
        quasistatic_mode_solutions([], mass=1, com=(0, 0))
    with pytest.raises(ValueError, match="g"):
        quasistatic_mode_solutions(c, mass=1, com=(0, 0), g=-1)
    with pytest.raises(ValueError, match="push_height"):
        pushed_box_outcomes(1, 1, 1.5, 0.3)
    with pytest.raises(ValueError, match="side"):
        rod_contact_forces(0.0, "left", support_x=1, mu=0.5)
    with pytest.raises(ValueError, match="F_ext"):
        balancing_weights(np.eye(3), [1, 2])


def test_a_body_resting_on_the_ground_stays_put():
    """Sanity of the labels: a block on two ground contacts under gravity, everything at rest, has RR as its
    only consistent mode in both analyses (B would need a lift-off acceleration gravity does not give)."""
    feet = [MotionContact((-1, 0), (0, 1), 0.5), MotionContact((1, 0), (0, 1), 0.5)]
    assert [s.mode for s in dynamic_mode_solutions(feet, mass=2, inertia=1, com=(0.2, 1), g=G)] == ["RR"]
    assert [s.mode for s in quasistatic_mode_solutions(feet, mass=2, com=(0.2, 1), g=G)] == ["RR"]
