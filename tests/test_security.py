"""The explorer's server against what a foreign page or a hostile program could send
(issue 11, "Security and availability of the server"): raw HTTP and websocket clients
against a server on 127.0.0.1 with port 0 (explorer.server_guard is what holds).
"""

from __future__ import annotations

import gc
import http.client
import logging
import math
import os
import uuid

import pytest
import websockets.exceptions

from explorer.app import ExplorerApp
from explorer.server_guard import (
    DEFAULT_UPLOAD_CAP,
    Access,
    set_upload_cap,
    upload_cap,
    value_refusal,
)
from tests.viser_wire import RawTab, connect
from tests.waiting import loop_barrier, wait_until

MiB = 2**20
GUARD_LOG = "explorer.server_guard"


@pytest.fixture(scope="module")
def app():
    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False)
    try:
        yield app
    finally:
        app.stop()


@pytest.fixture(scope="module")
def token_app():
    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False, token=True)
    try:
        yield app
    finally:
        app.stop()


def open_tab(app, **options) -> tuple[RawTab, object]:
    """A raw client whose GUI the server has built: (client, its TabView)."""
    before = set(app.views)
    tab = RawTab(connect(app.port, **options))
    new = wait_until(lambda: set(app.views) - before, what="a TabView for the raw client")
    return tab, app.views[new.pop()]


def http_get(port: int, path: str = "/", headers: dict | None = None):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=20)
    conn.request("GET", path, headers=headers or {})
    response = conn.getresponse()
    response.read()
    conn.close()
    return response


def handshake(port: int, headers: dict) -> int:
    """Status of a websocket opening handshake with these headers (as a browser sends)."""
    base = {"Upgrade": "websocket", "Connection": "Upgrade", "Sec-WebSocket-Version": "13",
            "Sec-WebSocket-Key": "dGhlIHNhbXBsZSBub25jZQ==",
            "Sec-WebSocket-Protocol": "viser-v1.1.1"}
    return http_get(port, "/", {**base, **headers}).status


def uuid_of(handle) -> str:
    return handle._impl.uuid


def rss() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


# -- who may connect -------------------------------------------------------------------------
def test_a_foreign_origin_cannot_open_the_websocket(app):
    with pytest.raises(websockets.exceptions.InvalidStatus) as refused:
        connect(app.port, origin="http://evil.example")
    assert refused.value.response.status_code == 403
    # the explorer's own page origin is accepted, and receives the GUI
    tab, _view = open_tab(app, origin=f"http://127.0.0.1:{app.port}")
    tab.close()


def test_a_dns_rebinding_host_is_refused(app):
    port = app.port
    assert handshake(port, {"Host": f"rebind.example:{port}"}) == 403
    assert http_get(port, "/", {"Host": f"rebind.example:{port}"}).status == 403
    assert handshake(port, {"Host": f"localhost:{port}",
                            "Origin": f"http://localhost:{port}"}) == 101
    for name in ("127.0.0.1", "localhost", "[::1]"):
        assert http_get(port, "/", {"Host": f"{name}:{port}"}).status == 200
    assert http_get(port, "/", {"Host": f"localhost:{port + 1}"}).status == 403
    assert http_get(port, "/", {"Origin": "null"}).status == 403


def test_the_token_is_taken_from_the_page_load_and_carried_by_a_cookie(token_app):
    port, token = token_app.port, token_app.token
    assert token and token_app.url.endswith(f"/?token={token}")
    assert http_get(port).status == 403
    assert http_get(port, f"/?token={token}x").status == 403
    page = http_get(port, f"/?token={token}")
    assert page.status == 200
    cookie = page.getheader("Set-Cookie")
    name = f"dte_token_{port}"
    assert cookie.startswith(f"{name}={token};")
    assert "HttpOnly" in cookie and "SameSite=Strict" in cookie
    # the websocket (viser's client drops the query string) needs the cookie
    assert handshake(port, {}) == 403
    assert handshake(port, {"Cookie": f"{name}=wrong"}) == 403
    assert handshake(port, {"Cookie": f"other=1; {name}={token}"}) == 101
    assert http_get(port, "/", {"Cookie": f"{name}={token}"}).status == 200
    tab, _view = open_tab(token_app, cookie=f"{name}={token}")
    tab.close()


