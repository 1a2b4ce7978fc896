"""The scenes of the chapter's figures: every caption's claim checked with the library, and a gallery."""

import inspect

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.path import Path  # noqa: E402
from scipy.optimize import linprog, nnls  # noqa: E402
from scipy.spatial import ConvexHull  # noqa: E402

import grasping as g  # noqa: E402
from grasping.plotting import draw_scene  # noqa: E402
from grasping.plotting.friction import draw_friction_cone_3d, draw_friction_cones  # noqa: E402
from grasping.plotting.wrenches import draw_force_lines  # noqa: E402
from grasping.scenes import Circle, Polygon, Scene  # noqa: E402
from grasping.scenes import contacts as cs  # noqa: E402
from grasping.scenes import grasps as gs  # noqa: E402

METHODS = ("enumerate", "lp", "hull")
TAN30 = np.tan(np.radians(30))
#: Closure is decided with the library's tolerances (1e-9 on unit quantities), so a boundary found
#: by bisection lands a few 1e-9 away from the exact one; this is how close we require it.
BOUNDARY = 20 * g.tolerances.ZERO


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def closed(points, normals, mu, **kw):
    return bool(g.force_closure(points, normals, mu, **kw))


def fc(scene, **kw):
    return closed(scene.points, scene.normals, scene.mu, **kw)


def threshold(is_closed, lo, hi, steps=50):
    """Bisection for the boundary of a property that is False at lo and True at hi."""
    assert not is_closed(lo) and is_closed(hi)
    for _ in range(steps):
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if is_closed(mid) else (mid, hi)
    return (lo + hi) / 2


def in_cone(F, w):
    """Residual of the best nonnegative combination of F's columns reaching w (0: w is in pos(F))."""
    return nnls(np.asarray(F, dtype=float), np.asarray(w, dtype=float))[1]


def rotate(points, centre, theta):
    c, s = np.cos(theta), np.sin(theta)
    R = np.array([[c, -s], [s, c]])
    P = np.asarray(points, dtype=float) - centre
    return P @ R.T + centre


# --- the gallery: every scene function, every variant ---------------------------------------------

VARIANTS = {
    gs.first_order_grasps: [dict(part=p) for p in "abcdef"],
    gs.two_form_closure_grasps: [dict(side="left"), dict(side="right")],
    gs.wrench_polygons: [dict(part="a"), dict(part="b")],
    gs.triangle_two_fingers: [dict(mu=0.25), dict(mu=1.0)],
    gs.triangle_five_fingers: [dict(), dict(fingers=(1, 5), mu=[1, 0, 0, 0, 0.41])],
    gs.square_five_contacts: [dict(), dict(add_sixth=True)],
    gs.disk_three_contacts: [dict()],
    gs.l_shape_two_contacts: [dict(), dict(height=0.5, mu=(1, 0))],
    gs.square_three_contacts: [dict(), dict(mu=2.0, c=0.1, h=0.9)],
    gs.grasp_abc: [dict(part="a"), dict(part="b"), dict(part="b", beta=20)],
    cs.contact_types: [dict(part=p) for p in "abcde"],
    cs.spatial_friction_cone: [dict(), dict(mu=1.0)],
    cs.two_friction_cones: [dict(), dict(mu=0.0)],
    cs.three_contact_spatial_grasp: [dict(), dict(tilt=(10, 10, 40))],
    cs.cone_plane_cases: [dict(case=c) for c in ("cone", "line", "point")],
}
GALLERY = [(f, kw) for f, kws in VARIANTS.items() for kw in kws]
IDS = [f"{f.__name__}({','.join(f'{k}={v}' for k, v in kw.items())})" for f, kw in GALLERY]




def is_spatial(scene):
    return scene.extras.get("space") == "spatial"


def subset(keep):
    chosen = [(f, kw, i) for (f, kw), i in zip(GALLERY, IDS) if keep(f(**kw))]
    return dict(argvalues=[(f, kw) for f, kw, _ in chosen], ids=[i for *_, i in chosen])


PLANAR_BODIES = subset(lambda s: not is_spatial(s) and bool(s.bodies))
PLANAR = subset(lambda s: not is_spatial(s))
SPATIAL = subset(is_spatial)


def public_scene_functions(module):
    return {getattr(module, n) for n in module.__all__ if n != "all_scenes" and inspect.isfunction(getattr(module, n))}


def test_the_gallery_covers_every_scene_function():
    assert set(VARIANTS) == public_scene_functions(gs) | public_scene_functions(cs)


def test_all_scenes_builds_each_scene_once_with_unique_names():
    scenes = gs.all_scenes() + cs.all_scenes()
    names = [s.name for s in scenes]
    assert len(names) == len(set(names))
    built = {f(**kw).name for f, kw in GALLERY}
    assert set(names) <= built


