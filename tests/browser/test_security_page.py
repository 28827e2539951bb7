"""The security of the explorer as the page sees it (issue 11): the per-launch token on the
page load and its cookie, an oversized upload refused once without "uploaded
successfully", and HTML in a file name shown as text."""

from __future__ import annotations

import shutil

import pytest

from tests.browser.conftest import _wait_for_new_view, click, dismiss_notifications
from tests.conftest import PRESETS

# Records the text of every notification the page ever shows (a MutationObserver: even one
# that is replaced within a frame is seen).
RECORD_NOTIFICATIONS = """() => {
    window.__notes = new Set();
    const grab = () => document.querySelectorAll('.mantine-Notification-root')
        .forEach(n => window.__notes.add(n.innerText));
    new MutationObserver(grab).observe(document.body,
        {subtree: true, childList: true, characterData: true});
}"""


def notes(page) -> list[str]:
    return page.evaluate("() => Array.from(window.__notes)")


@pytest.fixture(scope="module")
def token_app():
    from explorer.app import ExplorerApp

    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False, token=True)
    try:
        yield app
    finally:
        app.stop()


def test_the_token_page_load_sets_an_httponly_strict_cookie(chromium, token_app):
    page = chromium.new_page()
    try:
        bare = f"http://127.0.0.1:{token_app.port}/"
        response = page.goto(bare)
        assert response.status == 403 and "token" in page.inner_text("body")
        before = set(token_app.views)
        page.goto(token_app.url)  # …/?token=…, as printed by `serve`
        view = _wait_for_new_view(token_app, before)  # the websocket got in: the GUI is built
        page.wait_for_function(
            "() => Object.keys(window.__viserTestpoints?.uplots ?? {}).length > 0",
            timeout=30_000)
        name = f"dte_token_{token_app.port}"
        cookie = next(c for c in chromium.cookies(bare) if c["name"] == name)
        assert cookie["value"] == token_app.token
        assert cookie["httpOnly"] and cookie["sameSite"] == "Strict"
        assert name not in page.evaluate("() => document.cookie")  # out of the page's reach
        # a reload without the token works from the cookie
        before = set(token_app.views)
        assert page.goto(bare).status == 200
        _wait_for_new_view(token_app, before)
        assert view is not None
    finally:
        page.close()
        chromium.clear_cookies()


def test_an_oversized_upload_is_refused_once_and_the_button_works_again(open_page, tmp_path):
    page = open_page()
    view = page.view
    click(page, page.get_by_role("tab", name="File"))
    dismiss_notifications(page)
    page.evaluate(RECORD_NOTIFICATIONS)
    big = tmp_path / "big.tir"
    big.write_bytes(b"$" * (6 * 2**20))
    tyre = view.session.tyre
    page.locator("input[type=file]").first.set_input_files(str(big))
    page.wait_for_function(
        "() => Array.from(window.__notes).some(t => t.includes('Upload refused'))",
        timeout=30_000)
    refusals = [t for t in notes(page) if "Upload refused" in t]
    assert len(refusals) == 1 and "at most 5.0 MiB" in refusals[0], notes(page)
    assert not any("successfully" in t for t in notes(page)), notes(page)
    assert view.session.tyre is tyre
    button = page.get_by_role("button", name="Upload .tir")
    page.wait_for_function("(b) => !b.disabled", arg=button.element_handle(), timeout=10_000)
    page.wait_for_function(  # viser's own progress notice is closed
        "() => !Array.from(document.querySelectorAll('.mantine-Notification-root'))"
        ".some(n => n.innerText.includes('Uploading big.tir'))", timeout=10_000)
    # the same button takes a good file afterwards
    good = tmp_path / "car.tir"
    shutil.copy(PRESETS / "tyres" / "mf52_205_60R15_car.tir", good)
    page.locator("input[type=file]").first.set_input_files(str(good))
    page.wait_for_function(
        "() => Array.from(window.__notes).some(t => t.includes('Loaded'))", timeout=30_000)
    assert view.session.tyre.document.name == "car.tir"


def test_html_in_a_file_name_is_shown_as_text(open_page, tmp_path):
    page = open_page()
    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    click(page, page.get_by_role("tab", name="File"))
    name = "<img src=x onerror=window.__xss=1>.tir"
    hostile = tmp_path / name
    shutil.copy(PRESETS / "tyres" / "mf52_205_60R15_car.tir", hostile)
    page.locator("input[type=file]").first.set_input_files(str(hostile))
    page.get_by_role("heading", name=name).wait_for(timeout=30_000)  # the File tab's title
    page.wait_for_function(  # the header of the controls too
        "(n) => document.body.innerText.split(n).length > 2", arg=name, timeout=30_000)
    assert page.locator("img[src='x']").count() == 0
    assert page.evaluate("() => window.__xss") is None
    assert not [u for u in requests if u.rstrip("/").endswith("/x")]


def test_a_typed_value_beyond_the_slider_is_refused_not_clamped(open_page):
    from tests.browser.conftest import number_box

    page = open_page()
    view = page.view
    page.evaluate(RECORD_NOTIFICATIONS)
    before = view.session.point.Fz
    box = number_box(page, "Fz (N)")
    box.fill(str(int(view.inputs.sliders["Fz"].max) + 3000))
    box.press("Enter")
    page.wait_for_function(
        "() => Array.from(window.__notes).some(t => t.includes('Value refused'))",
        timeout=30_000)
    assert any("Fz (N)" in t and "outside its range" in t for t in notes(page))
    page.wait_for_function(
        "([el, v]) => Number(el.value) === v", arg=[box.element_handle(), before],
        timeout=10_000)  # the box shows the value the server keeps
    assert view.session.point.Fz == before