def test_the_access_rules_by_host():
    loop = Access("127.0.0.1")
    assert loop.allowed_host("localhost:8080", 8080) and loop.allowed_host("[::1]:8080", 8080)
    assert not loop.allowed_host("localhost:8081", 8080) and not loop.allowed_host(None, 8080)
    assert not loop.allowed_origin("http://localhost.evil.example:8080", None, 8080)
    assert not loop.allowed_origin("https://localhost:8080", None, 8080)
    lan = Access("192.168.1.20", token="t")
    assert lan.allowed_host("192.168.1.20:80", 80) and lan.allowed_host("192.168.1.20", 80)
    assert not lan.allowed_host("localhost:80", 80)
    anywhere = Access("0.0.0.0", token="t")  # any Host, but the Origin must be that Host
    assert anywhere.allowed_host("my-laptop:8080", 8080)
    assert anywhere.allowed_origin("http://my-laptop:8080", "my-laptop:8080", 8080)
    assert not anywhere.allowed_origin("http://evil.example", "my-laptop:8080", 8080)


def test_a_wildcard_host_needs_the_token_and_accepts_any_host_name():
    app = ExplorerApp(host="0.0.0.0", port=0, verbose=False)
    try:
        port, token = app.port, app.token
        assert token, "a wildcard host has a token by default"
        assert http_get(port, "/", {"Host": f"my-laptop:{port}"}).status == 403
        assert http_get(port, f"/?token={token}", {"Host": f"my-laptop:{port}"}).status == 200
        cookie = {"Cookie": f"dte_token_{port}={token}"}
        assert handshake(port, {"Host": f"my-laptop:{port}",
                                "Origin": f"http://my-laptop:{port}", **cookie}) == 101
        assert handshake(port, {"Host": f"my-laptop:{port}", "Origin": "http://evil.example",
                                **cookie}) == 403
    finally:
        app.stop()


# -- what a connected client may send ----------------------------------------------------------
def test_malformed_frames_and_share_requests_are_one_log_line_each(app, caplog, capfd):
    tab, view = open_tab(app)
    fz = uuid_of(view.inputs.sliders["Fz"])
    caplog.clear()
    with caplog.at_level(logging.WARNING):
        tab.send_raw("a text frame")
        tab.send_raw(b"\xc1\xff not msgpack")
        tab.send_raw(b"\x93\x01\x02\x03")  # a msgpack list
        tab.send("NoSuchMessage")
        tab.send("GuiUpdateMessage", uuid=5, updates=1)
        tab.send("GuiUpdateMessage", uuid=fz, updates={"no_such_prop": 1})
        tab.send("GuiUpdateMessage", uuid=fz, updates={"value": 1.0}, no_such_field=1)
        tab.send("FileTransferPart", source_component_uuid=None, transfer_uuid="t",
                 part_index="x", content=b"")
        tab.send("ShareUrlRequest")
        tab.send("ShareUrlDisconnect")
        # the connection still works afterwards: a valid value is applied
        tab.send("GuiUpdateMessage", uuid=fz, updates={"value": 3210.0})
        wait_until(lambda: view.session.point.Fz == 3210.0, what="the valid update")
    guard_lines = [r for r in caplog.records if r.name == GUARD_LOG]
    assert len(guard_lines) == 10, [r.getMessage() for r in guard_lines]
    assert all(r.exc_info is None for r in caplog.records)
    assert sum("ShareUrl" in r.getMessage() for r in guard_lines) == 2
    assert app.server._share_tunnel is None  # no tunnel process was started
    # A viser task that failed on one of the frames would print its traceback when it is
    # collected: every task queued before has run once the loop has run a later callback.
    loop_barrier(app.server.get_event_loop())
    gc.collect()
    assert "Traceback" not in capfd.readouterr().err
    tab.close()