def fits_body(p, n, shape, tol=1e-9):
    """Is p on the shape's boundary with n a possible inward contact normal there?"""
    if isinstance(shape, Circle):
        c = np.asarray(shape.center, dtype=float)
        return abs(np.linalg.norm(p - c) - shape.radius) < tol and np.allclose(n, (c - p) / shape.radius)
    for ring in [shape.vertices, *shape.holes]:
        V = np.asarray(ring, dtype=float)
        k = len(V)
        for i in range(k):
            a, b = V[i], V[(i + 1) % k]
            if np.linalg.norm(p - a) < tol:        # a vertex: look at both edges meeting there
                prev = V[i - 1]
                d_in, d_out = a - prev, b - a
                m1 = np.array([-d_in[1], d_in[0]]) / np.linalg.norm(d_in)   # inward (ccw) normals
                m2 = np.array([-d_out[1], d_out[0]]) / np.linalg.norm(d_out)
                convex = d_in[0] * d_out[1] - d_in[1] * d_out[0] > 0
                if convex:   # the body stays on the normal's side of the tangent line
                    return n @ (prev - a) >= -tol and n @ (b - a) >= -tol
                return in_cone(np.column_stack([m1, m2]), n) < 1e-9   # a concave corner
            d = b - a
            s = (p - a) @ d / (d @ d)
            if 0 < s < 1 and np.linalg.norm(a + s * d - p) < tol:   # inside an edge: the face normal
                return np.allclose(n, np.array([-d[1], d[0]]) / np.linalg.norm(d))
    return False


@pytest.mark.parametrize("func, kw", GALLERY, ids=IDS)
def test_every_scene_builds_with_a_described_geometry_and_valid_contacts(func, kw):
    s = func(**kw)
    assert isinstance(s, Scene)
    for text in (s.name, s.title, s.figure, s.geometry):
        assert isinstance(text, str) and text.strip()
    assert s.figure.startswith("Figure 12.")
    assert len(s.geometry) > 60                     # a statement of dimensions, not a label
    dims = {len(c.point) for c in s.contacts} | {len(c.normal) for c in s.contacts}
    assert dims <= ({3} if is_spatial(s) else {2})
    for c in s.contacts:
        assert np.all(np.isfinite(c.point)) and np.all(np.isfinite(c.normal))
        assert np.linalg.norm(c.normal) == pytest.approx(1.0)
        assert np.isfinite(c.mu) and c.mu >= 0
        assert c.other == 0 and 1 <= c.body <= max(1, len(s.bodies))
    if s.contacts:
        F = s.wrenches()
        assert F.shape == ((6 if is_spatial(s) else 3), len(s.contacts)) and np.all(np.isfinite(F))


def signed_area(vertices):
    V = np.asarray(vertices, dtype=float)
    x, y = V[:, 0], V[:, 1]
    return 0.5 * float(x @ np.roll(y, -1) - y @ np.roll(x, -1))


@pytest.mark.parametrize("func, kw", **PLANAR_BODIES)
def test_every_planar_contact_sits_on_its_body_with_an_inward_normal(func, kw):
    s = func(**kw)
    for shape in [b.shape for b in s.bodies] + [f.shape for f in s.fingers]:
        if isinstance(shape, Polygon):
            assert signed_area(shape.vertices) > 0             # counterclockwise, as Polygon requires
    for c in s.contacts:
        shape = s.bodies[c.body - 1].shape
        assert fits_body(np.array(c.point), np.array(c.normal), shape), (s.name, c.name)


def test_the_fit_check_rejects_a_wrong_normal_and_an_off_body_point():
    square = Polygon(((0, 0), (1, 0), (1, 1), (0, 1)))
    assert fits_body(np.array([0.5, 0.0]), np.array([0.0, 1.0]), square)
    assert not fits_body(np.array([0.5, 0.0]), np.array([0.0, -1.0]), square)
    assert not fits_body(np.array([0.5, 0.1]), np.array([0.0, 1.0]), square)
    assert not fits_body(np.array([0.0, 0.0]), np.array([-1.0, 1.0]) / np.sqrt(2), square)


@pytest.mark.parametrize("func, kw", **PLANAR)
def test_every_planar_scene_draws_with_its_friction_cones_and_force_lines(func, kw):
    s = func(**kw)
    artists = draw_scene(s)
    assert len(artists) >= len(s.bodies) + len(s.fingers) + 2 * len(s.contacts)
    if not s.contacts:
        return
    _, ax = plt.subplots()
    cones = {a.get_gid(): a for a in draw_friction_cones(s, ax=ax, length=0.5)}
    for i, c in enumerate(s.contacts):
        edges = g.friction_cone_edges(c.normal, c.mu)
        assert (f"cone-{i}" in cones) == (c.mu > 0)
        for k, e in enumerate(edges):
            xy = cones[f"cone-{i}-edge-{k}"].get_xydata()
            assert np.allclose(xy[0], c.point) and np.allclose(xy[1] - xy[0], 0.5 * e)
    F, owner = g.friction_cone_wrenches(s.points, s.normals, s.mu)
    lo, hi = s.points.min(axis=0) - 1, s.points.max(axis=0) + 1    # a window holding every contact
    lines = {a.get_gid(): a for a in draw_force_lines(s, ax=ax, window=(lo[0], hi[0], lo[1], hi[1]))}
    assert len(lines) == 2 * F.shape[1]
    for j in range(F.shape[1]):
        p = s.points[owner[j]]
        xy = lines[f"force-line-{j}"].get_xydata()
        d = (xy[1] - xy[0]) / np.linalg.norm(xy[1] - xy[0])
        assert np.allclose(d, F[1:, j])                       # along the edge force
        r = p - xy[0]
        assert abs(r[0] * d[1] - r[1] * d[0]) < 1e-9          # through the contact point
        assert xy[0, 0] * d[1] - xy[0, 1] * d[0] == pytest.approx(F[0, j])   # the wrench's moment
        tail, head = lines[f"edge-arrow-{j}"]._posA_posB
        assert np.allclose(tail, p) and np.allclose(head, p + 0.6 * F[1:, j])


