"""An edit in the Parameters tab that makes the set impossible is refused in the tab with
the checker's message (models.param_checks.check_edit), and nothing changes."""

from __future__ import annotations

from tests.browser.conftest import click, labelled
from tests.waiting import wait_until


def _open_tab(page, name: str) -> None:
    click(page, page.get_by_role("tab", name=name, exact=True).first)


def _apply(page, key: str, value: str, meaning: str) -> None:
    search = labelled(page, "Search")
    search.fill(key)
    search.press("Enter")
    page.get_by_text(meaning).first.wait_for(timeout=10_000)
    box = labelled(page, "Value (SI)")
    box.fill(value)
    box.press("Enter")
    click(page, page.get_by_role("button", name="Apply value"))


def test_an_inverted_load_range_is_refused_in_the_tab(open_page, artifacts_dir):
    page = open_page()
    session = page.view.session
    _open_tab(page, "Parameters")
    _apply(page, "FZMIN", "20000", "Minimum valid wheel load")
    notice = page.locator(".mantine-Notification-root").filter(has_text="Not applied")
    notice.first.wait_for(timeout=30_000)
    text = notice.first.inner_text()
    assert "FZMIN = 20000 is above FZMAX" in text and "the edit is not applied" in text
    page.screenshot(path=artifacts_dir / "gui_edit_refused.png")
    assert session.edits() == [] and session.tyre.params["FZMIN"] != 20000.0
    # a possible value of the same key still applies
    _apply(page, "FZMIN", "300", "Minimum valid wheel load")
    wait_until(lambda: session.edits() == [("FZMIN", session.baseline.params["FZMIN"], 300.0)],
               what="the edit FZMIN = 300")
    assert page.errors == []
