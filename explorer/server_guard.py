"""The explorer's guard on viser's websocket server: who may connect, what it may send.

viser 1.1.1 serves its page and websocket on one port and checks neither the Origin nor
the Host of a request, so any web page the user opens (or a DNS-rebinding host name)
could drive the explorer and download the loaded tyre. Its upload handling buffers a
whole file before the application sees it, it forwards a share-URL request (which
starts a tunnel process) from any client, and a malformed frame ends in a traceback.
viser has no hook for any of this, so this module is the one place (with
``explorer.plots.send_data`` on the drawing side) that reaches into viser's internals:

- :func:`guarded_server` constructs the ``viser.ViserServer``. While it does, the call
  that viser's ``WebsockServer`` makes to ``websockets.asyncio.server.serve`` (from its
  background thread, before the constructor returns) is wrapped: :class:`Access` checks
  every HTTP request and websocket handshake first (:meth:`Guard.process_request`), the
  frame size is bounded, and viser's connection handler is given a
  :class:`GuardedConnection` whose ``recv()`` passes on only messages that pass
  :meth:`Guard.admit`. If the wrapping did not engage (another viser version), the
  server is stopped and an error raised: the explorer never runs unguarded.
- Access: Host must name the address the server was started on (the loopback names for
  a loopback ``--host``; any for a wildcard, which then needs the token); an Origin, when
  sent, must be that same address. With a token (on by default for a non-loopback
  host), a page load carrying ``?token=…`` sets an HttpOnly, SameSite=Strict cookie
  (viser's client drops the query string when it opens the websocket); every other
  request and the websocket handshake need the cookie.
- Messages: text frames, frames that do not decode, unknown message types and messages
  whose fields have the wrong types are dropped with one log line each; the share-URL
  messages are dropped (the GUI never sends them); a GUI value outside its control's
  range (min/max, options, finite numbers, bounded text) is refused with a notification
  and one log line, and the control is set back to the server's value.
- Uploads: each upload control has a cap (:func:`set_upload_cap`, default
  :data:`DEFAULT_UPLOAD_CAP`); an upload is refused as soon as its announced size or
  the bytes received pass it, or it breaks the protocol; its partial data are dropped,
  the browser's progress notice is closed (never "uploaded successfully") and the tab is
  told once why.
"""

from __future__ import annotations

import asyncio
import contextlib
import dataclasses
import hmac
import http
import http.cookies
import ipaddress
import logging
import math
import secrets
import threading
from collections import OrderedDict
from collections.abc import Callable, Iterator
from typing import Any
from urllib.parse import parse_qs, urlsplit

import msgspec

log = logging.getLogger(__name__)

MiB = 2**20
DEFAULT_UPLOAD_CAP = 5 * MiB  # an upload control without its own cap (.tir, .rdf)
TYRE_FILE_CAP = 5 * MiB  # .tir and .rdf uploads
MEASURED_DATA_CAP = 64 * MiB  # a measured-data upload (CSV)
MAX_FRAME_BYTES = 2 * MiB  # one websocket frame; viser's client sends uploads in 512 KiB parts
MIN_PART_BYTES = 16 * 1024  # an announced part count above size / this is not viser's client
MAX_TRANSFERS = 4  # uploads in flight per tab
MAX_TEXT_CHARS = 10_000  # a text field's value
REFUSED_MEMORY = 64  # transfer ids remembered per tab as refused (their parts are dropped)
LOOPBACK_NAMES = ("127.0.0.1", "localhost", "[::1]")
WILDCARD_HOSTS = ("0.0.0.0", "::", "")
IGNORED_MESSAGES = ("ShareUrlRequest", "ShareUrlDisconnect")  # would start a tunnel process
VISER_HTTP_HANDLER = "viser_http_server"  # viser 1.1.1's process_request, by name
TOKEN_COOKIE = "dte_token_{port}"  # cookies are not port-scoped: one name per port


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def is_wildcard(host: str) -> bool:
    return host in WILDCARD_HOSTS


def new_token() -> str:
    return secrets.token_urlsafe(24)


# -- upload caps -------------------------------------------------------------------------
_upload_caps: dict[str, int] = {}  # upload control uuid -> cap in bytes
_caps_lock = threading.Lock()


def set_upload_cap(handle, nbytes: int) -> None:
    """The largest file (bytes) the upload control ``handle`` accepts; larger are refused
    while they arrive (before they are buffered)."""
    if nbytes < 0:
        raise ValueError(f"upload cap {nbytes} < 0")
    with _caps_lock:
        _upload_caps[handle._impl.uuid] = int(nbytes)