@pytest.mark.parametrize("value", [1e9, -5.0, math.nan, math.inf, "4000", True])
def test_a_value_outside_its_controls_range_is_refused_with_a_message(app, value, caplog):
    tab, view = open_tab(app)
    slider = view.inputs.sliders["Fz"]
    before = view.session.point.Fz
    with caplog.at_level(logging.WARNING):
        tab.send("GuiUpdateMessage", uuid=uuid_of(slider), updates={"value": value})
        refusal = tab.wait_for(lambda m: m.get("type") == "NotificationShowMessage"
                               and m["props"]["title"] == "Value refused")
    assert "Fz (N)" in refusal["props"]["body"]
    assert view.session.point.Fz == before and slider.value == before  # not clamped either
    # the browser is set back to the server's value
    tab.wait_for(lambda m: m.get("type") == "GuiUpdateMessage" and m["uuid"] == uuid_of(slider)
                 and m["updates"].get("value") == before)
    assert sum(r.name == GUARD_LOG for r in caplog.records) == 1
    tab.close()


def test_a_crafted_swift_distance_is_refused_before_any_run(app):
    tab, view = open_tab(app)
    tab.send("GuiUpdateMessage", uuid=uuid_of(view.swift.open_button), updates={"value": True})
    wait_until(lambda: view.swift.scene_panel is not None, timeout=60, what="the SWIFT panel")
    panel = view.swift.scene_panel
    tab.send("GuiUpdateMessage", uuid=uuid_of(panel.distance), updates={"value": 4000.0})
    tab.wait_for(lambda m: m.get("type") == "NotificationShowMessage"
                 and "Distance [m]" in m["props"]["body"])
    assert panel.distance.value == 2.0 and panel.inputs().distance == 2.0
    tab.close()


def test_value_refusal_rules():
    class Impl:
        def __init__(self, value, **props):
            self.value, self.props = value, type("P", (), props)()

    assert value_refusal(Impl(1.0, min=0.0, max=2.0), 2.0 + 1e-9) is None  # browser rounding
    assert value_refusal(Impl(1.0, min=0.0, max=2.0), 2.01) is not None
    assert value_refusal(Impl(1.0, min=None, max=None), 1e300) is None  # an unbounded box
    assert value_refusal(Impl("a", options=("a", "b")), "c") is not None
    assert value_refusal(Impl("a"), "x" * 20_000) is not None
    assert value_refusal(Impl(False), 1) is not None
    assert value_refusal(Impl((0.0, 1.0), min=0.0, max=1.0), [0.5]) is not None
    assert value_refusal(Impl((0.0, 1.0), min=0.0, max=1.0), [0.2, 0.5]) is None