@pytest.mark.parametrize("func, kw", **SPATIAL)
def test_every_spatial_contact_draws_its_cone_and_pyramid(func, kw):
    s = func(**kw)
    for c in s.contacts:
        fig = plt.figure()
        ax = fig.add_subplot(projection="3d")
        artists = draw_friction_cone_3d(c.normal, c.mu, ax=ax, point=c.point,
                                        plane_normal=s.extras.get("plane_normal"))
        gids = [a.get_gid() for a in artists]
        assert gids[0] == "cone" and ("plane" in gids) == ("plane_normal" in s.extras)
        check_pyramid_edges(artists, c.normal, c.mu, c.point, height=1.0, facets=4, inscribed=True)


def check_pyramid_edges(artists, normal, mu, point, *, height, facets, inscribed):
    n = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
    edges = g.friction_cone_edges(normal, mu, facets=facets, inscribed=inscribed)
    lines = {a.get_gid(): a for a in artists}
    for k, e in enumerate(edges):
        xyz = np.array(lines[f"edge-{k}"].get_data_3d()).T
        assert np.allclose(xyz[0], point)
        d = xyz[1] - xyz[0]
        assert np.allclose(d / np.linalg.norm(d), e)          # the library's edge direction
        assert d @ n == pytest.approx(height)                 # cut at the drawing's height


@pytest.mark.parametrize("facets, inscribed", [(4, True), (4, False), (6, True), (7, False)])
def test_the_3d_pyramid_edges_are_the_librarys_and_lie_on_or_outside_the_cone(facets, inscribed):
    n, mu = np.array([1.0, 2.0, 2.0]) / 3, 0.6
    artists = draw_friction_cone_3d(n, mu, height=2.0, facets=facets,
                                    pyramid="inscribed" if inscribed else "circumscribed")
    check_pyramid_edges(artists, n, mu, (0, 0, 0), height=2.0, facets=facets, inscribed=inscribed)
    rim = np.array({a.get_gid(): a for a in artists}["rim"].get_data_3d()).T[:-1]
    radius = np.linalg.norm(rim - np.outer(rim @ n, n), axis=1)
    expected = mu * 2.0 if inscribed else mu * 2.0 / np.cos(np.pi / facets)
    assert np.allclose(radius, expected)


def test_friction_plots_reject_bad_input():
    with pytest.raises(ValueError, match="scene"):
        draw_friction_cones("not a scene")
    with pytest.raises(ValueError, match="planar"):
        draw_friction_cones(cs.spatial_friction_cone())
    with pytest.raises(ValueError, match="length"):
        draw_friction_cones(cs.two_friction_cones(), length=0)
    with pytest.raises(ValueError, match="contacts"):
        draw_force_lines(cs.two_friction_cones(), contacts=[2])
    with pytest.raises(ValueError, match="planar"):
        draw_force_lines(cs.spatial_friction_cone())
    with pytest.raises(ValueError, match="length"):
        draw_force_lines(cs.two_friction_cones(), length=-1)
    with pytest.raises(ValueError, match="3-D"):
        draw_friction_cone_3d(ax=plt.subplots()[1])
    with pytest.raises(ValueError, match="pyramid"):
        draw_friction_cone_3d(pyramid="both")
    with pytest.raises(ValueError, match="normal"):
        draw_friction_cone_3d(normal=(0, 0, 0))
    with pytest.raises(ValueError, match="mu"):
        draw_friction_cone_3d(mu=-1)


def test_scene_functions_reject_bad_arguments():
    bad = [
        (gs.first_order_grasps, dict(part="g"), "part"),
        (gs.two_form_closure_grasps, dict(side="middle"), "side"),
        (gs.triangle_two_fingers, dict(mu=-0.1), "mu"),
        (gs.triangle_five_fingers, dict(fingers=(1, 1)), "fingers"),
        (gs.triangle_five_fingers, dict(fingers=(6,)), "fingers"),
        (gs.triangle_five_fingers, dict(mu=[1, 2]), "mu"),
        (gs.l_shape_two_contacts, dict(height=3.0), "height"),
        (gs.l_shape_two_contacts, dict(mu=(1, -1)), "mu"),
        (gs.square_three_contacts, dict(c=1.2), "c"),
        (gs.square_three_contacts, dict(h=float("nan")), "h"),
        (gs.grasp_abc, dict(part="b", beta=90), "beta"),
        (cs.contact_types, dict(part="f"), "part"),
        (cs.spatial_friction_cone, dict(mu=float("inf")), "mu"),
        (cs.three_contact_spatial_grasp, dict(tilt=(10, 95, 10)), "tilt"),
        (cs.cone_plane_cases, dict(case="circle"), "case"),
        (cs.cone_plane_cases, dict(case="point", mu=2.0), "mu"),
    ]
    for func, kw, word in bad:
        with pytest.raises(ValueError, match=word):
            func(**kw)


# --- Figure 12.6: contact types ----------------------------------------------------------------------

def test_figure_12_6_vertex_contacts_take_their_normals_from_the_faces():
    assert np.array_equal(cs.contact_types("a").wrenches(), [[0], [0], [1]])
    s = cs.contact_types("b")
    notch = np.array(s.fingers[0].shape.vertices)
    faces = [notch[4] - notch[3], notch[5] - notch[4]]           # the two faces meeting at (0, 0)
    for c, face in zip(s.contacts, faces):
        assert np.allclose(c.point, notch[4])
        assert c.normal @ face == pytest.approx(0, abs=1e-12)    # perpendicular to its own face
    assert not cs.contact_types("e").contacts and "normal" in cs.contact_types("e").extras["degenerate"]


