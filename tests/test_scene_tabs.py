"""Closing and opening the SWIFT view again (its buttons, or leaving and coming back to the
tab: explorer.panels.swift.TAB_HOOK clicks them), without a browser: a raw websocket
client has the server build its tab, and the tab's buttons' callbacks are called as the
clicks would call them. The browser side is tests/browser/test_swift_tabs.py."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from explorer.panels.swift import CLOSE_LABEL, OPEN_LABEL, TAB_HOOK, TAB_LABEL
from tests.viser_wire import RawTab, connect
from tests.waiting import wait_until


@pytest.fixture(scope="module")
def app():
    from explorer.app import ExplorerApp

    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False)
    try:
        yield app
    finally:
        app.stop()


@pytest.fixture
def view(app):
    before = set(app.views)
    tab = RawTab(connect(app.port))
    try:
        wait_until(lambda: set(app.views) - before, 30, what="the tab's GUI")
        yield app.views[(set(app.views) - before).pop()]
    finally:
        tab.close()


def _finished(panel) -> bool:
    return panel._prepared is not None and not panel._runs.pending


def _switch(panel, key: str, on: bool) -> None:
    """A layer's checkbox, as the browser's click reports it."""
    panel._on_layer(key, SimpleNamespace(target=SimpleNamespace(value=on)))


def test_the_hook_clicks_the_tabs_own_buttons():
    """The page handler finds the tab and the buttons by the labels the GUI uses."""
    assert f"title=&quot;{TAB_LABEL}&quot;" in TAB_HOOK
    assert f"button('{CLOSE_LABEL}')" in TAB_HOOK and f"button('{OPEN_LABEL}')" in TAB_HOOK
    assert "<script" not in TAB_HOOK  # viser's HTML element runs none: an onerror handler
    handler = TAB_HOOK.split('onerror="', 1)[1].rsplit('"', 1)[0]
    assert '"' not in handler  # one attribute value: the selector's quotes are entities


def test_a_closed_view_comes_back_as_it_was_left(view):
    swift = view.swift
    swift._on_open(None)
    panel = swift.scene_panel
    wait_until(lambda: _finished(panel), 120, what="the first run")
    panel.set_playing(False)
    panel.exaggeration.value = 12.0
    _switch(panel, "springs", False)
    panel.show_time(float(panel._prepared.anim.t[40]))
    prepared, t = panel._prepared, panel._t

    swift._on_close(None)
    assert swift.scene_panel is None and panel._stop.is_set()
    assert panel._scene is None  # the /swift nodes are removed
    assert swift.kept is not None and swift.kept.prepared is prepared

    swift._on_open(None)
    again = swift.scene_panel
    assert again is not None and again is not panel
    # shown again at once, from the kept run: nothing simulated
    assert again._prepared is prepared and again._scene is not None
    assert not again._runs.pending
    assert again._t == pytest.approx(t)
    assert again.exaggeration.value == 12.0 and not again._playing
    assert again.play_button.label == "Play"
    assert not again._layers["springs"] and not again._scene.layer_on("springs")
    assert again.layer_boxes["springs"].value is False
    assert again.inputs() == prepared.inputs
    swift._on_close(None)


def test_a_view_kept_over_another_tyre_runs_again_with_the_inputs_kept(view):
    swift = view.swift
    swift._on_open(None)
    panel = swift.scene_panel
    wait_until(lambda: _finished(panel), 120, what="the first run")
    panel.speed.value = 12.5  # set from here: no run of its own (callbacks skip it)
    panel.request_run()
    wait_until(lambda: _finished(panel) and panel._prepared.inputs.speed == 12.5, 120,
               what="the 12.5 m/s run")
    prepared = panel._prepared
    swift._on_close(None)
    view.session.edit("LMUX", 0.9)  # the tab's tyre changes while the view is closed
    swift._on_open(None)
    again = swift.scene_panel
    assert again._prepared is None  # not the stale run: a new one is under way
    wait_until(lambda: _finished(again), 120, what="the run on the edited tyre")
    assert again._prepared is not prepared
    assert again._prepared.inputs.speed == 12.5  # the inputs kept
    # the kept run is now the newest earlier run's trace (as after any new run)
    assert len(again._previous) >= 1
    newest = next(iter(again._previous))
    assert newest.inputs == prepared.inputs
    swift._on_close(None)
    assert again._stop.is_set()  # nothing left running: the playback thread stops