def upload_cap(component_uuid: str) -> int:
    with _caps_lock:
        return _upload_caps.get(component_uuid, DEFAULT_UPLOAD_CAP)


def _mib(nbytes: float) -> str:
    return f"{nbytes / MiB:.1f} MiB" if nbytes < 10 * MiB else f"{nbytes / MiB:.0f} MiB"


# -- access: Host, Origin, token ---------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Access:
    """Which requests the server accepts: by the bound host, and the token if any."""

    host: str
    token: str | None = None

    def host_names(self) -> tuple[str, ...] | None:
        """Names a Host header may carry (without the port); None: any (wildcard)."""
        if is_wildcard(self.host):
            return None
        name = f"[{self.host}]" if ":" in self.host else self.host
        if is_loopback(self.host):
            return tuple(dict.fromkeys((name.lower(), *LOOPBACK_NAMES)))
        return (name.lower(),)

    def allowed_host(self, host_header: str | None, port: int) -> bool:
        if not host_header:
            return False
        names = self.host_names()
        if names is None:
            return True
        value = host_header.strip().lower()
        return any(value == f"{n}:{port}" or (port == 80 and value == n) for n in names)

    def allowed_origin(self, origin: str | None, host_header: str | None, port: int) -> bool:
        """No Origin (not a browser's cross-origin request) or this server's own."""
        if origin is None:
            return True
        parts = urlsplit(origin.strip().lower())
        if parts.scheme != "http" or not parts.netloc or parts.path not in ("", "/"):
            return False  # also "null": sandboxed frames, file: pages
        if self.host_names() is None:  # wildcard: same origin as the Host it asked for
            return host_header is not None and parts.netloc == host_header.strip().lower()
        return self.allowed_host(parts.netloc, port)

    def cookie_name(self, port: int) -> str:
        return TOKEN_COOKIE.format(port=port)

    def token_matches(self, value: str | None) -> bool:
        return (self.token is not None and value is not None
                and hmac.compare_digest(value.encode(), self.token.encode()))

    def cookie_token(self, cookie_header: str | None, port: int) -> str | None:
        if not cookie_header:
            return None
        jar = http.cookies.SimpleCookie()
        try:
            jar.load(cookie_header)
        except http.cookies.CookieError:
            return None
        morsel = jar.get(self.cookie_name(port))
        return morsel.value if morsel is not None else None

    def set_cookie(self, port: int) -> str:
        return f"{self.cookie_name(port)}={self.token}; Path=/; HttpOnly; SameSite=Strict"


def _query_token(path: str) -> str | None:
    values = parse_qs(urlsplit(path).query).get("token")
    return values[-1] if values else None