def test_figure_12_6c_a_line_contact_equals_its_two_end_contacts():
    s = cs.contact_types("c")
    F = s.wrenches()
    for x in np.linspace(-0.6, 0.6, 13):                    # every point along the line
        assert in_cone(F, g.contact_wrench([x, 0.0], [0, 1])) < 1e-12
    assert in_cone(F[:, :1], F[:, 1]) > 0.1                 # and both ends are needed


def test_figure_12_6d_a_plane_contact_equals_the_corners_of_its_convex_hull():
    s = cs.contact_types("d")
    F = s.wrenches()
    footprint = Path(s.extras["footprint"] + (s.extras["footprint"][0],))
    grid = [(x, y) for x in np.linspace(0, 2, 9) for y in np.linspace(0, 2, 9)
            if footprint.contains_point((x, y), radius=1e-9) or footprint.contains_point((x, y), radius=-1e-9)]
    assert (1.0, 1.0) in grid and len(grid) > 30
    for x, y in grid:                                        # the inner corner (1, 1) included
        assert in_cone(F, g.contact_wrench([x, y, 0], [0, 0, 1])) < 1e-10
    for k in range(F.shape[1]):                              # no hull corner is redundant
        assert in_cone(np.delete(F, k, axis=1), F[:, k]) > 1e-3


# --- Figure 12.14: first-order form closure and what it misses ----------------------------------------

@pytest.mark.parametrize("method", METHODS)
def test_figure_12_14a_four_fingers_give_form_closure(method):
    F = gs.first_order_grasps("a").wrenches()
    assert g.form_closure(F, method=method)
    k = g.closure_lp_weights(F)
    assert np.all(k >= 1 - 1e-9) and np.allclose(F @ k, 0, atol=1e-9)


def test_figure_12_14bc_first_order_lets_both_triangles_spin_about_the_centre_only():
    Fb, Fc = gs.first_order_grasps("b").wrenches(), gs.first_order_grasps("c").wrenches()
    assert np.allclose(Fb, Fc)                               # identical first-order analysis
    assert not g.form_closure(Fb)
    assert np.linalg.matrix_rank(Fb) == 2
    _, sv, Vt = np.linalg.svd(Fb.T)
    assert np.allclose(np.abs(Vt[-1]), [1, 0, 0])            # F^T V = 0 only for spinning
    k = g.closure_lp_weights(Fb)                             # F k = 0 with k > 0: any feasible V
    assert k is not None and np.allclose(Fb @ k, 0, atol=1e-9)   # has F^T V = 0, so it spins
    for w in (1, -1):
        assert np.allclose(Fb.T @ [w, 0, 0], 0)


def test_figure_12_14b_second_order_spinning_drives_the_edges_into_the_fingertips():
    s = gs.first_order_grasps("b")
    tri = np.array(s.bodies[0].shape.vertices)
    for theta in (0.05, -0.05):
        turned = Path(rotate(tri, (0, 0), theta))
        for c in s.contacts:
            assert turned.contains_point(c.point)           # the tip is now inside the body


def test_figure_12_14c_second_order_spinning_lifts_the_corners_off_the_pads():
    s = gs.first_order_grasps("c")
    tri = np.array(s.bodies[0].shape.vertices)
    for theta in (0.05, -0.05):
        turned = rotate(tri, (0, 0), theta)
        for c in s.contacts:                                 # pad: the half-plane out beyond the corner
            out = -np.array(c.normal)
            assert np.all(turned @ out < out @ c.point - 1e-4)


def test_figures_12_14def_share_one_first_order_analysis_rotation_about_the_vertical_line():
    Fs = [gs.first_order_grasps(p).wrenches() for p in "def"]
    assert np.allclose(Fs[0], Fs[1]) and np.allclose(Fs[0], Fs[2])
    F = Fs[0]
    assert not g.form_closure(F) and np.linalg.matrix_rank(F) == 1   # two opposed normals on one line
    for c in np.linspace(-3, 3, 13):                         # CoR (0, c): V = (1, c, 0)
        assert np.allclose(F.T @ [1, c, 0], 0) and np.allclose(F.T @ [-1, -c, 0], 0)
    assert np.any(F.T @ [1, 0, 0.1] < 0) and np.any(F.T @ [1, 0, -0.1] < 0)   # CoR off the line


def test_figure_12_14d_second_order_blocks_only_centres_near_the_contacts():
    s = gs.first_order_grasps("d")
    rho, r_f = s.extras["curvature_radius"], s.extras["finger_tip_radius"]

    def penetrates(c, theta):
        for p, sign in (((0, 1), 1), ((0, -1), -1)):
            cap = np.array([0, sign * (1 - rho)])          # centre of curvature of the body's end
            tip = np.array([0, sign * (1 + r_f)])          # centre of the fingertip
            if np.linalg.norm(rotate([cap], (0, c), theta)[0] - tip) < rho + r_f - 1e-12:
                return True
        return False

    for c in (-5, -1.2, -0.5, 0, 0.5, 0.9, 1.2, 5):
        assert not penetrates(c, 0.05) and not penetrates(c, -0.05)
    assert penetrates(0.99, 0.05) and penetrates(-1.02, -0.05)


