"""The SWIFT 3-D view without a browser: meshes, poses from a run, and the scene nodes."""

from __future__ import annotations

import numpy as np
import pytest

from explorer.scene import geometry as g
from explorer.scene import poses as p

# The manual's example tyre, 205/60 R15 ([DIMENSION] of the SWIFT example file).
PARAMS = {"UNLOADED_RADIUS": 0.3135, "WIDTH": 0.205, "ASPECT_RATIO": 0.6, "RIM_RADIUS": 0.19,
          "RIM_WIDTH": 0.0}
DIMS = g.TyreDimensions.from_params(PARAMS)


def radial(vertices: np.ndarray) -> np.ndarray:
    """Distance from the spin (y) axis."""
    return np.hypot(vertices[:, 0], vertices[:, 2])


# --- geometry -------------------------------------------------------------------------
def test_dimensions_fill_in_the_rim_from_width_and_aspect_ratio():
    # R0 = RIM_RADIUS + WIDTH·ASPECT_RATIO: 0.3135 − 0.205·0.6 = 0.1905
    dims = g.TyreDimensions.from_params({**PARAMS, "RIM_RADIUS": 0.0})
    assert dims.rim_radius == pytest.approx(0.1905)
    # ... and the aspect ratio from the rim: (0.3135 − 0.19) / 0.205
    dims = g.TyreDimensions.from_params({**PARAMS, "ASPECT_RATIO": 0.0})
    assert dims.aspect_ratio == pytest.approx(0.1235 / 0.205)
    assert DIMS.rim_width == pytest.approx(0.75 * 0.205)  # RIM_WIDTH = 0: typical rim


def test_tyre_is_as_big_as_the_file_says():
    parts = g.tyre_parts(DIMS)
    assert radial(parts["tread"].vertices).max() == pytest.approx(0.3135, abs=1e-9)
    carcass = parts["carcass"].vertices
    assert radial(carcass).max() < 0.3135  # the carcass sits under the tread blocks
    assert np.abs(carcass[:, 1]).max() == pytest.approx(0.205 / 2, rel=1e-6)
    # The beads sit on the rim flange, not below the rim.
    assert radial(carcass).min() >= 0.19
    assert radial(carcass).min() < 0.19 + 0.01


def test_tyre_has_a_pattern_that_shows_rotation():
    tread = g.tyre_parts(DIMS, n_blocks=40)["tread"]
    # 2 staggered rows × 40 blocks × 8 corners
    assert len(tread.vertices) == 2 * 40 * 8
    angles = np.arctan2(tread.vertices[:, 2], tread.vertices[:, 0])
    assert len(np.unique(np.round(angles, 6))) > 40  # spread round the circumference


def test_carcass_normals_point_outwards():
    carcass = g.tyre_parts(DIMS)["carcass"]
    top = carcass.triangles_center[:, 2] > 0.3
    assert np.all(carcass.face_normals[top, 2] > 0.5)


def test_rim_barrel_at_rim_radius_with_spokes():
    parts = g.rim_parts(DIMS, n_spokes=5)
    barrel = parts["barrel"].vertices
    assert np.isclose(radial(barrel), 0.19).any()
    assert radial(barrel).max() == pytest.approx(0.19 + 0.012)
    assert len(parts["spokes"].vertices) == 5 * 8
    assert radial(parts["spokes"].vertices).max() < 0.19


def test_road_slab_volume_of_a_cleat():
    # 2 m of road, 0.05 m thick below its base, with a 10 × 50 mm cleat, 0.8 m wide:
    # volume = 0.8·(2·0.05 + 0.01·0.05) = 0.0804 m³
    x = np.array([-1.0, 0.2, 0.2, 0.25, 0.25, 1.0])
    z = np.array([0.0, 0.0, 0.01, 0.01, 0.0, 0.0])
    mesh = g.road_mesh(x, z, width=0.8, thickness=0.05)
    assert mesh.volume == pytest.approx(0.0804, rel=1e-9)
    np.testing.assert_allclose(mesh.bounds, [[-1.0, -0.4, -0.05], [1.0, 0.4, 0.01]])
    # The cleat's top and its vertical faces are drawn in the obstacle colour.
    colors = mesh.visual.face_colors[:, :3]
    centres = mesh.triangles_center
    on_cleat_top = np.isclose(centres[:, 2], 0.01) & (mesh.face_normals[:, 2] > 0.9)
    assert on_cleat_top.any()
    assert (colors[on_cleat_top] == g.ROAD_RAISED).all()
    base_top = np.isclose(centres[:, 2], 0.0) & (mesh.face_normals[:, 2] > 0.9)
    assert (colors[base_top] == g.ROAD).all()


