"""A λ slider whose edit the checker refuses goes back to the value in force, and the tab
says why (explorer.panels.tyre, models.param_checks.check_edit), driven over viser's wire."""

from __future__ import annotations

import re

import pytest

from explorer.app import ExplorerApp
from tests.conftest import PRESETS
from tests.test_security import open_tab, uuid_of

# PKX3 = 300: K_x = … exp(p_Kx3·df_z) (22) stays finite for λFz0 = 1, overflows once
# λFz0 = 0.1 makes df_z (14) reach 21 at FZMAX.
STEEP = re.sub(r"(?m)^PKX3\s*=.*$", "PKX3 = 300",
               (PRESETS / "tyres" / "mf52_205_60R15_car.tir").read_text())


@pytest.fixture
def steep_app(tmp_path):
    path = tmp_path / "steep.tir"
    path.write_text(STEEP, encoding="utf-8")
    app = ExplorerApp(path, host="127.0.0.1", port=0, verbose=False)
    try:
        yield app
    finally:
        app.stop()


def test_a_refused_lambda_edit_puts_the_slider_back(steep_app):
    tab, view = open_tab(steep_app)
    slider = view.tyre_controls.lambdas["LFZO"]
    assert slider.value == 1.0 and slider.min <= 0.1
    since = len(tab.messages())
    tab.send("GuiUpdateMessage", uuid=uuid_of(slider), updates={"value": 0.1})
    notice = tab.wait_for(lambda m: m.get("type") == "NotificationShowMessage"
                          and m["props"]["title"] == "Not applied", since=since)
    assert "overflow" in notice["props"]["body"] and "LFZO" in notice["props"]["body"]
    assert view.session.edits() == [] and view.session.value("LFZO") == 1.0
    # the browser is told the slider's value in force
    tab.wait_for(lambda m: m.get("type") == "GuiUpdateMessage" and m.get("uuid") == uuid_of(slider)
                 and m.get("updates", {}).get("value") == 1.0, since=since)
    assert slider.value == 1.0
    tab.close()