def test_figure_12_14e_second_order_allows_only_centres_between_the_contacts():
    s = gs.first_order_grasps("e")
    rhombus = np.array(s.bodies[0].shape.vertices)
    def fits(c, theta):
        return np.all(np.abs(rotate(rhombus, (0, c), theta)[:, 1]) <= 1 + 1e-12)
    for c in (-0.9, -0.3, 0.0, 0.6, 0.95):
        assert fits(c, 0.05) and fits(c, -0.05)
    for c in (-3, -1.5, 1.2, 4):
        assert not fits(c, 0.05) and not fits(c, -0.05)


def test_figure_12_14f_second_order_no_motion_is_possible():
    s = gs.first_order_grasps("f")
    (top_c, rho), (bottom_c, _) = s.extras["dimples"]
    r_f = s.extras["finger_radius"]
    tips = [np.array(f.shape.center) for f in s.fingers]
    assert [abs(np.linalg.norm(t - np.array(d)) - (rho - r_f)) < 1e-12 for t, d in zip(tips, (top_c, bottom_c))] \
        == [True, True]                                      # each tip sits snugly in its dimple

    def penetrated(moved_dimples):
        # a tip pokes into the body when it is no longer inside its dimple's circle
        return [np.linalg.norm(t - d) > rho - r_f + 1e-12 for t, d in zip(tips, moved_dimples)]

    dimples = np.array([top_c, bottom_c])
    for c in np.linspace(-3, 3, 121):
        for theta in (0.05, -0.05):
            assert any(penetrated(rotate(dimples, (0, c), theta)))
    assert penetrated(rotate(dimples, (0, 1.2), 0.05)) == [False, True]   # fine at the top only
    for dx in (0.01, -0.01):
        assert all(penetrated(dimples + [dx, 0]))


# --- Figure 12.16: which form-closure grasp is better -------------------------------------------------

def zonotope_quality(F):
    """Distance from the origin to the nearest facet of CF, from the hull of all 2^j vertex sums."""
    j = F.shape[1]
    corners = np.array([[(m >> i) & 1 for i in range(j)] for m in range(2**j)], dtype=float)
    hull = ConvexHull(corners @ F.T)
    return float(np.min(-hull.equations[:, -1]))


def moment_range(F):
    """The pure moments CF can resist: min and max of m with F f = (m, 0, 0), 0 <= f <= 1."""
    j = F.shape[1]
    A = np.hstack([F, -np.array([[1.0], [0.0], [0.0]])])
    out = []
    for sign in (1, -1):
        res = linprog(np.r_[np.zeros(j), -sign], A_eq=A, b_eq=np.zeros(3),
                      bounds=[(0, 1)] * j + [(None, None)], method="highs")
        out.append(res.x[-1])
    return out[1], out[0]


def test_figure_12_16_both_grasps_close_and_the_left_one_is_better():
    left, right = (gs.two_form_closure_grasps(s) for s in ("left", "right"))
    Fl, Fr = left.wrenches(), right.wrenches()
    assert g.form_closure(Fl) and g.form_closure(Fr)
    ql, qr = (g.grasp_quality(F, origin=(0, 0), f_max=1.0) for F in (Fl, Fr))
    assert ql > qr > 0
    assert ql == pytest.approx(zonotope_quality(Fl)) and qr == pytest.approx(zonotope_quality(Fr))
    # the text's reason: with equal force limits the left grasp resists larger moments about the
    # centre; by hand, fingers 1 and 2 give +2a together and fingers 3 and 4 give -2b
    assert moment_range(Fl) == pytest.approx((-2.4, 1.6)) and left.extras["moment_range"] == pytest.approx((-2.4, 1.6))
    assert moment_range(Fr) == pytest.approx((-0.6, 0.4)) and right.extras["moment_range"] == pytest.approx((-0.6, 0.4))


# --- Figure 12.17: wrench polygons --------------------------------------------------------------------

@pytest.mark.parametrize("part, radius", [("a", np.sqrt(2) / 2), ("b", np.sqrt(3) / 2)])
def test_figure_12_17_inscribed_ball_of_the_wrench_polygon(part, radius):
    s = gs.wrench_polygons(part)
    W = np.asarray(s.extras["wrenches"])
    assert np.allclose(np.linalg.norm(W, axis=1), 1)
    hull = ConvexHull(np.array([[(m >> i) & 1 for i in range(3)] for m in range(8)]) @ W)
    d = float(np.min(-hull.equations[:, -1]))
    assert d == pytest.approx(radius) and s.extras["inscribed_radius"] == pytest.approx(radius)


def test_figure_12_17b_spreads_the_wrenches_for_a_larger_ball():
    assert gs.wrench_polygons("b").extras["inscribed_radius"] > gs.wrench_polygons("a").extras["inscribed_radius"]


# --- Figure 12.18: the spatial friction cone ----------------------------------------------------------

def test_figure_12_18_inscribed_pyramid_edges_are_the_books():
    for mu in (0.5, 1.0):
        s = cs.spatial_friction_cone(mu)
        book = np.array([(mu, 0, 1), (-mu, 0, 1), (0, mu, 1), (0, -mu, 1)], dtype=float)
        assert np.allclose(s.extras["pyramid_edges"], book)
        edges = g.friction_cone_edges(s.normals[0], mu)
        unit = book / np.linalg.norm(book, axis=1, keepdims=True)
        assert sorted(map(tuple, np.round(edges, 12))) == sorted(map(tuple, np.round(unit, 12)))
        assert np.allclose(np.hypot(edges[:, 0], edges[:, 1]), mu * edges[:, 2])   # on the cone