# -- uploads ---------------------------------------------------------------------------------
def start_upload(tab: RawTab, component: str, size: int, parts: int | None = None,
                 name: str = "big.tir") -> str:
    transfer = str(uuid.uuid4())
    tab.send("FileTransferStartUpload", source_component_uuid=component,
             transfer_uuid=transfer, filename=name, mime_type="",
             part_count=parts if parts is not None else max(1, -(-size // (512 * 1024))),
             size_bytes=size)
    return transfer


def send_parts(tab: RawTab, component: str, transfer: str, count: int, nbytes: int,
               first: int = 0) -> None:
    chunk = b"$" * nbytes
    for i in range(first, first + count):
        tab.send("FileTransferPart", source_component_uuid=component, transfer_uuid=transfer,
                 part_index=i, content=chunk)


def settle(tab: RawTab, view, fz: float) -> None:
    """Return when the server has handled every message ``tab`` sent so far and what it
    sent because of them has arrived: it handles one client's messages in order, and the
    redraw of a new load ``fz`` sends chart data after anything those caused."""
    since = len(tab.messages())
    tab.send("GuiUpdateMessage", uuid=uuid_of(view.inputs.sliders["Fz"]),
             updates={"value": fz})
    tab.wait_for(lambda m: m.get("type") == "GuiUpdateMessage"
                 and "data" in (m.get("updates") or {}), since=since)


def assert_refused_once(tab: RawTab, view, transfer: str, size: int) -> dict:
    refusal = tab.wait_for(lambda m: m.get("type") == "NotificationShowMessage"
                           and m["props"]["title"] == "Upload refused")
    settle(tab, view, 3900.0)  # anything else the upload would have said is here
    assert len(tab.notifications("Upload refused")) == 1, "told once"
    acks = [m for m in tab.messages("FileTransferPartAck") if m["transfer_uuid"] == transfer]
    # the browser's upload state ends without "File uploaded successfully." (which its
    # client shows for an acknowledgement of exactly the total)
    assert acks and all(a["transferred_bytes"] != a["total_bytes"] for a in acks)
    assert acks[-1]["transferred_bytes"] > acks[-1]["total_bytes"] == size
    assert any(m["uuid"] == f"upload-{transfer}"
               for m in tab.messages("RemoveNotificationMessage"))
    return refusal


def test_an_upload_announced_too_large_is_refused_at_once_and_memory_stays_flat(app):
    tab, view = open_tab(app)
    component = uuid_of(view.file_panel.upload)
    tyre = view.session.tyre
    start = rss()
    transfer = start_upload(tab, component, 150 * 10**6)
    refusal = assert_refused_once(tab, view, transfer, 150 * 10**6)
    assert "at most 5.0 MiB" in refusal["props"]["body"]
    send_parts(tab, component, transfer, 120, MiB)  # what the client sends anyway: dropped
    wait_until(lambda: app.guard.refusals and not view.client.gui._current_file_upload_states,
               what="no upload state")
    tab.send("GuiUpdateMessage", uuid=uuid_of(view.inputs.sliders["Fz"]), updates={"value": 4100.0})
    wait_until(lambda: view.session.point.Fz == 4100.0, what="the parts to be consumed")
    assert rss() - start < 40 * MiB, f"memory grew {(rss() - start) / MiB:.0f} MiB"
    assert view.session.tyre is tyre  # the tyre is kept
    tab.close()


def test_a_never_finishing_upload_is_refused_when_it_passes_its_size(app):
    tab, view = open_tab(app)
    component = uuid_of(view.file_panel.upload)
    start = rss()
    transfer = start_upload(tab, component, 4 * MiB, parts=8)  # within the cap
    send_parts(tab, component, transfer, 8, 3 * MiB // 2)  # parts three times their size
    assert_refused_once(tab, view, transfer, 4 * MiB)
    send_parts(tab, component, transfer, 150, MiB)  # and on and on
    tab.send("GuiUpdateMessage", uuid=uuid_of(view.inputs.sliders["Fz"]), updates={"value": 4200.0})
    wait_until(lambda: view.session.point.Fz == 4200.0, what="the parts to be consumed")
    assert not view.client.gui._current_file_upload_states, "the partial data are dropped"
    assert rss() - start < 40 * MiB, f"memory grew {(rss() - start) / MiB:.0f} MiB"
    assert len(tab.notifications("Upload refused")) == 1
    tab.close()


def test_protocol_breaking_uploads_are_refused(app):
    tab, view = open_tab(app)
    component = uuid_of(view.file_panel.upload)
    bad = start_upload(tab, component, MiB, parts=10**6)  # a million parts for 1 MiB
    tab.wait_for(lambda m: m.get("type") == "NotificationShowMessage"
                 and "not possible" in m["props"]["body"])
    transfer = start_upload(tab, component, MiB, parts=2)
    send_parts(tab, component, transfer, 1, 1000)
    send_parts(tab, component, transfer, 1, 1000)  # part 0 again
    tab.wait_for(lambda m: m.get("type") == "NotificationShowMessage"
                 and "out of order" in m["props"]["body"])
    assert bad != transfer and not view.client.gui._current_file_upload_states
    tab.close()


def test_empty_uploads_take_no_upload_slot(app):
    tab, view = open_tab(app)
    component = uuid_of(view.file_panel.upload)
    for _ in range(6):  # more than MAX_TRANSFERS
        start_upload(tab, component, 0, parts=0, name="empty.tir")
    transfer = start_upload(tab, component, 1000, parts=1)
    send_parts(tab, component, transfer, 1, 1000)
    tab.wait_for(lambda m: m.get("type") == "FileTransferPartAck"
                 and m["transfer_uuid"] == transfer and m["transferred_bytes"] == 1000)
    assert not tab.notifications("Upload refused")
    tab.close()


def test_each_upload_control_has_its_own_cap(app):
    tab, view = open_tab(app)
    assert upload_cap(uuid_of(view.file_panel.upload)) == 5 * MiB
    assert upload_cap("no-such-control") == DEFAULT_UPLOAD_CAP
    set_upload_cap(view.file_panel.upload, 64 * MiB)
    try:
        transfer = start_upload(tab, uuid_of(view.file_panel.upload), 10 * MiB)
        send_parts(tab, uuid_of(view.file_panel.upload), transfer, 1, 512 * 1024)
        ack = tab.wait_for(lambda m: m.get("type") == "FileTransferPartAck"
                           and m["transfer_uuid"] == transfer)
        assert ack["transferred_bytes"] == 512 * 1024  # under its own cap: accepted
        assert not tab.notifications("Upload refused")
    finally:
        set_upload_cap(view.file_panel.upload, 5 * MiB)
    tab.close()


def test_a_good_upload_still_loads(app):
    from tests.conftest import PRESETS

    tab, view = open_tab(app)
    content = (PRESETS / "tyres" / "mf52_205_60R15_car.tir").read_bytes()
    transfer = start_upload(tab, uuid_of(view.file_panel.upload), len(content), parts=1,
                            name="<img src=x>.tir")
    tab.send("FileTransferPart", source_component_uuid=uuid_of(view.file_panel.upload),
             transfer_uuid=transfer, part_index=0, content=content)
    wait_until(lambda: view.session.tyre.document.name == "<img src=x>.tir",
               what="the upload to load")
    wait_until(lambda: "img" in view.file_panel.file_info.content, what="the file info")
    # user text in markdown is text: no tag survives (see test_markup for the rules)
    for markdown in (view.file_panel.file_info.content, view.summary.header.content):
        assert "<img" not in markdown and "&#60;img src&#61;x&#62;" in markdown
    tab.close()


# -- the serve command -----------------------------------------------------------------------
@pytest.fixture
def serve_once(monkeypatch):
    """Run `tyre-explorer serve ...` until the app would serve forever; the app is kept."""
    started = []

    def stop_instead(self):
        started.append(self)
        self.stop()

    monkeypatch.setattr(ExplorerApp, "serve_forever", stop_instead)

    def run(*argv: str):
        from explorer.cli import main

        assert main(["serve", *argv]) == 0
        return started[-1]

    return run


def test_serve_on_every_interface_warns_and_prints_the_address_with_the_token(
        serve_once, capsys):
    app = serve_once("--host", "0.0.0.0", "--port", "0")
    out, err = capsys.readouterr()
    assert "reachable from the network" in err
    assert app.token and f"/?token={app.token}" in out
    assert f"http://127.0.0.1:{app.port}/?token={app.token}" in out


def test_serve_on_loopback_needs_no_token_unless_asked(serve_once, capsys):
    app = serve_once("--port", "0")
    out, err = capsys.readouterr()
    assert app.token is None and "token" not in out and "warning" not in err
    app = serve_once("--port", "0", "--token")
    out, _err = capsys.readouterr()
    assert app.token and f"?token={app.token}" in out


def test_a_frame_larger_than_any_the_gui_sends_closes_that_connection_only(app, capfd):
    tab, view = open_tab(app)
    other, other_view = open_tab(app)
    tab.send_raw(b"\x00" * (3 * MiB))  # over the 2 MiB frame limit
    wait_until(lambda: view.client.client_id not in app.server.get_clients(),
               what="the connection to close")
    other.send("GuiUpdateMessage", uuid=uuid_of(other_view.inputs.sliders["Fz"]),
               updates={"value": 3900.0})
    wait_until(lambda: other_view.session.point.Fz == 3900.0, what="the other tab")
    assert "Traceback" not in capfd.readouterr().err
    other.close()