def test_road_window_cuts_and_interpolates_the_ends():
    x = np.array([-10000.0, 0.0, 1.0, 2.0])
    z = np.array([0.0, 0.0, 0.02, 0.0])
    xw, zw = g.road_window(x, z, 0.5, 1.5)
    assert xw.tolist() == [0.5, 1.0, 1.5]
    assert zw.tolist() == pytest.approx([0.01, 0.02, 0.01])


# --- poses ------------------------------------------------------------------------------
def test_positive_rotation_about_y_rolls_forward():
    # Rolling forward (+x) the top of the wheel moves forward, the bottom backward.
    q = p.quat_axis(1, np.radians(10))
    top = p.rotate(q, np.array([0.0, 0.0, 1.0]))
    bottom = p.rotate(q, np.array([0.0, 0.0, -1.0]))
    assert top[0] == pytest.approx(np.sin(np.radians(10)))
    assert bottom[0] == pytest.approx(-np.sin(np.radians(10)))


def test_quaternion_product_composes_rotations():
    a, b = p.quat_axis(2, 0.3), p.quat_axis(2, 0.5)
    assert p.quat_mul(a, b) == pytest.approx(p.quat_axis(2, 0.8))
    # 90° about z then 90° about x takes +x to +y, then +y to +z.
    q = p.quat_mul(p.quat_axis(0, np.pi / 2), p.quat_axis(2, np.pi / 2))
    assert p.rotate(q, np.array([1.0, 0, 0])) == pytest.approx([0, 0, 1])


FIELDS = ["t", "x", "road_z", "w", "beta", "Fz", "Fx", "Fy", "My", "Mz", "omega", "rho_bx",
          "rho_bz", "rho_btheta", "rho_by", "rho_bgamma", "rho_bpsi", "a"]


def synthetic_data(n: int = 201, *, speed: float = 10.0, omega: float = 32.0) -> np.ndarray:
    """A run-shaped array with hand-chosen values (not a simulation)."""
    data = np.zeros(n, dtype=[(f, "f8") for f in FIELDS])
    data["t"] = np.linspace(0.0, 0.2, n)
    data["x"] = -0.5 + speed * data["t"]
    data["omega"] = omega
    data["Fz"] = 4000.0 + 1000.0 * data["t"] / 0.2
    data["Fx"] = -500.0
    data["rho_bx"] = 0.001
    data["rho_bz"] = 0.0025
    data["rho_btheta"] = 0.002
    data["a"] = 0.054
    return data


def flat_construction(x: float, *, w: float = 0.0, beta: float = 0.0) -> p.ConstructionView:
    half = 0.8 * 0.054  # l_s/2 = q_limp1·a with Q_LIMP1 = 0.8 (227)
    xs = np.linspace(x - 0.3, x + 0.3, 7)
    followers = np.array([[x - half, w - half * np.tan(beta)],
                          [x + half, w + half * np.tan(beta)]])
    return p.ConstructionView(basic_functions=(np.stack([xs, 0 * xs], -1),),
                              basic_curve=np.stack([xs, 0 * xs], -1), followers=followers,
                              w=w, beta=beta, a=0.054)


def test_animation_interpolates_and_integrates_spin():
    anim = p.Animation(synthetic_data(), axle_z=0.29)
    assert anim.duration == pytest.approx(0.2)
    s = anim.sample(0.1234)
    assert s["x"] == pytest.approx(-0.5 + 10 * 0.1234)
    assert s.spin == pytest.approx(32.0 * 0.1234)  # θ = Ω·t at constant Ω
    assert s.axle_z == 0.29
    assert anim.time_at_distance(0.5) == pytest.approx(0.1)
    assert anim.sample(5.0).t == pytest.approx(0.2)  # clamped to the run


def test_animation_needs_an_axle_height():
    with pytest.raises(ValueError, match="axle"):
        p.Animation(synthetic_data())