def test_figure_12_18_the_inscribed_pyramid_underestimates_and_the_circumscribed_overestimates():
    mu = 0.5
    inscribed = g.friction_cone_edges([0, 0, 1], mu).T
    circumscribed = g.friction_cone_edges([0, 0, 1], mu, inscribed=False).T
    on_cone = np.array([mu * np.cos(np.pi / 4), mu * np.sin(np.pi / 4), 1.0])   # between two edges
    assert in_cone(inscribed, on_cone) > 1e-3
    assert in_cone(circumscribed, on_cone) < 1e-12
    assert np.allclose(np.sort(np.abs(circumscribed[:2]).max(axis=0)), np.sqrt(2) * mu / np.sqrt(1 + 2 * mu**2))


# --- Figure 12.19: wrench cones -----------------------------------------------------------------------

def test_figure_12_19_one_contacts_wrench_cone_and_the_composite_cone():
    mu = 0.5
    s = cs.two_friction_cones(mu)
    F, owner = g.friction_cone_wrenches(s.points, s.normals, s.mu)
    c = np.sqrt(1 + mu**2)
    # contact 1 at (1, 0), normal up: edges (+-mu, 1)/c, moments p_x f_y = 1/c
    assert np.allclose(F[:, owner == 0], np.array([[1, 1], [-mu, mu], [1, 1]]) / c)
    for k in (0, 1):
        assert np.arccos(F[1:, k] @ s.normals[0]) == pytest.approx(g.friction_angle(mu))
    r = g.force_closure(s.points, s.normals, s.mu)
    assert not r and np.all(F.T @ r.twist >= -1e-12)          # a proper cone, with a witness
    assert np.linalg.matrix_rank(F) == 3


# --- Figure 12.22: two fingers on a triangle ------------------------------------------------------------

def test_figure_12_22_force_closure_needs_mu_above_tan_30():
    a, b = gs.triangle_two_fingers(0.25), gs.triangle_two_fingers(1.0)
    assert not fc(a) and fc(b)
    p1, p2 = a.points
    sight = (p2 - p1) / np.linalg.norm(p2 - p1)
    assert np.degrees(np.arccos(sight @ a.normals[0])) == pytest.approx(30)
    assert np.degrees(np.arccos(-sight @ a.normals[1])) == pytest.approx(30)
    mu_star = threshold(lambda mu: fc(gs.triangle_two_fingers(mu)), 0.25, 1.0)
    assert mu_star == pytest.approx(TAN30, abs=BOUNDARY)


def test_figure_12_22a_has_a_consistently_labelled_region():
    s = gs.triangle_two_fingers(0.25)
    r = g.force_closure(s.points, s.normals, s.mu)
    w, vx, vy = r.twist
    assert abs(w) > 1e-6
    q = np.array([-vy / w, vx / w])                         # the witness's CoR
    moments = r.F[0] - (q[0] * r.F[2] - q[1] * r.F[1])      # every edge wrench's moment about q
    assert np.all(moments * np.sign(w) >= -1e-9)            # one sign: a label there is consistent


def test_figure_12_22_threshold_agrees_with_the_min_friction_module():
    friction_needed = pytest.importorskip("grasping.friction_needed")
    s = gs.triangle_two_fingers()
    assert friction_needed.min_friction_for_force_closure(s.points, s.normals) == pytest.approx(TAN30, abs=1e-9)


# --- Figure 12.29: five fingers on a triangle -----------------------------------------------------------

def test_figure_12_29_the_captions_angles():
    s = gs.triangle_five_fingers()
    V = np.array(s.bodies[0].shape.vertices)
    hyp = V[2] - V[1]
    assert np.degrees(np.arccos(abs(hyp[1]) / np.linalg.norm(hyp))) == pytest.approx(45)
    n5 = s.normals[4]
    assert np.degrees(np.arccos(-n5[1])) == pytest.approx(22.5)
    # a friction angle of 22.5 degrees (Exercise 12.13) puts contact 5's cone edges along the two
    # sides meeting at its corner: the vertical leg and the hypotenuse
    e = g.friction_cone_edges(n5, np.tan(np.radians(22.5)))
    legs = [(v - V[2]) / np.linalg.norm(v - V[2]) for v in (V[0], V[1])]
    assert sorted(map(tuple, np.round(e, 12))) == sorted(map(tuple, np.round(legs, 12)))


@pytest.mark.parametrize("method", METHODS)
def test_figure_12_29_five_fingers_give_first_order_form_closure(method):
    F = gs.triangle_five_fingers().wrenches()
    assert g.form_closure(F, method=method)
    assert fc(gs.triangle_five_fingers())                  # and so force closure


def test_exercise_12_5_which_four_fingers_still_close():
    subsets = [(1, 2, 3, 4), (1, 2, 3, 5), (1, 2, 4, 5), (1, 3, 4, 5), (2, 3, 4, 5)]
    decided = {m: {k for k in subsets if g.form_closure(gs.triangle_five_fingers(k).wrenches(), method=m)}
               for m in METHODS}
    assert decided["enumerate"] == decided["lp"] == decided["hull"] == {(1, 2, 3, 4), (1, 2, 4, 5)}
    # by hand: without finger 4 no normal points left, so sliding to the right is free
    F = gs.triangle_five_fingers((1, 2, 3, 5)).wrenches()
    assert np.all(F.T @ [0, 1, 0] >= 0)
    for k in set(subsets) - decided["lp"]:
        r = g.form_closure(gs.triangle_five_fingers(k).wrenches())
        assert np.all(r.F.T @ r.twist >= -1e-12)