# -- the guard ---------------------------------------------------------------------------
class Guard:
    """Checks requests and messages of one viser server (see the module docstring)."""

    def __init__(self, access: Access) -> None:
        self.access = access
        self.server: Any = None  # the ViserServer, once constructed (attach)
        self.engaged = False  # the serve() call was wrapped
        self.refusals = 0  # requests and messages refused (for tests)

    def attach(self, server) -> None:
        self.server = server

    # -- HTTP and handshake
    def process_request(self, viser_handler: Callable, connection, request):
        """Refuse a request from elsewhere; else viser's own handling (its page, or the
        websocket upgrade), with the token cookie set on a page load that carries it."""
        port = connection.local_address[1]
        headers = request.headers
        host_header = headers.get("Host")
        reason = None
        if not self.access.allowed_host(host_header, port):
            reason = f"Host {host_header!r} is not this server's address"
        elif not self.access.allowed_origin(headers.get("Origin"), host_header, port):
            reason = f"Origin {headers.get('Origin')!r} is not this server's"
        upgrade = (headers.get("Upgrade") or "").lower() == "websocket"
        query_token = None if upgrade else _query_token(request.path)
        if reason is None and self.access.token is not None:
            cookie = self.access.cookie_token(headers.get("Cookie"), port)
            if not (self.access.token_matches(cookie)
                    or (not upgrade and self.access.token_matches(query_token))):
                reason = "no valid token (open the address printed when the server started)"
        if reason is not None:
            self.refusals += 1
            log.warning("refused %s %s from %s: %s", "websocket" if upgrade else "request",
                        request.path.split("?", 1)[0][:80], _peer(connection), reason)
            return connection.respond(
                http.HTTPStatus.FORBIDDEN,
                "Forbidden: this Delft-Tyre Explorer accepts requests from its own address "
                "only" + (", with the token printed when it started (…/?token=…)"
                          if self.access.token is not None else "") + ".\n")
        response = viser_handler(connection, request)
        if (response is not None and self.access.token_matches(query_token)
                and response.status_code == http.HTTPStatus.OK):
            response.headers["Set-Cookie"] = self.access.set_cookie(port)
        return response

    # -- messages
    def admit(self, conn: GuardedConnection, raw: Any) -> bool:
        """Whether viser gets this frame (dropped ones are logged, one line each)."""
        from viser.infra import Message

        if not isinstance(raw, bytes):
            return self._drop(conn, "a text frame")
        try:
            mapping = msgspec.msgpack.decode(raw)
        except (msgspec.DecodeError, ValueError) as err:
            return self._drop(conn, f"a frame that is not msgpack ({err})")
        kind = mapping.get("type") if isinstance(mapping, dict) else None
        if not isinstance(kind, str):
            return self._drop(conn, "a frame without a message type")
        if kind in IGNORED_MESSAGES:
            return self._drop(conn, f"{kind} (the explorer is never shared)")
        cls = _message_classes(Message).get(kind)
        if cls is None:
            return self._drop(conn, f"unknown message type {kind[:40]!r}")
        fields = {k: v for k, v in mapping.items() if k != "type"}
        try:  # as viser will read it (it fails on e.g. an unknown field) ...
            Message.deserialize(raw)
        except Exception as err:
            return self._drop(conn, f"a malformed {kind} ({type(err).__name__}: {err})")
        try:  # ... and with the field types it declares (viser does not check them)
            message: Any = msgspec.convert(fields, cls)
        except (msgspec.ValidationError, TypeError, ValueError) as err:
            return self._drop(conn, f"a malformed {kind} ({err})")
        if kind == "GuiUpdateMessage":
            return self._admit_gui_update(conn, message)
        if kind == "FileTransferStartUpload":
            return self._admit_upload_start(conn, message)
        if kind == "FileTransferPart":
            return self._admit_upload_part(conn, message)
        return True

    def _drop(self, conn: GuardedConnection, what: str) -> bool:
        self.refusals += 1
        log.warning("tab %s: ignored %s", conn.label, what)
        return False

    # GUI values
    def _admit_gui_update(self, conn: GuardedConnection, message) -> bool:
        handle = self._handle(conn, message.uuid)
        if handle is None:
            return True  # viser ignores updates of a removed control
        impl = handle._impl
        for key in message.updates:
            if key != "value" and not hasattr(impl, key):
                return self._drop(conn, f"an update of unknown property {key[:40]!r}")
        if "value" not in message.updates:
            return True
        reason = value_refusal(impl, message.updates["value"])
        if reason is None:
            return True
        label = str(getattr(impl.props, "label", "") or "a control")
        self.refusals += 1
        log.warning("tab %s: refused %s: %s", conn.label, label[:60], reason)
        client = self._client(conn)
        if client is not None:
            from viser import _messages

            # The browser shows the value the server keeps.
            client._websock_connection.queue_message(
                _messages.GuiUpdateMessage(impl.uuid, {"value": impl.value}))
            _notify(client, "Value refused", f"{label}: {reason}.")
        return False

    # uploads
    def _admit_upload_start(self, conn: GuardedConnection, message) -> bool:
        uuid, transfer = message.source_component_uuid, message.transfer_uuid
        handle = self._handle(conn, uuid)
        if handle is None:
            return self._drop(conn, "an upload to no upload control")
        label = str(getattr(handle._impl.props, "label", "") or "Upload")
        cap = upload_cap(uuid)
        size, parts = message.size_bytes, message.part_count
        reason = None
        if transfer in conn.transfers or transfer in conn.refused:
            reason = "its transfer id is already in use"
        elif size < 0 or parts < 0 or parts > size // MIN_PART_BYTES + 1 or (size and not parts):
            reason = f"its announced size ({size} bytes in {parts} parts) is not possible"
        elif size > cap:
            reason = f"the file is {_mib(size)}; {label} accepts at most {_mib(cap)}"
        elif len(conn.transfers) >= MAX_TRANSFERS:
            reason = f"{MAX_TRANSFERS} uploads are already under way in this tab"
        if reason is not None:
            self._refuse_upload(conn, transfer, uuid, message.filename, size, reason)
            return False
        if parts:  # (an empty file is complete at its start)
            conn.transfers[transfer] = _Transfer(uuid, message.filename, size, parts, cap)
        return True

    def _admit_upload_part(self, conn: GuardedConnection, message) -> bool:
        transfer = message.transfer_uuid
        if transfer in conn.refused:
            return False  # the rest of a refused upload: said once already
        state = conn.transfers.get(transfer)
        if state is None:
            return True  # not a transfer viser knows: it ignores the part
        state.received += len(message.content)
        last = len(state.seen) + 1 == state.parts
        reason = None
        if not 0 <= message.part_index < state.parts or message.part_index in state.seen:
            reason = f"part {message.part_index} is out of order"
        elif state.received > state.size or (state.received == state.size) != last:
            # also the bytes complete before the parts (viser would acknowledge the total,
            # and the browser say "uploaded"), or the parts before the bytes
            reason = (f"its parts do not add up to the {state.size} bytes it announced "
                      f"({state.received} in {len(state.seen) + 1} of {state.parts} parts)")
        if reason is not None:
            del conn.transfers[transfer]
            self._refuse_upload(conn, transfer, state.component, state.filename,
                                state.size, reason)
            return False
        state.seen.add(message.part_index)
        if len(state.seen) == state.parts:
            del conn.transfers[transfer]  # complete: viser assembles it
        return True

    def _refuse_upload(self, conn: GuardedConnection, transfer: str, component: str,
                       filename: str, size: int, reason: str) -> None:

        self.refusals += 1
        conn.remember_refused(transfer)
        log.warning("tab %s: refused upload %r: %s", conn.label, filename[:80], reason)
        client = self._client(conn)
        if client is None:
            return
        # After viser's tasks for the frames already passed on (they were created before
        # this call and run first), so that its state of this upload exists to be dropped
        # and its last acknowledgement precedes ours.
        asyncio.get_running_loop().call_soon(
            self._close_upload, client, transfer, component, filename, size, reason)

    def _close_upload(self, client, transfer: str, component: str, filename: str,
                      size: int, reason: str) -> None:
        from viser import _messages

        # Drop what viser buffered of it (nothing for a refusal at the start).
        for gui in (client.gui, self.server.gui):
            gui._current_file_upload_states.pop(transfer, None)
        ws = client._websock_connection
        # viser's client keeps the button disabled until the acknowledged bytes reach
        # the total, and says "File uploaded successfully." at exactly the total: one
        # byte past it ends the upload state without that text; then its progress
        # notice (id "upload-<transfer>") is closed, and the refusal said instead.
        ws.queue_message(_messages.FileTransferPartAck(
            source_component_uuid=component, transfer_uuid=transfer,
            transferred_bytes=max(size, 0) + 1, total_bytes=max(size, 0)))
        ws.queue_message(_messages.RemoveNotificationMessage("upload-" + transfer))
        _notify(client, "Upload refused", f"{filename}: {reason}.")

    # viser lookups
    def _client(self, conn: GuardedConnection):
        server = self.server
        if server is None:
            return None
        client_id = conn.client_id(server)
        return None if client_id is None else server.get_clients().get(client_id)

    def _handle(self, conn: GuardedConnection, uuid: str):
        client = self._client(conn)
        if client is None:
            return None
        for gui in (client.gui, self.server.gui):
            handle = gui._gui_input_handle_from_uuid.get(uuid)
            if handle is not None and not handle._impl.removed:
                return handle
        return None