def test_frame_state_places_wheel_and_belt():
    anim = p.Animation(synthetic_data(), axle_z=0.29)
    s = anim.sample(0.05)
    state = p.frame_state(s, flat_construction(s["x"]), DIMS, exaggeration=10.0, fz0=4000.0)
    wheel = state.poses[p.WHEEL]
    assert wheel.position == pytest.approx([0.0, 0.0, 0.29])  # x(0.05) = −0.5 + 0.5
    # The synthetic ρ are constant: all static, drawn true whatever the exaggeration.
    belt = state.poses[p.BELT]
    assert belt.position == pytest.approx([0.001, 0.0, 0.0025])
    assert belt.wxyz == pytest.approx(p.quat_axis(1, 32.0 * 0.05 + 0.002))
    # Measured from zero (a Sample without reference), the whole ρ is magnified.
    s0 = p.Sample(t=s.t, values=s.values, spin=s.spin, axle_z=s.axle_z)
    belt = p.frame_state(s0, flat_construction(s["x"]), DIMS, exaggeration=10.0,
                         fz0=4000.0).poses[p.BELT]
    assert belt.position == pytest.approx([0.01, 0.0, 0.025])
    assert belt.wxyz == pytest.approx(p.quat_axis(1, 32.0 * 0.05 + 10 * 0.002))
    assert state.poses[p.RIM].wxyz == pytest.approx(p.quat_axis(1, 32.0 * 0.05))


def test_frame_state_draws_the_construction_where_it_is():
    anim = p.Animation(synthetic_data(), axle_z=0.29)
    s = anim.sample(0.05)
    beta = np.radians(5.0)
    c = flat_construction(s["x"], w=0.004, beta=beta)
    state = p.frame_state(s, c, DIMS, exaggeration=1.0, fz0=4000.0)
    y = -(0.205 / 2 + p.OVERLAY_GAP)
    rear, front = state.poses[p.FOLLOWER_REAR].position, state.poses[p.FOLLOWER_FRONT].position
    assert rear == pytest.approx([c.followers[0, 0], y, c.followers[0, 1]])
    assert front == pytest.approx([c.followers[1, 0], y, c.followers[1, 1]])
    # The line between them, relative to the rear follower (its parent node).
    assert state.segments[p.FOLLOWER_LINE][0] == pytest.approx(np.stack([0 * rear,
                                                                          front - rear]))
    # The plane passes through (x, w) turned by −β about y (its +x rises at β).
    plane = state.poses[p.PLANE]
    normal = np.array([-np.sin(beta), 0.0, np.cos(beta)])
    assert plane.position - p.PLANE_LIFT * normal == pytest.approx([s["x"], 0.0, 0.004])
    assert p.rotate(plane.wxyz, np.array([1.0, 0, 0])) == pytest.approx(
        [np.cos(beta), 0, np.sin(beta)])
    # The contact patch lies on that plane, under the belt centre.
    foot = state.poses[p.CONTACT].position
    assert np.dot(foot - np.array([s["x"], 0.0, 0.004]), normal) == pytest.approx(0.0,
                                                                                  abs=1e-12)
    belt_centre = state.poses[p.WHEEL].position + state.poses[p.BELT].position
    along = np.cross(belt_centre - foot, normal)
    assert along == pytest.approx(np.zeros(3), abs=1e-12)


def test_force_arrows_scale_with_the_forces():
    anim = p.Animation(synthetic_data(), axle_z=0.29)
    s = anim.sample(0.1)  # Fz = 4500 N, Fx = −500 N, Fy = 0
    state = p.frame_state(s, flat_construction(s["x"]), DIMS, exaggeration=1.0, fz0=4000.0)
    per_newton = p.FORCE_ARROW_PER_FZ0 * 0.3135 / 4000.0
    # Arrows start at the contact point, drawn in front of the near sidewall.
    origin = state.poses[p.FORCES].position
    assert origin[0] == pytest.approx(state.poses[p.CONTACT].position[0])
    assert origin[1] < -0.205 / 2
    fz = np.diff(state.arrows[p.FORCE_FZ], axis=0)[0]
    fx = np.diff(state.arrows[p.FORCE_FX], axis=0)[0]
    assert fz == pytest.approx([0, 0, 4500 * per_newton])
    assert fx == pytest.approx([-500 * per_newton, 0, 0])
    assert p.FORCE_FY not in state.arrows  # no Fy arrow without lateral force
    assert state.labels[p.LABEL_FZ][0] == "Fz +4.50 kN"
    assert state.labels[p.LABEL_FZ][1] == pytest.approx(origin + fz)  # at the tip
    assert "w = 0.0 mm" in state.labels[p.LABEL_STATE][0]