@pytest.mark.parametrize("fingers", [(1,), (1, 2), (2, 3), (1, 5), (1, 2, 3), (1, 2, 4), (1, 3, 5)])
def test_exercises_12_6_to_12_12_subsets_build_and_cannot_close(fingers):
    s = gs.triangle_five_fingers(fingers)
    assert [c.name for c in s.contacts] == [str(k) for k in fingers]
    assert not g.form_closure(s.wrenches())                # fewer than four contacts (Theorem 12.6)


# --- Figure 12.30: a square, five frictionless contacts -------------------------------------------------

def boundary_contacts(step=0.25):
    ts = np.arange(step, 4, step)
    return ([((x, 0.0), (0, 1)) for x in ts] + [((x, 4.0), (0, -1)) for x in ts]
            + [((0.0, y), (1, 0)) for y in ts] + [((4.0, y), (-1, 0)) for y in ts])


def test_figure_12_30_five_contacts_are_not_in_force_closure():
    F = gs.square_five_contacts().wrenches()
    r = g.form_closure(F)
    assert not r and np.linalg.matrix_rank(F) == 3
    assert np.all(F.T @ r.twist >= -1e-12)
    for c in (1, 2, 3):                                     # by hand: ccw rotation about (1, c)
        assert np.all(F.T @ [1, c, -1] >= -1e-12)
    assert np.any(F.T @ [1, 3.1, -1] < 0) and np.any(F.T @ [1, 0.9, -1] < 0)


def test_exercise_12_15b_where_a_sixth_contact_closes_the_grasp():
    F = gs.square_five_contacts().wrenches()
    found = {p for p, n in boundary_contacts() if g.form_closure(np.column_stack([F, g.contact_wrench(p, n)]))}
    # by hand: the sixth contact must block both end rotations, about (1, 1) and (1, 3)
    expected = {p for p, n in boundary_contacts()
                if (p[1] == 0 and p[0] < 1) or (p[1] == 4 and p[0] > 1)
                or (p[0] == 4 and p[1] < 1) or (p[0] == 0 and p[1] > 3)}
    assert found == expected and len(found) == 20
    s = gs.square_five_contacts(add_sixth=True)
    assert s.contacts[-1].point in expected
    for method in METHODS:
        assert g.form_closure(s.wrenches(), method=method)


# --- Figure 12.31: a disk ----------------------------------------------------------------------------

def test_figure_12_31_a_disk_is_never_in_closure_without_friction():
    s = gs.disk_three_contacts()
    F = s.wrenches()
    assert not g.form_closure(F) and not fc(s)
    assert np.allclose(F.T @ [1, 0, 0], 0)                  # spinning is free
    k = g.closure_lp_weights(F)                             # but the forces balance with k > 0,
    assert k is not None and np.allclose(F @ k, 0, atol=1e-9)   # so translations are blocked
    # Exercise 12.16: extra frictionless contacts never help, every normal meets the centre
    angles = np.random.default_rng(0).uniform(0, 2 * np.pi, 12)
    P = np.vstack([s.points, np.column_stack([np.cos(angles), np.sin(angles)])])
    more = g.contact_wrenches(P, -P)
    assert not g.form_closure(more) and np.linalg.matrix_rank(more) == 2


# --- Figure 12.32: an L-shaped body -------------------------------------------------------------------

def test_exercise_12_17ab_at_the_figures_height():
    assert fc(gs.l_shape_two_contacts(mu=(1, 1)))           # (a)
    assert not fc(gs.l_shape_two_contacts(mu=(1, 0)))       # (b)


def test_exercise_12_17c_the_heights_that_give_force_closure():
    heights = np.arange(0.125, 3, 0.125)
    frictionless_2 = [fc(gs.l_shape_two_contacts(h, mu=(1, 0))) for h in heights]
    frictional_2 = [fc(gs.l_shape_two_contacts(h, mu=(1, 1))) for h in heights]
    # by hand (the scene's geometry): 0 < h < 1 with contact 2 frictionless, 0 < h < 2 with friction
    assert frictionless_2 == [bool(h < 1) for h in heights]
    assert frictional_2 == [bool(h < 2) for h in heights]
    h_star = threshold(lambda h: not fc(gs.l_shape_two_contacts(h, mu=(1, 0))), 0.5, 1.5)
    assert h_star == pytest.approx(1.0, abs=BOUNDARY)


# --- Figure 12.33: a square with one frictional contact -----------------------------------------------

def test_exercise_12_18_force_closure_iff_mu_above_one():
    mus = np.round(np.arange(0.0, 2.0001, 0.01), 2)
    closing = [mu for mu in mus if fc(gs.square_three_contacts(mu))]
    assert closing[0] == pytest.approx(1.01) and closing == list(mus[mus > 1.0])   # a scan: mu > 1
    mu_star = threshold(lambda mu: fc(gs.square_three_contacts(mu)), 0.5, 1.5)
    assert mu_star == pytest.approx(1.0, abs=BOUNDARY)          # by hand: (1 - 2c)/h = 1