def _notify(client, title: str, body: str) -> None:
    try:  # viser 1.1.1 shows a notification's title and body as text (not markdown)
        client.add_notification(title, body, color="red", auto_close_seconds=None)
    except Exception as err:  # the tab is gone
        log.debug("notification failed: %s", err)


def _peer(connection) -> str:
    try:
        address = connection.remote_address
        return f"{address[0]}:{address[1]}"
    except Exception:
        return "?"


_classes: dict[str, type] = {}


def _message_classes(base) -> dict[str, type]:
    if not _classes:
        _classes.update({cls.__name__: cls for cls in base.get_subclasses()})
    return _classes


def value_refusal(impl, value: Any) -> str | None:
    """Why ``value`` is not one the control ``impl`` (viser's handle state) can hold, or
    None. Its range is the control's own: min/max, options, finite numbers, bounded text;
    a small tolerance admits the browser's rounding at the ends of a slider."""
    current, props = impl.value, impl.props
    if isinstance(current, bool):
        return None if isinstance(value, bool) else f"{_show(value)} is not true/false"
    if isinstance(current, int | float):
        return _number_refusal(value, props)
    if isinstance(current, str):
        if not isinstance(value, str):
            return f"{_show(value)} is not text"
        if len(value) > MAX_TEXT_CHARS:
            return f"{len(value)} characters is more than {MAX_TEXT_CHARS}"
        options = getattr(props, "options", None)
        if options is not None and value not in options:
            return f"{_show(value)} is not one of its choices"
        return None
    if isinstance(current, tuple):
        if not isinstance(value, list | tuple) or len(value) != len(current):
            return f"{_show(value)} is not {len(current)} values"
        for item in value:
            reason = _number_refusal(item, props)
            if reason is not None:
                return reason
        return None
    return f"{type(current).__name__} controls are not set from the browser"