def test_spring_spans_patch_to_ring():
    anim = p.Animation(synthetic_data(), axle_z=0.29)
    s = anim.sample(0.0)
    state = p.frame_state(s, flat_construction(s["x"]), DIMS, exaggeration=1.0, fz0=4000.0)
    seg = state.segments[p.SPRING]  # in the contact frame: z along the plane normal
    z = seg[:, :, 2]
    # From the plane (w = 0) up to the ring bottom: axle 0.29 + ρbz 0.0025 − ring radius.
    assert state.poses[p.CONTACT].position[2] == pytest.approx(0.0)
    assert z.min() == pytest.approx(0.0)
    assert z.max() == pytest.approx(0.29 + 0.0025 - DIMS.ring_radius)


def test_spring_shows_the_simulated_residual_deflections():
    """Coils: the drawn tread band R0 − ring radius = 0.3·(0.3135 − 0.19) = 37.05 mm,
    shortened by ρ_rz = 15 mm true to scale: 22.05 mm. Gap to the ring, exaggeration 5:
    0.29 + 5·0.0025 − (0.3135 − 0.03705) = 26.05 mm, so a 4 mm straight lead below the
    coils. The patch sits 5·ρrx = 2 mm ahead on the plane; the spring's top 2 mm back,
    under the belt centre."""
    values = {"x": 0.0, "rho_bz": 0.0025, "rho_rz": 0.015, "rho_rx": 0.0004, "Fz": 4000.0}
    s = p.Sample(t=0.0, values=values, spin=0.0, axle_z=0.29)
    state = p.frame_state(s, flat_construction(0.0), DIMS, exaggeration=5.0, fz0=4000.0)
    assert state.poses[p.CONTACT].position == pytest.approx([0.002, 0.0, 0.0], abs=1e-12)
    assert state.poses[p.FORCES].position[0] == pytest.approx(0.002, abs=1e-12)
    points = np.concatenate([state.segments[p.SPRING][:, 0], state.segments[p.SPRING][-1:, 1]])
    z, x = points[:, 2], points[:, 0]
    assert z[0] == 0.0 and z[-1] == pytest.approx(0.02605, abs=1e-9)
    assert z[1] == pytest.approx(0.004, abs=1e-9)  # the straight lead
    assert z[-1] - z[1] == pytest.approx(0.03705 - 0.015, abs=1e-9)  # the coils
    assert x[0] == 0.0 and x[-1] == pytest.approx(-0.002, abs=1e-12)  # leaning back by ρrx
    # a residual deflection beyond the band: coils fully compressed, still drawn
    s = p.Sample(t=0.0, values={**values, "rho_rz": 0.05}, spin=0.0, axle_z=0.29)
    z = p.frame_state(s, flat_construction(0.0), DIMS, exaggeration=5.0,
                      fz0=4000.0).segments[p.SPRING][:, :, 2]
    assert z.max() - z[1:].min() == pytest.approx(p.SPRING_MIN_COILS)


# --- plots ------------------------------------------------------------------------------
def test_cursor_is_a_vertical_line_inserted_at_x():
    from explorer.scene import plots

    x = np.array([0.0, 1.0, 2.0])
    y = np.array([0.0, 10.0, 0.0])
    xs, ys, cursor = plots.with_cursor(x, [y], 0.5, -1.0, 11.0)
    assert xs.tolist() == [0.0, 0.5, 0.5, 1.0, 2.0]
    assert ys.tolist() == [0.0, 5.0, 5.0, 10.0, 0.0]  # the line itself is unchanged
    assert np.isnan(cursor[[0, 3, 4]]).all()
    assert cursor[1:3].tolist() == [-1.0, 11.0]


def test_side_view_series_share_one_sorted_grid():
    from explorer.scene import plots

    c = flat_construction(0.0, w=0.002)
    out = plots.side_view(c, (0.0, 0.29), 0.3135, top=0.02, origin=0.1)
    x = out[0] + 0.1  # the chart's x is relative to the wheel centre
    assert np.all(np.diff(x) >= 0)
    assert all(len(series) == len(x) for series in out)
    followers = out[5]
    assert np.count_nonzero(np.isfinite(followers)) == 2
    assert np.nanmax(followers) == pytest.approx(2.0)  # mm
    tyre = out[6]
    # The tyre's outline, kept under top = 20 mm: its lowest point is 290 − 313.5 mm.
    assert np.nanmax(tyre) <= 20.0
    assert np.nanmin(tyre) == pytest.approx(290.0 - 313.5)


