"""The SWIFT view's key and layers, run overlays, road upload and replay zip, without a
browser (the browser side is tests/browser/test_scene_view.py)."""

from __future__ import annotations

import io
import math
import zipfile

import numpy as np
import pytest

from explorer.scene import layers as ly
from explorer.scene import overlays as ov
from explorer.scene import poses as p
from explorer.scene.runs import RunInputs
from models.errors import TyreFileError
from tests.conftest import ROOT

ROADS = ROOT / "presets" / "roads"


# --- key and layers -----------------------------------------------------------------
def test_every_construction_element_has_a_layer_with_its_nodes():
    keys = [layer.key for layer in ly.LAYERS]
    assert keys == ["road", "sampled", "basic_functions", "basic_curve", "followers",
                    "plane", "labels", "patch", "springs", "forces"]
    nodes = [n for layer in ly.LAYERS for n in layer.nodes]
    assert len(nodes) == len(set(nodes))  # a node belongs to one layer
    for node in (p.ROAD, p.SAMPLED_ROAD, p.BASIC_FUNCTIONS, p.BASIC_CURVE, p.FOLLOWER_REAR,
                 p.PLANE, p.LABEL_STATE, p.PATCH, p.SPRING, p.FORCE_FZ, p.LABEL_FZ):
        assert node in ly.LAYER_OF_NODE
    html = ly.legend_html()
    for layer in ly.LAYERS:
        assert f'data-layer="{layer.key}"' in html
        for color in layer.colors:
            assert ly.css(color) in html


def test_a_layer_switched_off_stays_off_through_frames_and_new_roads():
    import viser

    from explorer.scene import scene as sc
    from tests.test_scene import DIMS, flat_construction, synthetic_data

    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        anim = p.Animation(synthetic_data(), axle_z=0.29)
        x = np.linspace(-1.0, 2.0, 4)
        swift = sc.SwiftScene(server.scene, DIMS, x, np.zeros(4), plane_length=0.2)
        s = anim.sample(0.05)
        state = p.frame_state(s, flat_construction(s["x"]), DIMS, exaggeration=1.0,
                              fz0=4000.0)
        swift.update(state, half_length=0.05)
        assert swift.handles[p.PATCH].visible and swift.handles[p.FORCE_FZ].visible
        swift.set_layer("patch", False)
        swift.set_layer("forces", False)
        swift.set_layer("road", False)
        swift.update(state, half_length=0.05)
        assert not swift.handles[p.PATCH].visible
        assert not swift.handles[p.FORCE_FZ].visible and not swift.handles[p.LABEL_FZ].visible
        assert swift.handles[p.PLANE].visible  # the others untouched
        swift.set_road(x, np.array([0.0, 0.01, 0.0, 0.0]))  # a new road: still hidden
        assert not swift.handles[p.ROAD].visible and not swift.handles[p.ROAD_TICKS].visible
        swift.set_layer("patch", True)
        assert swift.handles[p.PATCH].visible
        # ... but a lifted-off tyre still has no patch with the layer on
        swift.update(state, half_length=0.0)
        assert not swift.handles[p.PATCH].visible
        swift.remove()
    finally:
        server.stop()


@pytest.fixture(scope="module")
def cleat_run():
    from explorer.scene.runs import make_road, prepare
    from models import load_tyre
    from tests.conftest import MANUAL_TYRE

    inputs = RunInputs(obstacle_height=0.01, obstacle_length=0.05, obstacle_start=0.5,
                       speed=10.0, distance=1.0)
    tyre = load_tyre(MANUAL_TYRE)
    return tyre, prepare(tyre, make_road(inputs), inputs)


