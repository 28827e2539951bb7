"""A raw viser-protocol client for the security tests: what a hostile page or program
could send, without a browser.

viser 1.1.1's wire format: the client sends one msgpack map per frame (``{"type": ...,
**fields}``); the server sends windows ``[8 B inner length][8 B compressed length]
[zstd(msgpack {"messages": [...]})][binary buffers]`` (viser.infra._infra).
"""

from __future__ import annotations

import threading
from collections.abc import Callable

import msgspec
import viser
import websockets.sync.client
import zstandard
from websockets.typing import Origin, Subprotocol

from tests.waiting import wait_until

__all__ = ["RawTab", "connect", "decode_window", "wait_until"]

SUBPROTOCOL = Subprotocol(f"viser-v{viser.__version__}")


def decode_window(frame: bytes) -> list[dict]:
    inner_size = int.from_bytes(frame[:8], "little")
    compressed_size = int.from_bytes(frame[8:16], "little")
    inner = zstandard.ZstdDecompressor().decompress(
        frame[16:16 + compressed_size], max_output_size=inner_size)
    return list(msgspec.msgpack.decode(inner)["messages"])


def connect(port: int, *, origin: str | None = None, cookie: str | None = None,
            host: str = "127.0.0.1"):
    headers = {"Cookie": cookie} if cookie else None
    return websockets.sync.client.connect(
        f"ws://{host}:{port}", subprotocols=[SUBPROTOCOL],
        origin=Origin(origin) if origin else None, additional_headers=headers,
        max_size=None, open_timeout=20)


class RawTab:
    """One raw websocket client: sends messages, records what the server sends."""

    def __init__(self, ws) -> None:
        self.ws = ws
        self.received: list[dict] = []
        self._lock = threading.Lock()
        self._arrived = threading.Condition(self._lock)  # notified on every window
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()
        # viser counts a client as connected (and builds its GUI) on its first camera
        self.send("ViewerCameraMessage", wxyz=[1.0, 0.0, 0.0, 0.0], position=[0.0, -3.0, 1.0],
                  fov=1.0, near=0.01, far=100.0, image_height=900, image_width=1400,
                  look_at=[0.0, 0.0, 0.0], up_direction=[0.0, 0.0, 1.0])

    def _read(self) -> None:
        try:
            for frame in self.ws:
                if isinstance(frame, bytes):
                    messages = decode_window(frame)
                    with self._arrived:
                        self.received += messages
                        self._arrived.notify_all()
        except Exception:  # closed
            pass

    def send(self, kind: str, **fields) -> None:
        self.ws.send(msgspec.msgpack.encode({"type": kind, **fields}))

    def send_raw(self, frame: bytes | str) -> None:
        self.ws.send(frame)

    def messages(self, kind: str | None = None) -> list[dict]:
        with self._lock:
            return [m for m in self.received if kind is None or m.get("type") == kind]

    def wait_for(self, predicate: Callable[[dict], bool], timeout: float = 20.0, *,
                 since: int = 0) -> dict:
        """The first message (from index ``since`` of :attr:`received`) that satisfies
        ``predicate``, waiting for the server's windows as they arrive."""
        found: list[dict] = []

        def arrived() -> bool:
            found[:] = [m for m in self.received[since:] if predicate(m)][:1]
            return bool(found)

        with self._arrived:
            if not self._arrived.wait_for(arrived, timeout):
                raise TimeoutError(f"the server did not send the expected message within "
                                   f"{timeout:g} s")
        return found[0]

    def notifications(self, title: str) -> list[dict]:
        return [m for m in self.messages("NotificationShowMessage")
                if m["props"]["title"] == title]

    def close(self) -> None:
        self.ws.close()
        self._reader.join(timeout=5)