# --- the scene on a real simulation --------------------------------------------------
@pytest.fixture(scope="module")
def prepared():
    from explorer.scene.runs import RunInputs, make_road, prepare
    from models import load_tyre
    from tests.conftest import MANUAL_TYRE

    inputs = RunInputs(obstacle_height=0.01, obstacle_length=0.05, obstacle_start=0.5,
                       speed=10.0, distance=1.0)
    return prepare(load_tyre(MANUAL_TYRE), make_road(inputs), inputs)


def test_poses_follow_the_run(prepared):
    anim, data = prepared.anim, prepared.run.data
    i = len(data) // 2
    t = float(data["t"][i])
    _, construction, state = prepared.frame(t, exaggeration=7.0)
    # The wheel centre is the run's axle: x(t), z_axle(t).
    assert state.poses[p.WHEEL].position == pytest.approx(
        [data["x"][i], 0.0, data["z_axle"][i]])
    # The belt is offset by ρ0 + exaggeration·(ρ − ρ0), ρ0 the run's start (its steady
    # state), and turned by θ + ρbθ0 + exaggeration·(ρbθ − ρbθ0).
    def drawn(name):
        return data[name][0] + 7.0 * (data[name][i] - data[name][0])

    assert state.poses[p.BELT].position == pytest.approx(
        [drawn("rho_bx"), drawn("rho_by"), drawn("rho_bz")])
    q = state.poses[p.BELT].wxyz
    assert q == pytest.approx(p.quat_mul(
        p.quat_axis(2, drawn("rho_bpsi")),
        p.quat_mul(p.quat_axis(0, drawn("rho_bgamma")),
                   p.quat_axis(1, data["theta"][i] + drawn("rho_btheta")))))
    # The follower points are the simulation's: under the belt centre x + ρbx, with the
    # run's own contact length a (EffectiveRoad.construction_at with a=).
    c = prepared.effective_road.construction_at(data["x"][i] + data["rho_bx"][i],
                                                data["Fz"][i], a=data["a"][i])
    y = -(prepared.dims.width / 2 + p.OVERLAY_GAP)
    assert state.poses[p.FOLLOWER_REAR].position == pytest.approx([c.rear[0], y, c.rear[1]])
    assert state.poses[p.FOLLOWER_FRONT].position == pytest.approx(
        [c.front[0], y, c.front[1]])
    assert construction.w == pytest.approx(c.w)
    assert anim.duration == pytest.approx(0.1)