def test_basic_functions_are_drawn_one_per_step_in_alternating_colours(cleat_run):
    """The 10 mm × 50 mm cleat has two steps (up, down): two basic functions, numbered
    along the road, each its own curve in 3-D and in the 2-D side view."""
    from explorer.scene import plots

    _, prepared = cleat_run
    functions, steps, curve, sampled = prepared.overview()
    assert sorted(set(steps.tolist())) == [0, 1]
    # their sum, the basic curve, rises over the cleat and never above it
    assert 0.005 < curve[:, :, 2].max() <= 0.01 + 1e-12
    # the up-step's function rises by 10 mm, the down-step's falls back
    up = functions[steps == 0]
    down = functions[steps == 1]
    assert up[-1, 1, 2] - up[0, 0, 2] == pytest.approx(0.01, abs=1e-9)
    assert down[-1, 1, 2] - down[0, 0, 2] == pytest.approx(-0.01, abs=1e-9)
    assert sampled[:, :, 2].max() == pytest.approx(0.01)
    # 2-D: at an instant on the cleat both functions are near the tyre, each in its series
    i = int(np.argmax(prepared.run.data["w"]))
    sample, c, _ = prepared.frame(float(prepared.run.data["t"][i]), exaggeration=1.0)
    assert c.step_numbers() == (0, 1)
    side = plots.side_view(c, (sample["x"], sample.axle_z), prepared.dims.unloaded_radius,
                           origin=sample["x"])
    assert len(side) == 9
    even, odd = side[7], side[8]
    assert np.nanmax(even) == pytest.approx(10.0, abs=1e-6)  # mm, up to the cleat's top
    assert np.nanmin(odd) == pytest.approx(0.0, abs=1e-6) and np.nanmax(odd) == pytest.approx(
        10.0, abs=1e-6)
    # each is one unbroken run of values (no gap inside its own range)
    for series in (even, odd):
        drawn = np.flatnonzero(np.isfinite(series))
        assert np.all(np.diff(drawn) == 1)


def test_layer_switches_hide_their_series_in_the_side_view(cleat_run):
    """Each construction layer drawn in the 2-D side view (road, sampled road, basic
    functions, basic curve, followers, effective plane) is hidden there by its switch:
    its series all NaN, on the same grid; every other series unchanged."""
    from explorer.scene import plots

    _, prepared = cleat_run
    i = int(np.argmax(prepared.run.data["w"]))  # on the cleat: every element has points
    sample, c, _ = prepared.frame(float(prepared.run.data["t"][i]), exaggeration=1.0)
    args = (c, (sample["x"], sample.axle_z), prepared.dims.unloaded_radius)
    shown = plots.side_view(*args, origin=sample["x"])
    columns = {  # the side view's series (after x) by what they draw
        "road": [1], "sampled": [2], "basic_curve": [3], "plane": [4], "followers": [5],
        "basic_functions": [7, 8]}
    assert [plots.SIDE_VIEW_LAYERS[k - 1] for k in range(1, 9)] == [
        "road", "sampled", "basic_curve", "plane", "followers", None, "basic_functions",
        "basic_functions"]
    assert set(columns) <= {layer.key for layer in ly.LAYERS}
    for key, drawn in columns.items():
        assert all(np.isfinite(shown[k]).any() for k in drawn), key
        hidden = plots.side_view(*args, origin=sample["x"], hidden=[key])
        assert len(hidden) == len(shown)
        for k in range(len(shown)):
            if k in drawn:
                assert np.isnan(hidden[k]).all(), (key, k)
            else:
                np.testing.assert_array_equal(hidden[k], shown[k])
    # layers not in the side view (patch, springs, forces, labels) change nothing there
    others = plots.side_view(*args, origin=sample["x"],
                             hidden=["patch", "springs", "forces", "labels"])
    for a, b in zip(others, shown, strict=True):
        np.testing.assert_array_equal(a, b)


# --- overlays ------------------------------------------------------------------------
def _trace(**changes) -> ov.Trace:
    inputs = RunInputs(**changes)
    x = np.linspace(0.0, inputs.distance, 11)
    return ov.Trace(inputs=inputs, road_name="cleat", tyre_name="swift.tir", load=4000.0,
                    x=x, Fz_kN=4 + 0 * x,
                    Fx_kN=0 * x, w_mm=x)


def test_previous_runs_are_labelled_with_what_differed():
    now = _trace(speed=10.0)
    assert ov.difference(_trace(speed=15.0), now) == "15 m/s"
    assert ov.difference(_trace(speed=15.0, obstacle_height=0.01), now) == (
        "cleat 10×50 mm, 15 m/s")
    assert ov.difference(_trace(slip_angle=math.radians(2.0)), now) == "α 2°"
    assert ov.difference(_trace(road_kind="step"), now) == "step 20 mm"
    loaded = ov.Trace(**{**_trace().__dict__, "load": 5000.0})
    assert ov.difference(loaded, now) == "5.00 kN"
    assert ov.difference(_trace(), now) == "earlier parameters"
    other = ov.Trace(**{**_trace().__dict__, "tyre_name": "dir/other.tir"})
    assert ov.difference(other, now) == "other"
    runs = ov.PreviousRuns()
    for speed in (5.0, 10.0, 15.0, 20.0):
        runs.push(_trace(speed=speed))
    assert [t.inputs.speed for t in runs] == [20.0, 15.0, 10.0]  # newest first, 3 kept


