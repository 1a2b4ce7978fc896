"""Drawing CoR regions, wrenches and moment labels: what is drawn is what was computed."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from grasping.cor import CoR, cor_mode_cells, cor_region, cor_region_of_twists  # noqa: E402
from grasping.moment_labels import moment_label_regions, wrench_arrow  # noqa: E402
from grasping.plotting.cor import draw_cor, draw_cor_region, draw_ring, ring_geometry  # noqa: E402
from grasping.plotting.scene import draw_scene  # noqa: E402
from grasping.plotting.wrenches import draw_force_lines, draw_moment_labels, draw_wrench  # noqa: E402
from grasping.scenes import graphical as sc  # noqa: E402


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def by_gid(artists, gid):
    return [a for a in artists if a.get_gid() == gid]


def drawn_points(artist):
    """Vertices of a drawn polygon (closing vertex dropped) or of a drawn line or dot."""
    if isinstance(artist, Polygon):
        xy = artist.get_xy()
        return xy[:-1] if len(xy) > 1 and np.allclose(xy[0], xy[-1]) else xy
    assert isinstance(artist, Line2D)
    return np.asarray(artist.get_xydata())


def arrow_ends(arrow):
    (a, b) = arrow._posA_posB
    return np.array(a), np.array(b)


def check_region_drawing(artists, region, gid):
    drawn = by_gid(artists, gid)
    if region.polygon.shape[0] == 0:
        assert drawn == []
    else:
        assert len(drawn) == 1
        assert np.allclose(drawn_points(drawn[0]), region.polygon)


# --- CoR regions -----------------------------------------------------------------------------------

@pytest.mark.parametrize("scene", [sc.example_12_5(), sc.figure_12_11(), sc.figure_12_13("middle"),
                                   sc.figure_12_13("right")], ids=lambda s: s.name)
def test_drawn_cor_polygons_are_the_computed_regions(scene):
    r = cor_region(scene.wrenches(), window=(-3, 5, -3, 5))
    fig, ax = plt.subplots()
    draw_scene(scene, ax)
    artists = draw_cor_region(r, ax)
    check_region_drawing(artists, r.plus, "cor-plus")
    check_region_drawing(artists, r.minus, "cor-minus")
    fig.canvas.draw()


@pytest.mark.parametrize("part", ["a", "b", "c", "d"])
def test_figure_12_10_drawings_follow_the_regions_degenerate_or_not(part):
    s = sc.figure_12_10(part)
    r = cor_region_of_twists(s.extras["twists"], window=(-4, 4, -4, 4))
    artists = draw_cor_region(r)
    check_region_drawing(artists, r.plus, "cor-plus")
    check_region_drawing(artists, r.minus, "cor-minus")
    if part in ("a", "b"):                           # segments and rays are drawn as lines
        assert isinstance(by_gid(artists, "cor-plus")[0], Line2D)
    for p, sign in s.extras["cors"]:
        dot = by_gid(draw_cor(CoR(p, sign=sign), artists[0].axes), "cor")[0]
        assert np.allclose(dot.get_xydata(), [p])


def test_both_set_is_drawn_along_the_contact_normal():
    r = cor_region(sc.figure_12_11().wrenches(), window=(-2, 2, -2, 2))
    line = by_gid(draw_cor_region(r), "cor-both")[0]
    assert np.allclose(line.get_xdata(), 0) and np.allclose(sorted(line.get_ydata()), [-2, 2])


def test_ring_lights_each_translation_arc_where_the_regions_reach_infinity():
    s = sc.example_12_5()
    r = cor_region(s.wrenches(), window=(-4, 6, -4, 6))
    artists = draw_cor_region(r)
    lit = by_gid(artists, "ring-arc")
    assert len(lit) == 2 * len(r.translations) == 2
    centre, radius = ring_geometry(r.window)
    angles = []
    for arc in lit:
        xy = arc.get_xydata() - centre
        assert np.allclose(np.hypot(xy[:, 0], xy[:, 1]), radius)
        angles.append(np.degrees(np.arctan2(xy[[0, -1], 1], xy[[0, -1], 0])) % 360)
    # translations 135..180 deg: lit at 225..270 (the '+' side) and 45..90 (the '-' side)
    assert sorted(np.round(np.concatenate(angles), 6).tolist()) == [45, 90, 225, 270]
    assert len(by_gid(artists, "ring")) == 1


def test_mode_labels_are_written_in_every_cell_inside_the_window():
    s = sc.example_12_5()
    window = (-4, 6, -4, 6)
    cells = cor_mode_cells(s.points, s.normals, window=window)
    r = cor_region(s.wrenches(), window=window)
    artists = draw_cor_region(r, cells=cells)
    texts = [a.get_text() for a in artists if a.get_gid() and a.get_gid().startswith("mode-")]
    shown = [c for c in cells if c.kind != "zero" and (c.kind in ("arc", "direction") or c.geometry.shape[0])]
    assert sorted(texts) == sorted(c.mode for c in shown)
    assert "SrBSr" in texts


def test_cor_drawings_make_their_own_axes_and_refuse_wrong_input():
    r = cor_region(sc.figure_12_11().wrenches())
    artists = draw_cor_region(r, ring=False)
    assert artists and artists[0].axes is not None
    assert artists[0].axes.get_xlim() == pytest.approx(r.window[:2])
    with pytest.raises(ValueError, match="region"):
        draw_cor_region(r.plus)
    with pytest.raises(ValueError, match="window"):
        draw_cor(CoR(direction=(1, 0), sign="0"))
    with pytest.raises(ValueError, match="cells"):
        draw_cor_region(r, cells=[1])
    assert draw_ring([(0.0, np.pi)], (-1, 1, -1, 1))


# --- wrenches and moment labels --------------------------------------------------------------------

def test_figure_12_20_arrow_is_drawn_from_base_to_head():
    s = sc.figure_12_20()
    artists = draw_wrench(s.extras["wrench"], line=True, window=(-1, 3, -1, 3))
    base, head = arrow_ends(by_gid(artists, "wrench-arrow")[0])
    assert np.allclose(base, [1, 0.5]) and np.allclose(head, [0, 2.5])
    line = by_gid(artists, "force-line")[0].get_xydata()
    d = line[1] - line[0]
    assert abs(d[0] * 2 - d[1] * -1) < 1e-9          # along f = (-1, 2)
    shifted = arrow_ends(by_gid(draw_wrench(s.extras["wrench"], shift=-1.0), "wrench-arrow")[0])
    assert np.allclose(shifted[1], base)              # slid back by one arrow length
    with pytest.raises(ValueError, match="pure moment"):
        draw_wrench([1, 0, 0])


def test_force_lines_are_the_friction_cone_edges_from_the_contacts():
    s = sc.figure_12_21("d")
    artists = draw_force_lines(s, window=(-3, 1, -3, 3))
    F = s.extras["wrenches"]                       # the scene's own wrenches: 2 friction edges + 2 normals
    assert F.shape[1] == 4
    for j, w in enumerate(F.T):                   # gids carry the column of friction_cone_wrenches
        (arrow,) = by_gid(artists, f"edge-arrow-{j}")
        a, b = arrow_ends(arrow)
        f = (b - a) / np.linalg.norm(b - a)
        assert np.allclose(f, w[1:] / np.linalg.norm(w[1:]))
        assert a[0] * f[1] - a[1] * f[0] == pytest.approx(w[0] / np.linalg.norm(w[1:]))   # on the wrench's line
        assert len(by_gid(artists, f"force-line-{j}")) == 1
    assert sum(a.get_gid().startswith("force-line-") for a in artists) == 4
    with pytest.raises(ValueError, match="scene"):
        draw_force_lines(F)


def test_force_lines_of_selected_contacts_keep_their_column_numbers():
    s = sc.figure_12_21("d")                       # contact 0 owns columns 0 and 1, contact 2 column 3
    gids = {a.get_gid() for a in draw_force_lines(s, window=(-3, 1, -3, 3), contacts=[0, 2])}
    assert gids == {"edge-arrow-0", "edge-arrow-1", "edge-arrow-3", "force-line-0", "force-line-1", "force-line-3"}
    assert all(a.get_gid().startswith("edge-arrow-") for a in draw_force_lines(s, lines=False))
    # on empty axes the default window surrounds the contacts, so every line of force shows
    artists = draw_force_lines(s)
    assert sum(a.get_gid().startswith("force-line-") for a in artists) == 4
    x0, x1 = artists[0].axes.get_xlim()
    assert x0 < s.points[:, 0].min() and x1 > s.points[:, 0].max()


@pytest.mark.parametrize("part", ["a", "b", "c", "d"])
def test_drawn_moment_label_regions_are_the_computed_ones(part):
    s = sc.figure_12_21(part)
    r = moment_label_regions(s.extras["wrenches"], window=(-3, 1, -3, 3))
    fig, ax = plt.subplots()
    draw_scene(s, ax)
    artists = draw_moment_labels(r, ax)
    check_region_drawing(artists, r.plus, "ml-plus")
    check_region_drawing(artists, r.minus, "ml-minus")
    arrows = by_gid(artists, "wrench-arrow")
    assert len(arrows) == r.F.shape[1]
    for arrow, w in zip(arrows, r.F.T):
        assert np.allclose(arrow_ends(arrow), wrench_arrow(w))
    fig.canvas.draw()


def test_figure_12_21c_draws_a_single_plus_triangle():
    r = moment_label_regions(sc.figure_12_21("c").extras["wrenches"], window=(-3, 1, -3, 3))
    artists = draw_moment_labels(r)
    (tri,) = by_gid(artists, "ml-plus")
    assert isinstance(tri, Polygon) and len(drawn_points(tri)) == 3
    assert by_gid(artists, "ml-minus") == [] and by_gid(artists, "ring-arc") == []


def test_moment_label_drawing_refuses_other_objects():
    with pytest.raises(ValueError, match="regions"):
        draw_moment_labels(cor_region([[0], [0], [1]]))


def _projected(ax, pts):
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*np.asarray(pts, dtype=float).T, ax.get_proj())
    return np.column_stack([x, y])


def test_spatial_scene_drawing_puts_each_normal_on_its_contact():
    from grasping import scenes
    from grasping.plotting import draw_scene_3d

    cube = scenes.cube_seven_fingers()
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    artists = {a.get_gid(): a for a in draw_scene_3d(cube, ax, normal_length=0.7)}
    fig.canvas.draw()
    for k, c in enumerate(cube.contacts):
        seg = artists[f"normal-{k}"].get_segments()[0]        # the shaft, projected (either end first)
        p, n = np.array(c.point), np.array(c.normal)
        tail, head = _projected(ax, [p - 0.7 * n, p])
        ends = sorted(map(tuple, np.round(seg, 9)))
        assert np.allclose(ends, sorted(map(tuple, np.round([tail, head], 9))), atol=1e-8), k
        assert artists[f"label-{k}"].get_text() == c.name
    for lim in (ax.get_xlim(), ax.get_ylim(), ax.get_zlim()):   # the whole cube and every finger are in view
        assert lim[0] < -1.0 and lim[1] > 1.0
    plt.close(fig)


def test_spatial_scene_drawing_shows_the_section_and_cones():
    from grasping import scenes
    from grasping.plotting import draw_scene_3d

    s = scenes.three_contact_spatial_grasp(mu=0.5)
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    gids = [a.get_gid() for a in draw_scene_3d(s, ax, cones="inscribed")]
    assert gids.count("section") == 1 and gids.count("cone") == 3 and gids.count("edge-3") == 3
    assert "body-1" not in gids
    plt.close(fig)


def test_spatial_scene_drawing_refuses_what_it_cannot_draw():
    from grasping import scenes
    from grasping.plotting import draw_scene_3d

    with pytest.raises(ValueError, match="not spatial"):
        draw_scene_3d(scenes.figure_12_13())
    with pytest.raises(ValueError, match="3-D Axes"):
        draw_scene_3d(scenes.cube_seven_fingers(), plt.figure().add_subplot())
    with pytest.raises(ValueError, match="cones"):
        draw_scene_3d(scenes.cube_seven_fingers(), cones="pyramid")
    with pytest.raises(ValueError, match="normal_length"):
        draw_scene_3d(scenes.cube_seven_fingers(), normal_length=0)
    plt.close("all")


def _sides_by_pairs(U):
    """Second method: (i, k) spans a side iff every other column lies on one side of span(U_i, U_k)."""
    out = []
    for i in range(U.shape[1]):
        for k in range(i + 1, U.shape[1]):
            n = np.cross(U[:, i], U[:, k])
            if np.linalg.norm(n) < 1e-9:
                continue
            s = np.delete(n @ U, [i, k])
            if np.all(s >= -1e-12) or np.all(s <= 1e-12):
                out.append((i, k))
    return out


def test_wrench_cone_sides_from_qhull_match_the_pairwise_definition():
    from grasping.plotting import wrench_cone_faces

    rng = np.random.default_rng(12)
    for _ in range(300):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        j = int(rng.integers(3, 8))
        # generators within 70 degrees of an axis: a pointed cone, in general position
        t1 = np.cross(axis, rng.normal(size=3))
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(axis, t1)
        ang, tilt = rng.uniform(0, 2 * np.pi, j), rng.uniform(0.1, np.radians(70), j)
        U = (np.cos(tilt) * axis[:, None] + np.sin(tilt) * (np.cos(ang) * t1[:, None] + np.sin(ang) * t2[:, None]))
        F = U * rng.uniform(0.2, 3.0, j)                 # lengths do not matter
        assert wrench_cone_faces(F) == _sides_by_pairs(U)


def test_wrench_cone_sides_of_flat_and_unpointed_cones():
    from grasping.plotting import draw_wrench_cone, wrench_cone_faces

    wedge = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [0.2, 1.0, 1.0]])   # three columns in the plane m_z = 0
    assert wrench_cone_faces(wedge) == [(0, 1)]          # the extreme columns; column 2 lies between
    closure = np.column_stack([np.eye(3), -np.ones(3)])  # the whole space: no sides
    assert wrench_cone_faces(closure) == []
    assert wrench_cone_faces(np.column_stack([[1.0, 0, 0], [-1.0, 0, 0]])) == []   # a line
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    assert [a.get_gid() for a in draw_wrench_cone(closure, ax)] == [f"generator-{k}" for k in range(4)]
    with pytest.raises(ValueError, match="3 rows"):
        wrench_cone_faces(np.ones((6, 2)))
    with pytest.raises(ValueError, match="3-D Axes"):
        draw_wrench_cone(wedge, plt.figure().add_subplot())
    plt.close("all")


def test_table_of_exercise_12_21_is_drawn_as_one_body_of_five_boxes_with_its_weight():
    from grasping import scenes
    from grasping.plotting import draw_scene_3d

    table = scenes.table_on_four_feet(mu=0.4)
    assert table.points[:, 2].tolist() == [0.0] * 4 and all(c.body == 1 for c in table.contacts)
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    artists = {a.get_gid(): a for a in draw_scene_3d(table, ax, cones="inscribed", cone_height=0.35)}
    fig.canvas.draw()
    assert len(artists["body-1"].get_paths()) == 5 * 6           # top and four legs, six faces each
    assert {"com-1", "weight-1"} <= set(artists)
    assert ax.get_zlim()[1] >= 0.75 and ax.get_zlim()[0] < 0.0    # the top and the normals rising to the feet are in view
    with pytest.raises(ValueError, match="mass"):
        scenes.table_on_four_feet(mass=0)
    plt.close(fig)


def test_wrench_set_ball_from_qhull_matches_the_support_function():
    from grasping.plotting import draw_wrench_set
    from grasping import scenes

    rng = np.random.default_rng(17)
    fig, ax = plt.subplots()
    for _ in range(300):
        j = int(rng.integers(1, 7))
        W = rng.normal(size=(2, j))
        f_max = float(rng.uniform(0.5, 2.0))
        # second method: CF's edges are normal to the w_i, at distance h(u) = f_max sum max(0, u . w_i)
        U = np.column_stack([W[1], -W[0]]) / np.linalg.norm(W, axis=0)[:, None]
        U = np.vstack([U, -U])
        expected = float(np.min(f_max * np.maximum(U @ W, 0).sum(axis=1)))
        _, d = draw_wrench_set(W, ax, f_max=f_max, labels=False)
        assert d == pytest.approx(expected, abs=1e-9)
        ax.clear()
    for part in "ab":                              # Figure 12.17, against the scene's hand-derived radii
        s = scenes.wrench_polygons(part)
        artists, d = draw_wrench_set(np.asarray(s.extras["wrenches"]).T, ax)
        assert d == pytest.approx(s.extras["inscribed_radius"], abs=1e-12)
        assert "ball" in [a.get_gid() for a in artists]
    with pytest.raises(ValueError, match="2 x j"):
        draw_wrench_set(np.ones((3, 2)))
    plt.close("all")


def test_scene_weights_point_down_from_each_centre_of_mass():
    from grasping import scenes

    arch = scenes.arch()
    fig, ax = plt.subplots()
    weights = [a for a in draw_scene(arch, ax, weight=0.5) if (a.get_gid() or "").startswith("weight-")]
    assert [a.get_gid() for a in weights] == ["weight-1", "weight-2", "weight-3"]
    for a, body in zip(weights, arch.bodies):
        assert np.allclose(a.xy, np.subtract(body.com, (0, 0.5))) and np.allclose(a.xyann, body.com)
    assert not [a for a in draw_scene(arch, ax) if (a.get_gid() or "").startswith("weight-")]   # only when asked
    with pytest.raises(ValueError, match="weight"):
        draw_scene(arch, ax, weight=-1)
    plt.close(fig)


def test_contact_twist_space_plane_line_and_labels_follow_the_contact():
    from grasping.contact import contact_wrench
    from grasping.labels import contact_label, point_velocity
    from grasping.plotting import draw_contact_twist_space

    rng = np.random.default_rng(5)
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    for _ in range(20):
        p, n = rng.normal(size=2), rng.normal(size=2)
        twists = rng.normal(size=(6, 3))
        artists, labels = draw_contact_twist_space(p, n, ax, twists=twists, extent=2.0)
        by = {a.get_gid(): a for a in artists if a.get_gid()}
        F = contact_wrench(p, n)
        plane = by["plane"]                                       # its 3-D corners, as drawn (matplotlib keeps
        corners = np.asarray(plane._faces[0] if hasattr(plane, "_faces") else plane._vec[:3].T)  # them privately)
        assert corners.shape == (4, 3)
        line = np.column_stack(by["rolling-line"].get_data_3d())
        for V in line:                                           # the rolling line: the contact point stands still
            assert np.allclose(point_velocity(V, p), 0, atol=1e-9) and abs(F @ V) < 1e-9
        assert np.allclose(corners @ F, 0, atol=1e-9)           # the plane: F^T V = 0
        assert labels == [contact_label(V, p, n) for V in twists]
        ax.clear()
    with pytest.raises(ValueError, match="normal"):
        draw_contact_twist_space([0, 0], [0, 0])
    plt.close("all")


def test_twist_rays_meet_the_planes_or_the_circle_along_each_twist():
    from grasping.plotting import draw_twist_rays

    rng = np.random.default_rng(8)
    V = np.vstack([rng.normal(size=(30, 3)), [[0.0, 3.0, 4.0], [0.0, -1.0, 0.0]]])
    artists, hits = draw_twist_rays(V, names=[str(i) for i in range(len(V))])
    for v, h in zip(V, hits):
        assert np.allclose(np.cross(v, h), 0, atol=1e-9) and v @ h > 0          # on the ray of v
        assert np.isclose(abs(h[0]), 1) or (h[0] == 0 and np.isclose(np.hypot(h[1], h[2]), 1))
    assert sum(1 for a in artists if (a.get_gid() or "").startswith("ray-")) == len(V)
    with pytest.raises(ValueError, match="non-zero"):
        draw_twist_rays([[0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="names"):
        draw_twist_rays([[1.0, 0.0, 0.0]], names=["a", "b"])
    plt.close("all")