def test_the_drawn_construction_is_the_simulated_one(prepared):
    """Plane, follower points, labels and the 2-D side view show the w and β the run
    used (its 0.5 mm table of the basic curve is the only difference), also on the cleat."""
    from explorer.scene import plots

    data = prepared.run.data
    on_cleat = data["w"] > 1e-4
    picks = {int(np.argmax(data["w"])), int(np.argmax(data["beta"])),
             int(np.argmin(data["beta"])), int(np.flatnonzero(on_cleat)[0]) + 2,
             len(data) // 4}
    assert on_cleat[sorted(picks)[1:]].all()  # all but the level-road one are on the cleat
    y = -(prepared.dims.width / 2 + p.OVERLAY_GAP)
    for i in sorted(picks):
        w, beta, a = data["w"][i], data["beta"][i], data["a"][i]
        sample, c, state = prepared.frame(float(data["t"][i]), exaggeration=5.0)
        assert c.w == pytest.approx(w, abs=5e-6) and c.beta == pytest.approx(beta, abs=2e-4)
        assert c.a == pytest.approx(a, rel=1e-12)
        # followers (227) λ_imp = 2·Q_LIMP1·a apart (Q_LIMP1 = 0.8, Q_LIMP2 = 0), centred
        # on the belt centre, and through (x, w) at angle β
        xb = data["x"][i] + data["rho_bx"][i]
        rear, front = (state.poses[n].position for n in (p.FOLLOWER_REAR, p.FOLLOWER_FRONT))
        assert front[0] - rear[0] == pytest.approx(1.6 * a, rel=1e-9)
        assert 0.5 * (rear[0] + front[0]) == pytest.approx(xb, abs=1e-12)
        assert rear[1] == front[1] == pytest.approx(y)
        assert 0.5 * (rear[2] + front[2]) == pytest.approx(w, abs=5e-6)
        assert np.arctan2(front[2] - rear[2], front[0] - rear[0]) == pytest.approx(beta,
                                                                                   abs=2e-4)
        # the translucent plane: through (x_b, w), its +x turned up by β
        normal = np.array([-np.sin(c.beta), 0.0, np.cos(c.beta)])
        plane = state.poses[p.PLANE]
        assert plane.position - p.PLANE_LIFT * normal == pytest.approx([xb, 0.0, c.w],
                                                                        abs=1e-12)
        assert p.rotate(plane.wxyz, np.array([1.0, 0, 0]))[2] == pytest.approx(np.sin(beta),
                                                                                abs=2e-4)
        # the label
        text = state.labels[p.LABEL_STATE][0]
        assert f"w = {w * 1000:.1f} mm" in text and f"β = {np.degrees(beta):+.1f}°" in text
        # the 2-D side view: its effective-plane series is the line through (x_b, w) at β
        belt = (xb, sample.axle_z + sample["rho_bz"])
        side = plots.side_view(c, belt, prepared.dims.unloaded_radius, origin=sample["x"])
        x_side, plane_mm = side[0] + sample["x"], side[4]
        drawn = np.isfinite(plane_mm)
        assert np.count_nonzero(drawn) == 2
        np.testing.assert_allclose(plane_mm[drawn] / 1000.0,
                                   w + (x_side[drawn] - xb) * np.tan(beta), atol=2e-5)


def test_the_drawn_plane_is_as_long_as_the_runs_widest_follower(prepared):
    # (227) at the run's longest contact: λ_imp = 1.6·a_max, drawn at least 0.15 m, + 6 cm
    a_max = float(np.max(prepared.run.data["a"]))
    assert prepared.plane_length == pytest.approx(max(3.2 * a_max, 0.15) + 0.06)


def test_scene_nodes_are_built_and_updated():
    import viser

    from explorer.scene import scene as sc

    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        anim = p.Animation(synthetic_data(), axle_z=0.29)
        x = np.linspace(-1.0, 2.0, 4)
        swift = sc.SwiftScene(server.scene, DIMS, x, np.zeros(4), plane_length=0.2)
        for name in (p.ROAD, p.WHEEL, p.RIM, p.BELT, f"{p.BELT}/tread", p.PATCH, p.SPRING,
                     p.PLANE, p.BASIC_CURVE, p.FOLLOWER_REAR, p.FOLLOWER_FRONT,
                     p.FORCE_FZ, p.LABEL_STATE):
            assert server.scene.get_handle_by_name(name) is not None, name
        s = anim.sample(0.08)
        state = p.frame_state(s, flat_construction(s["x"]), DIMS, exaggeration=3.0,
                              fz0=4000.0)
        swift.update(state, half_length=0.05)
        wheel = server.scene.get_handle_by_name(p.WHEEL)
        assert wheel.position == pytest.approx([s["x"], 0.0, 0.29])
        belt = server.scene.get_handle_by_name(p.BELT)
        assert belt.wxyz == pytest.approx(state.poses[p.BELT].wxyz)
        assert swift.handles[p.PATCH].scale == pytest.approx((0.1, 1.0, 1.0))  # 2a
        assert swift.handles[p.PATCH].visible
        # Lifted off (Fz = 0): no patch, though the filtered a has not reached 0 yet.
        from explorer.scene.runs import patch_half_length

        assert patch_half_length({"a": 0.03, "Fz": 0.0}) == 0.0
        assert patch_half_length({"a": 0.03, "Fz": 10.0}) == 0.03
        swift.update(state, half_length=0.0)
        assert not swift.handles[p.PATCH].visible
        swift.update(state, half_length=0.05)
        assert swift.handles[p.PATCH].visible
        assert swift.handles[p.LABEL_STATE].text.startswith("w = 0.0 mm")
        swift.remove()
        assert server.scene.get_handle_by_name(p.WHEEL) is None
    finally:
        server.stop()


def test_recording_and_replay_page(prepared, tmp_path):
    from explorer.scene import recording as rec

    files = rec.save_replay(prepared, tmp_path, "cleat test/10 m/s", exaggeration=5.0,
                            rate=0.1)
    assert files["recording"].name == "cleat_test_10_m_s.viser"
    data = files["recording"].read_bytes()
    # A zstd-compressed .viser file: 8-byte length, then the zstd frame magic.
    assert data[8:12] == b"\x28\xb5\x2f\xfd"
    assert len(data) < 1_000_000
    page = files["page"].read_text()
    assert "viewer.html?playbackPath=cleat_test_10_m_s.viser" in page.replace("&amp;", "&")
    assert files["viewer"].read_bytes() == rec.viewer_html()


def test_slip_angle_and_camber_turn_the_wheel():
    anim = p.Animation(synthetic_data(), axle_z=0.29)
    s = anim.sample(0.1)
    alpha, gamma = np.radians(4.0), np.radians(2.0)
    state = p.frame_state(s, flat_construction(s["x"]), DIMS, exaggeration=1.0, fz0=4000.0,
                          slip_angle=alpha, camber=gamma)
    q = state.poses[p.WHEEL].wxyz
    # The spin axis (+y) of a wheel yawed by −α and inclined by γ.
    axis = p.rotate(q, np.array([0.0, 1.0, 0.0]))
    assert axis == pytest.approx([np.sin(alpha) * np.cos(gamma), np.cos(alpha) * np.cos(gamma),
                                  np.sin(gamma)])
    # The wheel's heading (+x) turns to the right (−y) for α > 0.
    heading = p.rotate(q, np.array([1.0, 0.0, 0.0]))
    assert heading[1] == pytest.approx(-np.sin(alpha))


def test_the_panel_tells_what_swift_leaves_out() -> None:
    """The manual gives no formula for some effects; the SWIFT tab says so (note, step 8)."""
    from explorer.scene.panel import readings_markdown

    text = readings_markdown()
    assert "rolling-radius variation over obstacles" in text
    assert "phase-leading" in text
    assert "λ_RIGID" in text


@pytest.mark.parametrize("axle", ["height", "load"])
def test_exaggeration_magnifies_only_the_motion_on_a_flat_road(axle):
    """At ×50 on a level road (steady rolling, nothing dynamic) the tyre is drawn with its
    true static deflection: the tread's lowest point is below the road by no more than
    the tyre's deflection R0 − (axle height) and not above it, and the rim stays well
    above the road. Exaggerating the whole ρbz (≈ −3 mm at FNOMIN) would sink the belt
    150 mm and push the rim through the road."""
    from explorer.scene.runs import RunInputs, make_road, prepare
    from models import load_tyre
    from tests.conftest import MANUAL_TYRE

    inputs = RunInputs(road_kind="step", obstacle_height=0.0, obstacle_start=1.7,
                       speed=10.0, distance=1.0, axle_mode=axle)
    run = prepare(load_tyre(MANUAL_TYRE), make_road(inputs), inputs)
    data, dims = run.run.data, run.dims
    assert abs(data["rho_bz"][0]) > 1e-3  # a real static belt deflection to get wrong
    for i in (len(data) // 3, len(data) - 1):
        sample, _, state = run.frame(float(data["t"][i]), exaggeration=50.0)
        wheel = state.poses[p.WHEEL].position
        belt_z = wheel[2] + state.poses[p.BELT].position[2]
        deflection = dims.unloaded_radius - sample.axle_z
        tread_bottom = belt_z - dims.unloaded_radius
        assert -deflection - 1e-3 <= tread_bottom <= 1e-4  # on the road, not floating
        assert wheel[2] - dims.rim_radius > 0.05  # the rim clear of the road
        # and the patch under the belt is where the run puts it (ρrx true at steady state)
        assert state.poses[p.CONTACT].position[0] == pytest.approx(
            sample["x"] + sample["rho_bx"] + sample["rho_rx"], abs=2e-4)


def test_exaggeration_applies_to_the_change_since_the_start():
    data = synthetic_data()
    data["rho_bz"] = np.linspace(-0.003, -0.001, len(data))  # 2 mm of dynamic motion
    anim = p.Animation(data, axle_z=0.29)
    s = anim.sample(0.2)
    assert s.reference["rho_bz"] == pytest.approx(-0.003)
    assert p.belt_pose(s, 10.0).position[2] == pytest.approx(-0.003 + 10 * 0.002)
    assert p.belt_pose(s, 1.0).position[2] == pytest.approx(-0.001)