def test_a_previous_run_is_put_on_the_current_grid():
    old = _trace(distance=1.0)
    grid = np.array([-0.5, 0.0, 0.55, 1.0, 1.5])
    on = old.on(grid)
    assert np.isnan(on["w_mm"][[0, 4]]).all()
    assert on["w_mm"][1:4] == pytest.approx([0.0, 0.55, 1.0])


def test_mf_steady_state_is_the_level_road_run(cleat_run):
    """Steady rolling on a level road gives the MF steady state (notes, "Contact patch"):
    before the cleat the run's Fz, Fx, Fy are the MF's at its load and slip."""
    tyre, prepared = cleat_run
    data = prepared.run.data
    fz, fx, fy = ov.mf_steady_state(tyre, data, speed=10.0, slip_angle=0.0, camber=0.0)
    level = ov.level_mask(data)
    assert level[0] and not level[int(np.argmax(data["w"]))]
    assert fz == pytest.approx(data["Fz"][0], rel=1e-9)
    first = slice(0, int(np.argmax(~level)))  # the level stretch before the cleat
    np.testing.assert_allclose(data["Fx"][first], fx, atol=1.0)
    np.testing.assert_allclose(data["Fz"][first], fz, atol=1.0)
    np.testing.assert_allclose(data["Fy"][first], fy, atol=1.0)
    assert fx == pytest.approx(float(tyre.evaluate(fz, data["kappa"][0], 0.0, 0.0,
                                                   Vx=10.0).Fx))


# --- road upload and the replay zip ----------------------------------------------------
def test_an_uploaded_road_is_read_and_a_bad_one_refused_with_file_and_line():
    from explorer.scene.road_upload import read_uploaded_road
    from explorer.session import MAX_UPLOAD_BYTES

    road = read_uploaded_road((ROADS / "cleat_20x50mm.rdf").read_bytes(), "dir/cleat.rdf")
    assert road.name == "cleat.rdf"
    assert max(road.z_left) == pytest.approx(0.02)
    with pytest.raises(TyreFileError, match=r"^bad\.rdf:\d+: "):
        read_uploaded_road(b"[MODEL]\nROAD_TYPE = 'poly_line'\n[XZ_DATA]\n0 0\n1 x\n",
                           "bad.rdf")
    with pytest.raises(TyreFileError, match="limited to 5 MiB"):
        read_uploaded_road(b" " * (MAX_UPLOAD_BYTES + 1), "huge.rdf")


def test_replay_zip_holds_the_recording_the_page_and_the_viewer(cleat_run):
    from explorer.scene import recording as rec

    _, prepared = cleat_run
    data = b"\x00" * 8 + b"\x28\xb5\x2f\xfd"  # stands in for a recording: not replayed here
    files = rec.replay_files(prepared, "swift cleat", exaggeration=5.0, rate=0.05,
                             recording=data)
    archive = rec.replay_zip(files, "swift_cleat")
    with zipfile.ZipFile(io.BytesIO(archive)) as z:
        assert sorted(z.namelist()) == ["swift_cleat/swift_cleat.html",
                                        "swift_cleat/swift_cleat.viser",
                                        "swift_cleat/viewer.html"]
        assert z.read("swift_cleat/swift_cleat.viser") == data
        page = z.read("swift_cleat/swift_cleat.html").decode()
        assert "viewer.html?playbackPath=swift_cleat.viser" in page.replace("&amp;", "&")
        assert z.read("swift_cleat/viewer.html") == rec.viewer_html()


def test_the_panel_writes_nothing_into_the_install_folder():
    """No path of the source tree in the panel: exports go to the browser."""
    import explorer.scene.panel as panel

    source = (ROOT / "explorer" / "scene" / "panel.py").read_text()
    assert "write_bytes" not in source and "write_text" not in source
    assert not hasattr(panel, "RECORDINGS_DIR")


def test_run_notes_are_shown():
    from explorer.scene.panel import notes_markdown

    assert notes_markdown(()) == ""
    text = notes_markdown(("the tyre lost contact with the road during the run",))
    assert "This run" in text and "- the tyre lost contact" in text