def _number_refusal(value: Any, props) -> str | None:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return f"{_show(value)} is not a number"
    if not math.isfinite(value):
        return f"{_show(value)} is not a finite number"
    lo, hi = getattr(props, "min", None), getattr(props, "max", None)
    span = (hi - lo) if lo is not None and hi is not None else abs(value)
    tolerance = 1e-6 * max(1.0, abs(span))
    if (lo is not None and value < lo - tolerance) or (hi is not None and value > hi + tolerance):
        return f"{value:g} is outside its range {lo:g} … {hi:g}" if (
            lo is not None and hi is not None) else f"{value:g} is outside its range"
    return None


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "…"


# -- the connection viser sees -------------------------------------------------------------
@dataclasses.dataclass
class _Transfer:
    component: str
    filename: str
    size: int
    parts: int
    cap: int
    received: int = 0
    seen: set[int] = dataclasses.field(default_factory=set)


class GuardedConnection:
    """viser's view of a websocket connection: the real one, except that ``recv()``
    returns only frames the guard admits."""

    def __init__(self, connection, guard: Guard) -> None:
        self._connection = connection
        self._guard = guard
        self._client_id: int | None = None
        self.transfers: dict[str, _Transfer] = {}
        self.refused: OrderedDict[str, None] = OrderedDict()

    def __getattr__(self, name: str):
        return getattr(self._connection, name)

    async def recv(self, *args, **kwargs):
        while True:
            raw = await self._connection.recv(*args, **kwargs)
            try:
                if self._guard.admit(self, raw):
                    return raw
            except Exception as err:  # a check that fails refuses, in one line
                log.warning("tab %s: ignored a message (%s: %s)", self.label,
                            type(err).__name__, err)

    @property
    def label(self) -> str:
        return "?" if self._client_id is None else str(self._client_id)

    def client_id(self, server) -> int | None:
        if self._client_id is None:
            live = server._websock_server._live_connections  # viser: client id -> connection
            self._client_id = next((cid for cid, c in list(live.items()) if c is self), None)
        return self._client_id

    def remember_refused(self, transfer: str) -> None:
        self.refused[transfer] = None
        while len(self.refused) > REFUSED_MEMORY:
            self.refused.popitem(last=False)


# -- installing it into viser ----------------------------------------------------------------
_install_lock = threading.Lock()


@contextlib.contextmanager
def _wrapping_serve(guard: Guard) -> Iterator[None]:
    """While the body runs, viser's call of ``websockets.asyncio.server.serve`` (found by
    its process_request, viser's page handler) gets the guard; other calls pass as is."""
    import websockets.asyncio.server as ws_server

    original = ws_server.serve

    def serve(handler, *args, process_request=None, **kwargs):
        name = getattr(process_request, "__qualname__", "")
        if process_request is None or not name.endswith(VISER_HTTP_HANDLER):
            return original(handler, *args, process_request=process_request, **kwargs)

        async def guarded_handler(connection) -> None:
            await handler(GuardedConnection(connection, guard))

        def guarded_request(connection, request):
            return guard.process_request(process_request, connection, request)

        guard.engaged = True
        kwargs["max_size"] = MAX_FRAME_BYTES
        return original(guarded_handler, *args, process_request=guarded_request, **kwargs)

    with _install_lock:
        ws_server.serve = serve  # type: ignore[misc, assignment]  # the wrap of a module function
        try:
            yield
        finally:
            ws_server.serve = original  # type: ignore[misc]  # and its restoration


def guarded_server(access: Access, **viser_kwargs):
    """A ``viser.ViserServer(**viser_kwargs)`` behind a :class:`Guard`; returns both."""
    import viser

    guard = Guard(access)
    with _wrapping_serve(guard):
        server = viser.ViserServer(**viser_kwargs)
    if not guard.engaged:
        server.stop()
        raise RuntimeError(
            f"viser {viser.__version__}: its websocket server could not be guarded "
            "(explorer.server_guard supports viser 1.1.x)")
    guard.attach(server)
    return server, guard
