"""Widget models: after every edit the regions, labels and verdicts equal the library's; sketches grade right.

Each claim is checked against the library function the model wraps and, where one exists, a
second way of getting the answer: a CoR's sign straight from F^T V >= 0, a moment label from
the moments themselves, form closure against feasible twists, cone membership against the
balancing LP. The book's numbers (Examples 12.5, 12.9, 12.10, Figures 12.11, 12.13, 12.21,
12.22) are reproduced through the models, and the widgets are built headless (Agg).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from grasping import scenes  # noqa: E402
from grasping.closure import force_closure, form_closure  # noqa: E402
from grasping.contact import contact_wrenches  # noqa: E402
from grasping.cor import CoR, cor_contact_mode, cor_region  # noqa: E402
from grasping.friction import friction_cone_wrenches  # noqa: E402
from grasping.kinematics import feasible_twists  # noqa: E402
from grasping.mechanics import balancing_weights, gravity_wrench  # noqa: E402
from grasping.moment_labels import force_closure_by_moment_labels, moment_label_regions  # noqa: E402
from grasping.widgets.models import (  # noqa: E402
    CoRModel,
    MomentLabelModel,
    grade_cor_sketch,
    grade_moment_label_sketch,
    validate_cor_sketch,
    validate_moment_label_sketch,
)

G = 9.81
RNG_SEED = 12


def brute_sign(F, q):
    """Feasible CoR signs at q straight from the constraints F_i^T V >= 0 (no region code)."""
    V = np.array([1.0, q[1], -q[0]])
    g = F.T @ V
    plus, minus = bool(np.all(g >= -1e-9)), bool(np.all(g <= 1e-9))
    return "±" if plus and minus else ("+" if plus else ("-" if minus else ""))


def brute_label(F, q):
    """Moment label of q from the moments m_i - (q_x f_yi - q_y f_xi) themselves."""
    M = F[0] - (q[0] * F[2] - q[1] * F[1])
    scale = 1e-9 * np.linalg.norm(F, axis=0) * (1 + np.hypot(*q))
    pos, neg = bool(np.any(M > scale)), bool(np.any(M < -scale))
    return "" if pos and neg else ("+" if pos else ("-" if neg else "±"))


def sample_points(window, n, rng):
    x0, x1, y0, y1 = window
    return np.column_stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)])


def assert_cor_model_matches_library(m: CoRModel, rng, n=150):
    F = contact_wrenches(m.points, m.normals)
    ref = cor_region(F, window=m.window)
    for mine, theirs in ((m.plus, ref.plus), (m.minus, ref.minus)):
        assert mine.empty == theirs.empty
        np.testing.assert_allclose(mine.polygon, theirs.polygon, atol=1e-12)
    assert m.both.kind == ref.both.kind
    np.testing.assert_allclose(np.array(m.translations).reshape(-1, 2), np.array(ref.translations).reshape(-1, 2))
    assert m.closed == bool(form_closure(F))
    for q in sample_points(m.window, n, rng):
        assert m.sign_at(q) == brute_sign(F, q)
        modes = m.modes_at(q)
        for s in ("+", "-"):
            assert modes[s] == cor_contact_mode(CoR(tuple(q), sign=s), m.points, m.normals)


# --- CoR model: the library after every edit --------------------------------------------------

def test_cor_model_follows_every_edit_of_example_12_5():
    rng = np.random.default_rng(RNG_SEED)
    m = CoRModel.from_scene(scenes.example_12_5())
    seen = []
    m.observe(lambda model, change: seen.append(change))
    assert_cor_model_matches_library(m, rng)
    m.move_contact(0, [0.3, 0.0])
    assert_cor_model_matches_library(m, rng)
    m.turn_normal(2, -100.0)
    assert_cor_model_matches_library(m, rng)
    m.add_contact([-0.5, 0.25], [1.0, 0.0])
    assert_cor_model_matches_library(m, rng)
    m.remove_contact(1)
    assert_cor_model_matches_library(m, rng)
    m.set_contact(0, point=[0.0, 0.0], normal=[0.2, 1.0])
    assert_cor_model_matches_library(m, rng)
    assert seen == ["contacts"] * 5
    assert m.version == 5


def test_example_12_5_region_corners_translations_and_the_book_s_srbsr_corner():
    m = CoRModel.from_scene(scenes.example_12_5())
    # '+' CoRs: x <= 0 and y <= x + 0.5; '-' CoRs: x >= 2 and y >= x + 0.5 (worked out from the normals)
    for q, sign in (((-1.0, -1.0), "+"), ((-0.2, 0.25), "+"), ((2.5, 3.2), "-"), ((2.2, 2.8), "-"),
                    ((1.0, 1.0), ""), ((-0.2, 0.4), "")):
        assert m.sign_at(q) == sign, q
    np.testing.assert_allclose(m.plus.vertices, [[0.0, 0.5]], atol=1e-12)
    np.testing.assert_allclose(m.minus.vertices, [[2.0, 2.5]], atol=1e-12)
    np.testing.assert_allclose(np.degrees(m.translations), [[135.0, 180.0]])
    assert m.modes_at([0.0, 0.5])["+"] == "SrBSr"  # the book's (+, SrBSr)
    assert m.modes_at([-0.5, -0.3]) == {"+": "BBB", "-": None}
    assert m.translation_mode([-1.0, 0.0]) == "SlSlB"  # sliding left over the table, leaving the finger
    assert not m.closed and "Not in form closure" in m.verdict()


def test_figure_12_13_fourth_contact_shrinks_then_closes():
    m = CoRModel.from_scene(scenes.example_12_5())
    k = m.add_contact([-0.5, 0.25], [1.0, 0.0])
    assert k == 3
    np.testing.assert_allclose(sorted(map(tuple, m.plus.vertices)),
                               sorted([(0.0, 0.5), (0.0, 0.25), (-0.25, 0.25)]), atol=1e-12)
    assert m.minus.empty and not m.translations and not m.closed
    m.turn_normal(3, 30.0)
    assert m.closed and m.plus.empty and m.minus.empty
    assert bool(form_closure(scenes.figure_12_13("right").wrenches()))
    assert m.verdict().startswith("Form closure")


def test_adding_a_contact_on_the_body_takes_the_edge_s_inward_normal():
    m = CoRModel.from_scene(scenes.example_12_5())
    k = m.add_contact([0.5, 2.3])  # above the top edge y = 2 (from (1, 2) to (0, 2))
    np.testing.assert_allclose(m.points[k], [0.5, 2.0])
    np.testing.assert_allclose(m.normals[k], [0.0, -1.0], atol=1e-12)
    assert m.names[k] == "4"


def test_single_contact_of_figure_12_11_labels_and_both_line():
    m = CoRModel([[0.0, 0.0]], [[0.0, 1.0]])
    assert m.sign_at([-1.0, 1.0]) == "+" and m.sign_at([1.0, 1.0]) == "-" and m.sign_at([0.0, 1.0]) == "±"
    assert m.both.kind == "line"
    assert m.modes_at([0.0, 1.0]) == {"+": "Sr", "-": "Sl"}  # the caption: the slip sign flips at the contact
    assert m.modes_at([0.0, -1.0]) == {"+": "Sl", "-": "Sr"}


def test_removing_every_contact_leaves_every_motion_feasible():
    m = CoRModel([[0.0, 0.0]], [[0.0, 1.0]], window=(-1, 1, -1, 1))
    m.remove_contact(0)
    assert m.count == 0 and m.sign_at([0.3, 0.2]) == "±"
    np.testing.assert_allclose(np.degrees(m.translations), [[0.0, 360.0]])
    assert not m.closed and "no contacts" in m.verdict()


def test_moving_contacts_slice_matches_feasible_twists():
    """Example 12.3(c): a finger retreating with V_3 = (0, 1, -1); rotations at |omega| = speed."""
    rng = np.random.default_rng(RNG_SEED)
    s = scenes.example_12_3("c")
    m = CoRModel.from_scene(s, window=(-3, 3, -3, 3))
    assert m.moving and m.region is None and m.form_closure is None
    W = np.array(s.extras["other_twists"], dtype=float)
    T = feasible_twists(s.points, s.normals, W)
    for speed in (1.0, 0.3):
        m.set_speed(speed)
        for q in sample_points(m.window, 200, rng):
            V = speed * np.array([1.0, q[1], -q[0]])
            assert m.plus.contains(q) == T.contains(V), (speed, q)
            assert m.minus.contains(q) == T.contains(-V), (speed, q)
            mode = m.modes_at(q)["+"]
            assert (mode is not None) == T.contains(V)
    # translations: d is lit when some speed lam > 0 makes (0, lam d) feasible (checked on a grid of lam)
    lams = np.logspace(-3, 3, 400)
    arcs = m.translations
    assert arcs
    for ang in np.radians(np.arange(0.0, 360.0, 5.0)):
        d = np.array([np.cos(ang), np.sin(ang)])
        inside = any((ang - a) % (2 * np.pi) <= (b - a) for a, b in arcs)
        margin = min(min(abs((ang - a + np.pi) % (2 * np.pi) - np.pi), abs((ang - b + np.pi) % (2 * np.pi) - np.pi))
                     for a, b in arcs)
        if margin < np.radians(1.0):
            continue
        some = any(T.contains([0.0, lam * d[0], lam * d[1]]) for lam in lams)
        assert inside == some, np.degrees(ang)
    assert not m.closed


def test_moving_partner_pushing_in_makes_the_body_move():
    # one contact pushed up at 1 m/s: only motions lifting that point at least as fast are feasible
    m = CoRModel([[0.0, 0.0]], [[0.0, 1.0]], other_twists=[[0.0, 0.0, 1.0]], window=(-2, 2, -2, 2))
    # a '+' rotation at speed 1 about (x, y) moves the origin with velocity (y, -x): needs -x >= 1
    assert m.plus.contains([-1.5, 0.0]) and not m.plus.contains([-0.5, 0.0])
    assert m.minus.contains([1.5, 0.3]) and not m.minus.contains([0.5, 0.0])
    np.testing.assert_allclose(np.degrees(m.translations), [[0.0, 179.5]], atol=0.6)  # up, any side
    assert m.translation_mode([0.0, 1.0]) == "R"


# --- CoR sketches -----------------------------------------------------------------------------

def test_cor_sketch_of_example_12_5_graded_point_by_point():
    s = scenes.example_12_5()
    sketch = [
        {"point": [0.0, 0.5], "sign": "+", "mode": "SrBSr"},   # the book's corner
        {"point": [0.03, 0.52], "sign": "+", "mode": "SrBSr"},  # a hand's width off the corner: within tol
        {"point": [-0.5, -0.3], "sign": "+", "mode": "BBB"},
        {"point": [2.5, 3.2], "sign": "−", "mode": "BBB"},
        {"point": [0.0, 0.5], "sign": "+", "mode": "SrBSl"},    # wrong mode
        {"point": [0.5, 0.5], "sign": "+"},                     # not feasible
        {"point": [0.3, 0.8], "sign": "+", "mode": "SrBSr"},    # too far from the corner
    ]
    g = grade_cor_sketch(sketch, s.points, s.normals, tol=0.1)
    assert [p["ok"] for p in g["points"]] == [True, True, True, True, False, False, False]
    assert g["points"][4]["sign_ok"] and g["points"][4]["mode_ok"] is False
    assert g["points"][5]["mode_ok"] is None and not g["points"][5]["sign_ok"]
    assert g["placed"] == 7 and g["confirmed"] == 4 and g["fraction"] == pytest.approx(4 / 7)
    assert g["complete"] and not g["passed"]                    # both signs marked, but wrong items
    assert g["points"][0]["library"] == {"+": "SrBSr", "-": None}
    json.dumps(g)  # plain data all the way down


def test_cor_sketch_required_features():
    s = scenes.example_12_5()
    only_plus = [{"point": [-0.5, -0.3], "sign": "+", "mode": "BBB"}]
    g = grade_cor_sketch(only_plus, s.points, s.normals)
    assert g["required"] == [{"feature": {"sign": "+"}, "marked": True}, {"feature": {"sign": "-"}, "marked": False}]
    assert not g["complete"]
    # every cell of the library, each marked at its own representative CoR: a complete sketch
    m = CoRModel.from_scene(s)
    full = [{"point": list(c.cor.point), "sign": c.sign, "mode": c.mode} for c in m.mode_cells()
            if c.kind in ("area", "edge", "vertex") and c.geometry.shape[0]]
    g = grade_cor_sketch(full, s.points, s.normals, window=m.window, required="cells")
    assert g["passed"] and g["fraction"] == 1.0 and len(g["required"]) == len(full)
    g = grade_cor_sketch(full[:-1], s.points, s.normals, window=m.window, required="cells")
    assert not g["complete"] and sum(not f["marked"] for f in g["required"]) >= 1
    g = grade_cor_sketch(only_plus, s.points, s.normals, required=[{"sign": "+", "mode": "BBB"}])
    assert g["passed"]
    g = grade_cor_sketch(only_plus, s.points, s.normals, required=[{"sign": "+", "mode": "SrBSr"}])
    assert not g["complete"]


def test_cor_sketch_both_signs_and_translations():
    P, N = [[0.0, 0.0]], [[0.0, 1.0]]  # Figure 12.11
    g = grade_cor_sketch([{"point": [0.0, 1.0], "sign": "±", "mode": "Sr"},
                          {"point": [0.02, -1.0], "sign": "±", "mode": "Sr"},   # below the contact: '-' slides right
                          {"point": [1.0, 1.0], "sign": "±"}], P, N, tol=0.05)
    assert [p["ok"] for p in g["points"]] == [True, True, False]
    s = scenes.example_12_5()
    g = grade_cor_sketch([{"direction": [np.cos(np.radians(160)), np.sin(np.radians(160))], "sign": "0",
                           "mode": "BBB"},
                          {"direction": [-1, 0], "sign": "0", "mode": "SlSlB"},
                          {"direction": [-1, 0], "sign": "0", "mode": "SrSrB"},
                          {"direction": [0, 1], "sign": "0"}], s.points, s.normals)
    assert [p["ok"] for p in g["points"]] == [True, True, False, False]


def test_sketch_validation_names_the_item_and_key():
    with pytest.raises(ValueError, match=r"sketch\[1\]\['sign'\]"):
        validate_cor_sketch([{"point": [0, 0], "sign": "+"}, {"point": [0, 0], "sign": "x"}])
    with pytest.raises(ValueError, match=r"sketch\[0\]\['mode'\]"):
        validate_cor_sketch([{"point": [0, 0], "sign": "+", "mode": "SrQ"}])
    with pytest.raises(ValueError, match=r"sketch\[0\]\['point'\]"):
        validate_cor_sketch([{"point": [0, np.nan], "sign": "+"}])
    with pytest.raises(ValueError, match=r"sketch\[0\] needs a 'point'"):
        validate_moment_label_sketch([{"label": "+"}])
    with pytest.raises(ValueError, match="sketch must be a list"):
        validate_moment_label_sketch({"point": [0, 0], "label": "+"})
    with pytest.raises(ValueError, match="tol"):
        grade_cor_sketch([], [[0, 0]], [[0, 1]], tol=0)
    with pytest.raises(ValueError, match="required"):
        grade_cor_sketch([], [[0, 0]], [[0, 1]], required="everything")


def test_model_sketch_round_trips_as_plain_data():
    m = CoRModel.from_scene(scenes.example_12_5())
    m.place([0.0, 0.5], "+", "SrBSr")
    m.place([2.5, 3.2], "-")
    m.place_translation([-1, 1], "BBB")
    data = m.answer()
    assert json.loads(json.dumps(data)) == data
    assert data[0] == {"point": [0.0, 0.5], "sign": "+", "mode": "SrBSr"}
    m2 = CoRModel.from_scene(scenes.example_12_5())
    m2.load_sketch(data)
    assert m2.answer() == data
    assert m.grade()["passed"]
    data[0]["sign"] = "-"          # answer() is a copy: editing it changes nothing in the model
    assert m.answer()[0]["sign"] == "+"
    assert m.erase_near([2.45, 3.2], within=0.1) and len(m.answer()) == 2
    assert not m.erase_near([9.0, 9.0], within=0.1)


def test_snapping_puts_a_near_miss_on_the_corner_or_the_line():
    m = CoRModel.from_scene(scenes.example_12_5())
    np.testing.assert_allclose(m.snap([0.04, 0.47], 0.1), [0.0, 0.5])
    np.testing.assert_allclose(m.snap([-0.04, -0.5], 0.1), [0.0, -0.5])   # onto contact 1's normal line
    np.testing.assert_allclose(m.snap([-0.6, -0.4], 0.05), [-0.6, -0.4])  # nothing near: unchanged
    # 'lines' snaps to crossings of normal lines even where nothing is feasible: (1, 1) lies on none
    q = m.snap([0.05, 1.2], 0.1, to="lines")
    np.testing.assert_allclose(q, [0.0, 1.2])
    assert m.sign_at(q) == ""


# --- moment-label model -----------------------------------------------------------------------

def assert_ml_model_matches_library(m: MomentLabelModel, rng, n=150):
    F, owner = friction_cone_wrenches(m.points, m.normals, m.mu)
    np.testing.assert_allclose(m.wrenches, F)
    np.testing.assert_array_equal(m.edge_contacts, owner)
    ref = moment_label_regions(F, window=m.window)
    for mine, theirs in ((m.regions.plus, ref.plus), (m.regions.minus, ref.minus)):
        assert mine.empty == theirs.empty
        np.testing.assert_allclose(mine.polygon, theirs.polygon, atol=1e-12)
    closed = bool(force_closure(m.points, m.normals, m.mu))
    assert bool(m.force_closure) == closed == bool(force_closure_by_moment_labels(F))
    for q in sample_points(m.window, n, rng):
        assert m.label_at(q) == brute_label(F, q)


def test_moment_label_model_follows_every_edit():
    rng = np.random.default_rng(RNG_SEED)
    m = MomentLabelModel.from_scene(scenes.example_12_9())
    assert_ml_model_matches_library(m, rng)
    m.set_mu(1.0, 1)
    assert_ml_model_matches_library(m, rng)
    m.set_mu(0.3)
    assert_ml_model_matches_library(m, rng)
    m.move_contact(0, [-2.0, -1.0])
    assert_ml_model_matches_library(m, rng)
    m.turn_normal(1, 170.0)
    assert_ml_model_matches_library(m, rng)
    m.add_contact([-2.0, 0.3])
    assert_ml_model_matches_library(m, rng)
    m.remove_contact(0)
    assert_ml_model_matches_library(m, rng)


def test_figure_12_22_force_closure_threshold_tan_30():
    m = MomentLabelModel.from_scene(scenes.triangle_two_fingers(0.25))
    assert not m.force_closure and m.regions.consistent
    for mu, closed in ((0.55, False), (0.6, True), (1.0, True)):  # tan 30 deg = 0.577
        m.set_mu(mu)
        assert bool(m.force_closure) is closed
        assert m.regions.consistent is not closed
    assert m.verdict().startswith("Force closure")


def test_figure_12_21_labels():
    m = MomentLabelModel.from_scene(scenes.figure_12_21("c"))
    np.testing.assert_allclose(sorted(map(tuple, m.regions.plus.vertices)),
                               sorted([(0.0, 0.0), (-1.0, 2.0), (-1.0, -2.0)]), atol=1e-12)
    assert m.regions.minus.empty and m.label_at([-0.6, 0.0]) == "+" and m.label_at([1.0, 0.0]) == ""
    assert not m.force_closure
    m.add_contact([-2.0, 0.0], [0.0, 1.0], mu=0.0)  # Figure 12.21's fourth line: nothing stays labelled
    assert m.force_closure and not m.regions.consistent


def test_example_12_9_dynamic_grasp_range_from_minus_5g_to_minus_g():
    s = scenes.example_12_9()
    m = MomentLabelModel.from_scene(s)
    mass, com = s.bodies[0].mass, s.bodies[0].com
    np.testing.assert_allclose(m.external_wrench, gravity_wrench(mass, com))
    np.testing.assert_allclose(m.required_wrench, [0.0, 0.0, mass * G])
    np.testing.assert_allclose(m.wrenches, s.extras["F"], atol=1e-12)  # the book's F1, F2, F3
    assert m.supported is False
    for ax_g in (-5.5, -5.1, -4.9, -3.0, -2.0, -1.1, -0.9, 0.0, 1.0):
        m.set_acceleration([ax_g * G, 0.0])
        want = -5.0 <= ax_g <= -1.0  # the book: k_i >= 0 needs -5g <= a_x <= -g
        assert m.supported is want, ax_g
        assert (balancing_weights(m.wrenches, -m.required_wrench) is not None) is want
    m.set_acceleration([-2 * G, 0.0])
    np.testing.assert_allclose(m.required_wrench, [0.0, -2 * mass * G, mass * G])  # (0, -2mg, mg)
    assert "inside the composite cone" in m.verdict()
    m.set_gravity(False)
    np.testing.assert_allclose(m.required_wrench, [0.0, -2 * mass * G, 0.0])


def test_example_12_10_only_slr_balances_the_meter_stick():
    m = MomentLabelModel.from_scene(scenes.meter_stick())
    verdicts = {}
    for mode in ("RSr", "SlR", "SlSr", "RR"):
        m.set_mode(mode)
        verdicts[mode] = m.supported
        assert (balancing_weights(m.wrenches, -m.required_wrench) is not None) is m.supported
    assert verdicts == {"RSr": False, "SlR": True, "SlSr": False, "RR": True}
    m.set_mode(None)
    assert m.mode is None and m.wrenches.shape[1] == 4


def test_moment_label_sketch_grading():
    F = scenes.figure_12_21("c").extras["wrenches"]
    sketch = [{"point": [-0.6, 0.0], "label": "+"}, {"point": [0.05, 0.0], "label": "+"},  # inside; near the apex
              {"point": [1.0, 0.0], "label": ""}, {"point": [-0.6, 0.0], "label": "-"},
              {"point": [-0.6, 0.0], "label": ""}, {"point": [1.0, 0.0], "label": "±"}]
    g = grade_moment_label_sketch(sketch, F, tol=0.1)
    assert [p["ok"] for p in g["points"]] == [True, True, True, False, False, False]
    # every kind of label the picture shows must be marked: here the '+' region and unlabelled points
    assert g["required"] == [{"feature": {"label": "+"}, "marked": True}, {"feature": {"label": ""}, "marked": True}]
    assert [p["library"] for p in g["points"]][:3] == ["+", "", ""]
    # force closure: no point keeps a label; the picture says so with an unlabelled point, not with silence
    F4 = scenes.figure_12_21("d").extras["wrenches"]
    g = grade_moment_label_sketch([], F4)
    assert not g["passed"] and g["required"] == [{"feature": {"label": ""}, "marked": False}]
    assert grade_moment_label_sketch([{"point": [0.0, 0.0], "label": ""}], F4)["passed"]
    assert not grade_moment_label_sketch([{"point": [-0.6, 0.0], "label": "+"}], F4)["passed"]
    # a single line of force: its line is '±'
    g = grade_moment_label_sketch([{"point": [0.0, 3.0], "label": "±"}, {"point": [0.5, 3.0], "label": "±"}],
                                  [(0.0, 0.0, 1.0)], tol=0.1)
    assert [p["ok"] for p in g["points"]] == [True, False]


def test_moment_label_model_sketch():
    m = MomentLabelModel.from_scene(scenes.figure_12_21("c"))
    m.place([-0.6, 0.0], "+")
    m.place([1.0, 0.0], "")
    assert m.answer() == [{"point": [-0.6, 0.0], "label": "+"}, {"point": [1.0, 0.0], "label": ""}]
    assert m.grade()["passed"]


# --- bad input -------------------------------------------------------------------------------

def test_bad_input_is_refused_with_the_argument_named():
    m = CoRModel.from_scene(scenes.example_12_5())
    with pytest.raises(ValueError, match="normals"):
        CoRModel([[0, 0]], [[0, 0]])
    with pytest.raises(ValueError, match="i must be a contact index"):
        m.move_contact(7, [0, 0])
    with pytest.raises(ValueError, match="angle"):
        m.turn_normal(0, float("nan"))
    with pytest.raises(ValueError, match="speed"):
        m.set_speed(0.0)
    with pytest.raises(ValueError, match="other_twists"):
        CoRModel([[0, 0]], [[0, 1]], other_twists=[[0, 0, 1], [0, 0, 1]])
    with pytest.raises(ValueError, match="sign"):
        m.place([0, 0], "x")
    with pytest.raises(ValueError, match="mu"):
        MomentLabelModel([[0, 0]], [[0, 1]], mu=-1)
    with pytest.raises(ValueError, match="mode"):
        MomentLabelModel([[0, 0]], [[0, 1]], mode="RR")
    with pytest.raises(ValueError, match="acceleration"):
        MomentLabelModel([[0, 0]], [[0, 1]]).set_acceleration([1.0, 0.0])
    with pytest.raises(ValueError, match="mass and com"):
        MomentLabelModel([[0, 0]], [[0, 1]], mass=1.0)
    with pytest.raises(ValueError, match="scene"):
        CoRModel.from_scene("example_12_5")
    with pytest.raises(ValueError, match="body"):
        CoRModel([[0, 0]], [[0, 1]], body=[[0, 0], [1, 1]])


# --- views and headless widgets --------------------------------------------------------------

def test_view_updates_artists_in_place():
    from grasping.widgets.views import CoRView

    m = CoRModel.from_scene(scenes.example_12_5())
    v = CoRView(m)
    patch, count = v.plus.patch, len(v.ax.get_children())
    for k in range(5):
        m.move_contact(0, [0.05 * k, 0.0])
        m.turn_normal(2, -135.0 + 2 * k)
    assert v.plus.patch is patch and len(v.ax.get_children()) == count   # moved, not re-made
    np.testing.assert_allclose(patch.get_xy()[:-1], m.plus.polygon)      # matplotlib closes the ring
    m.set_contact(0, point=[0.0, 0.0])
    m.turn_normal(2, -65.0)                                              # the '+' region leaves the window
    assert m.plus.polygon.shape[0] == 0 and m.minus.polygon.shape[0] >= 3
    assert not v.plus.patch.get_visible() and v.minus.patch.get_visible()
    assert len(v.ax.get_children()) == count


def test_headless_widgets_render_pictures_and_follow_their_controls():
    from grasping.widgets import CoRWidget, MomentLabelWidget

    w = CoRWidget(scenes.example_12_5())      # Agg backend: no ipympl, a static picture
    assert not w.interactive
    png0 = w.picture.value
    assert png0[:8] == b"\x89PNG\r\n\x1a\n"
    bundle = w._repr_mimebundle_()
    assert "image/png" in bundle and "application/vnd.jupyter.widget-view+json" in bundle
    w.contact.value = 2
    w.angle.value = -65.0
    np.testing.assert_allclose(w.model.normals[2], [np.cos(np.radians(-65)), np.sin(np.radians(-65))])
    assert w.picture.value != png0
    assert w.status.value == f"<b>{w.model.verdict()}</b>"
    q = w.model.minus.polygon.mean(axis=0)    # inside the '-' region that is left
    w.probe_x.value, w.probe_y.value = float(q[0]), float(q[1])
    p = np.array([w.probe_x.value, w.probe_y.value])
    assert w.readout.value == w.model.describe(p) and "'−' BBB" in w.readout.value
    # a stored sketch comes back, and answer() is plain data
    ws = CoRWidget(scenes.example_12_5(), sketch=True, answer=[{"point": [0, 0.5], "sign": "+", "mode": "SrBSr"}])
    assert not ws.view.plus.patch.get_visible()            # the answer is not shown in sketch mode
    ws.probe_x.value, ws.probe_y.value = -0.5, -0.3
    ws.mode.value = "BBB"
    ws.place_button.click()
    assert ws.answer(picture=False) == [{"point": [0.0, 0.5], "sign": "+", "mode": "SrBSr"},
                                        {"point": [-0.5, -0.3], "sign": "+", "mode": "BBB"}]
    assert "2 labelled items" in ws.sketch_status.value
    ml = MomentLabelWidget(scenes.example_12_9())
    assert "outside the composite cone" in ml.status.value
    ml.accel_x.value = -2.0
    assert "inside the composite cone" in ml.status.value and ml.model.supported
    ml.contact.value = 1
    ml.mu.value = 1.0
    assert ml.model.mu.tolist() == [1.0, 1.0] and ml.model.regions.plus.empty
    edges = [a for a in ml.view._edge_arrows.items if a.get_visible()]
    assert len(edges) == ml.model.wrenches.shape[1] == 4                  # two edges per contact now
    assert not any(a.get_visible() for a in ml.view.arrows.items)          # and no separate normal arrows


def test_importing_grasping_loads_neither_ipywidgets_nor_matplotlib():
    code = ("import sys, grasping, grasping.widgets.models; "
            "bad = [m for m in ('ipywidgets', 'matplotlib') if m in sys.modules]; "
            "assert not bad, bad; import grasping.widgets as w; w.CoRWidget; w.MomentLabelWidget; "
            "assert 'ipywidgets' in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True, env={**os.environ, "MPLBACKEND": "Agg"})


@pytest.mark.slow
def test_a_notebook_with_both_widgets_runs_headless_and_keeps_pictures(tmp_path):
    import nbclient
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in (
        "from grasping import scenes\nfrom grasping.widgets import CoRWidget, MomentLabelWidget",
        "w = CoRWidget(scenes.example_12_5(), sketch=True)\nw.model.place([0, 0.5], '+', 'SrBSr')\nw",
        "answer = w.answer()\nanswer",
        "MomentLabelWidget(scenes.example_12_9())",
    )]
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    outputs = [o for c in nb.cells for o in c.get("outputs", [])]
    assert not [o for o in outputs if o["output_type"] == "error"]
    pictures = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(pictures) == 3  # the two widgets and the sketch shown by answer()
    assert "SrBSr" in nb.cells[2].outputs[-1]["data"]["text/plain"]


def test_cor_sketch_vertices_pin_down_the_regions_shape():
    s = scenes.example_12_5()
    corners = [{"point": [0.0, 0.5], "sign": "+"}, {"point": [2.0, 2.5], "sign": "-"}]
    g = grade_cor_sketch(corners, s.points, s.normals, required="vertices")
    assert g["passed"] and len(g["required"]) == 2
    g = grade_cor_sketch([{"point": [-1.0, -2.0], "sign": "+"}, {"point": [3.0, 4.0], "sign": "-"}],
                         s.points, s.normals, required="vertices")
    assert all(p["ok"] for p in g["points"]) and not g["passed"]      # right signs, but not the corners


def _live_widget_count():
    import warnings

    import ipywidgets as W

    with warnings.catch_warnings():   # ipywidgets 8 deprecates the public name of its widget registry
        warnings.simplefilter("ignore", DeprecationWarning)
        return len(W.Widget.widgets)


# ipympl's own toolbar passes an argument traitlets deprecates; not this course's code
@pytest.mark.filterwarnings("ignore:Passing unrecognized arguments to super\\(Toolbar\\):DeprecationWarning")
def test_closed_live_widgets_leave_no_figure_or_widget_behind():
    """A long session makes many widgets: pyplot never holds their ipympl figures, and close()
    frees the canvas, every control and the figure (no "more than 20 figures" warning)."""
    import gc
    import warnings
    import weakref

    import matplotlib.pyplot as plt

    from grasping.widgets import CoRWidget, MomentLabelWidget

    gc.collect()
    before_widgets, before_figs, backend = _live_widget_count(), plt.get_fignums(), matplotlib.get_backend()
    figures = []
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        for i in range(24):
            w = (CoRWidget(scenes.example_12_5(), interactive=True, sketch=i % 4 == 1) if i % 2
                 else MomentLabelWidget(scenes.figure_12_13(), interactive=True, sketch=i % 4 == 2))
            assert type(w.picture).__name__ == "Canvas" and w.figure.canvas is w.picture  # ipympl's canvas
            figures.append(weakref.ref(w.figure))
            w.model.move_contact(0, w.model.points[0] + 0.1)   # the widget redraws on its canvas
            w.close()
            del w
    gc.collect()
    assert plt.get_fignums() == before_figs
    assert _live_widget_count() == before_widgets
    assert matplotlib.get_backend() == backend        # the notebook's own pyplot backend is left alone
    assert not [f for f in figures if f() is not None]


def test_cor_sketch_pad_places_translations_from_the_slider_or_a_click():
    from grasping.widgets import CoRWidget

    w = CoRWidget(scenes.example_12_5(), sketch=True, interactive=False)
    start, end = w.model.translations[0]                  # a feasible translation, from the library
    mid = 0.5 * (start + end)
    d = np.array([np.cos(mid), np.sin(mid)])
    mode = w.model.translation_mode(d)
    w.sign.value, w.mode.value = "0", mode
    w.direction.value = round(float(np.degrees(mid)))
    w.place_button.click()
    w._place(w.view.centre + 2.0 * np.array([-d[1], d[0]]), clicked=True)   # a click: toward that point
    first, second = w.answer()
    assert first["sign"] == second["sign"] == "0" and "point" not in first
    assert np.degrees(np.arccos(np.clip(np.dot(first["direction"], d), -1, 1))) <= 0.5
    assert np.allclose(second["direction"], [-d[1], d[0]], atol=1e-9)
    # drawn as arrows along their directions, near the ring
    arrows = [a for a in w.view.sketch_arrows.items if a.get_visible()]
    assert len(arrows) == 2
    for arrow, item in zip(arrows, (first, second)):
        tail, head = (np.array(p) for p in arrow._posA_posB)
        assert np.allclose((head - tail) / np.hypot(*(head - tail)), item["direction"], atol=1e-9)
    assert "translation toward" in w.sketch_status.value
    # the grader confirms the first (feasible, right mode) and not the second
    graded = w.model.grade(required="signs")["points"]
    assert graded[0]["ok"] and graded[0]["mode_ok"]
    assert graded[1]["ok"] == (w.model.translation_mode(second["direction"]) is not None and mode == w.model.translation_mode(second["direction"]))
    # stored and loaded again, as a notebook's answer cell does
    again = CoRWidget(scenes.example_12_5(), sketch=True, interactive=False, answer=w.answer())
    assert again.answer() == w.answer()