def test_parameters_panel_shows_the_effective_q_v2():
    """Q_V2 = 2.4892 of the manual's SWIFT-Tyre 1.0 file enters (220) as Q_V2/Ω0,
    Ω0 = LONGVL/UNLOADED_RADIUS (../shared/notes/swift.md, ruling on the speed term)."""
    from explorer.panels.tyre import model_reading
    from models import load_tyre
    from tests.conftest import MANUAL_TYRE

    tyre = load_tyre(MANUAL_TYRE)
    omega0 = tyre.params["LONGVL"] / tyre.params["UNLOADED_RADIUS"]
    text = model_reading("Q_V2", tyre)
    assert f"`{tyre.params['Q_V2'] / omega0:.6g}`" in text
    assert "kept as written" in text
    assert model_reading("QSY1", tyre) == ""


def test_closeup_camera_frames_the_contact_region_from_the_side():
    from explorer.scene import scene as sc
    from tests.test_scene import DIMS

    position, look_at = sc.closeup_camera(DIMS, 1.02, 0.004, 0.25, aspect=1.0)
    assert look_at[0] == pytest.approx(1.02) and position[0] == pytest.approx(1.02)
    assert look_at[1] == pytest.approx(-(DIMS.width / 2 + p.OVERLAY_GAP))
    assert position[1] < look_at[1] and position[2] > look_at[2]  # from −y, a bit above
    # the plane's length and a margin fit in the picture's width at the overlay plane
    distance = float(np.linalg.norm(position - look_at))
    visible_width = 2 * distance * np.tan(sc.CAMERA_FOV / 2) * 1.0
    assert 0.25 < visible_width < 0.25 + 0.5 * DIMS.unloaded_radius
    # nearer than the whole-tyre side view
    side, side_look = sc.side_view_camera(DIMS, 1.02, 0.29, aspect=1.0)
    assert distance < 0.6 * float(np.linalg.norm(side - side_look))


# --- the road increment: the CLI's rule (issue 10, road sampling) --------------------
@pytest.mark.parametrize("road_file, increment, says", [
    # 50 mm long, shorter than twice the example tyre's ROAD_INCREMENT 0.1 m: 0.01 m, said
    ("cleat_10x50mm.rdf", 0.01, "sampled every 0.01 m"),
    # the manual's polyline, data every 0.1 m: the file's 0.1 m reproduces it, nothing said
    ("manual_polyline.rdf", 0.1, None),
])
def test_the_tab_samples_a_road_as_the_cli_does(road_file, increment, says, tmp_path, capsys):
    from explorer.cli import main
    from explorer.scene.panel import notes_markdown
    from explorer.scene.runs import make_road, prepare, run_notes
    from models import load_tyre, rdf
    from tests.conftest import MANUAL_TYRE

    tyre = load_tyre(MANUAL_TYRE)
    assert tyre.params["ROAD_INCREMENT"] == pytest.approx(0.1)
    road = rdf.read_rdf(ROADS / road_file)
    inputs = RunInputs(road_kind="session", speed=10.0, distance=0.1)  # the tab's defaults
    assert inputs.increment is None
    prepared = prepare(tyre, make_road(inputs, road), inputs)
    assert prepared.run.increment == pytest.approx(increment)
    assert prepared.effective_road.increment == pytest.approx(increment)  # drawn as run
    # the command line, without --increment, on the same files
    out = tmp_path / "run.csv"
    assert main(["swift", str(MANUAL_TYRE), "--road", str(ROADS / road_file), "-o", str(out),
                 "--speed", "10", "--duration", "0.01"]) == 0
    cli_notes = [line.split(": note: ", 1)[1] for line in capsys.readouterr().err.splitlines()
                 if ": note: " in line]
    tab_notes = run_notes(prepared.run)
    if says is None:
        assert tab_notes == [] and not any("sampled every" in n for n in cli_notes)
        assert notes_markdown(tab_notes) == ""
        return
    cli_line = next(n for n in cli_notes if says in n)
    tab_line = next(n for n in tab_notes if says in n)
    assert "50 mm" in tab_line and tab_line.count("\n") == 0
    # the same line, in the tab's words: it has no --increment option of its own
    assert tab_line == cli_line.replace("--increment sets it",
                                        "the command line's --increment sets it")
    assert f"- {tab_line}" in notes_markdown(tab_notes)


def test_an_increment_given_is_used_as_given():
    from explorer.scene.runs import make_road, simulate
    from models import load_tyre, rdf
    from tests.conftest import MANUAL_TYRE

    road = rdf.read_rdf(ROADS / "cleat_10x50mm.rdf")
    inputs = RunInputs(road_kind="session", distance=0.1, increment=0.01)
    run = simulate(load_tyre(MANUAL_TYRE), make_road(inputs, road), inputs)
    assert run.increment == 0.01 and not any("sampled every" in n for n in run.notes)