@pytest.mark.parametrize("c, h", [(0.1, 0.8), (0.2, 0.3), (0.4, 0.5)])
def test_figure_12_33_threshold_formula_for_other_dimensions(c, h):
    expected = (1 - 2 * c) / h
    mu_star = threshold(lambda mu: fc(gs.square_three_contacts(mu, c=c, h=h)), expected / 2, expected * 2)
    assert mu_star == pytest.approx(expected, abs=BOUNDARY)


def test_figure_12_33_never_closes_with_c_past_the_middle():
    assert not fc(gs.square_three_contacts(100.0, c=0.6, h=0.5))


# --- Figure 12.34: contacts A, B, C --------------------------------------------------------------------

def test_exercise_12_19a_force_closure_needs_contact_c():
    s = gs.grasp_abc("a")
    for method in METHODS:
        assert bool(g.force_closure(s.points, s.normals, s.mu, method=method))
    assert not closed(s.points[:2], s.normals[:2], s.mu[:2])    # A and B alone cannot
    sight = (s.points[1] - s.points[0]) / np.linalg.norm(s.points[1] - s.points[0])
    assert np.degrees(np.arccos(sight @ s.normals[0])) > 45     # ... they do not see each other


def test_exercise_12_19b_the_half_angle_beta_must_exceed_atan_two_thirds():
    beta_star = np.degrees(np.arctan(2 / 3))
    assert not fc(gs.grasp_abc("b", beta=beta_star - 0.01)) and fc(gs.grasp_abc("b", beta=beta_star + 0.01))
    found = threshold(lambda b: fc(gs.grasp_abc("b", beta=b)), 10.0, 60.0)
    assert np.radians(found) == pytest.approx(np.radians(beta_star), abs=BOUNDARY)


# --- Figures 12.23 and 12.24: three spatial contacts, and cones meeting a plane -------------------------

def section_half_angle(n, mu, plane_normal=(0, 0, 1), samples=200001):
    """By sampling: the half-width (radians) of the in-plane directions inside the cone, or None."""
    nu = np.asarray(plane_normal, dtype=float)
    axis = n - (n @ nu) * nu
    axis /= np.linalg.norm(axis)
    side = np.cross(nu, axis)
    phi = np.linspace(-np.pi, np.pi, samples)
    d = np.outer(np.cos(phi), axis) + np.outer(np.sin(phi), side)
    inside = d @ n >= np.cos(np.arctan(mu)) - 1e-15
    return float(np.abs(phi[inside]).max()) if inside.any() else None


def test_figure_12_24_the_three_sections_of_a_cone_by_a_plane():
    mu = 0.5
    alpha = np.arctan(mu)
    cone, line, point = (cs.cone_plane_cases(c, mu) for c in ("cone", "line", "point"))
    gamma = cone.extras["gamma"]
    beta = section_half_angle(cone.normals[0], mu)
    assert beta == pytest.approx(np.arccos(np.cos(alpha) / np.cos(gamma)), abs=1e-4)   # cos a = cos g cos b
    assert section_half_angle(line.normals[0], mu) == pytest.approx(0, abs=1e-4)   # one direction
    assert np.max(np.abs(line.normals[0][:2])) == pytest.approx(np.cos(alpha))
    assert section_half_angle(point.normals[0], mu) is None                        # only the apex


def test_figure_12_24_sections_agree_with_the_three_contacts_module():
    three = pytest.importorskip("grasping.three_contacts")
    for case in ("cone", "line", "point"):
        s = cs.cone_plane_cases(case)
        assert three.friction_cone_section(s.normals[0], s.mu[0], s.extras["plane_normal"])[0] == case


def test_figure_12_23_theorem_12_8_spatial_closure_matches_planar_closure_in_s():
    mu = 0.5
    s = cs.three_contact_spatial_grasp(mu)
    assert fc(s, facets=8)                 # inscribed pyramids underestimate, so the real cones close too
    # the planar problem in S: cone sections, in-plane axes, planar friction tan(beta)
    axes2d, mu2d = [], []
    for n in s.normals:
        beta = section_half_angle(n, mu)
        assert beta is not None
        axes2d.append(n[:2] / np.linalg.norm(n[:2]))
        mu2d.append(np.tan(beta))
    assert closed(s.points[:, :2], axes2d, mu2d)


def test_figure_12_23_a_cone_meeting_s_only_at_its_apex_loses_closure():
    s = cs.three_contact_spatial_grasp(0.5, tilt=(10, 10, 40))
    assert section_half_angle(s.normals[2], 0.5) is None
    assert not fc(s, facets=16, inscribed=False)   # circumscribed pyramids overestimate: the cones fail too


def test_figure_12_23_agrees_with_the_three_contacts_module():
    three = pytest.importorskip("grasping.three_contacts")
    for tilt, expected in ((10, True), ((10, 10, 40), False)):
        s = cs.three_contact_spatial_grasp(0.5, tilt=tilt)
        assert bool(three.three_contact_force_closure(s.points, s.normals, s.mu)) is expected


@pytest.mark.parametrize("make", ["triangle_finger", "disk_finger"])
def test_fingers_refuse_bad_geometry_by_name(make):
    from grasping import scenes

    f = getattr(scenes, make)
    with pytest.raises(ValueError, match="normal"):
        f((0.0, 0.0), (0.0, 0.0))
    with pytest.raises(ValueError, match="point"):
        f((0.0, float("nan")), (0.0, 1.0))
    with pytest.raises(ValueError, match="size|radius"):
        f((0.0, 0.0), (0.0, 1.0), -1.0)
