"""The SWIFT animation as a ``.viser`` recording, and a static page that replays it.

viser records only a server's *shared* scene, while the explorer draws per tab; so a
recording is made on a private, throw-away server (127.0.0.1, a free port): the same
``SwiftScene`` is built on its ``server.scene`` and stepped through the run, with
``insert_sleep`` between frames, and ``serialize()`` gives the file.

Replay (viser 1.1.1, client/src/App.tsx and FilePlayback.tsx): viser's bundled client
page (``viser/client/build/index.html``, self-contained) plays a recording when opened
with ``?playbackPath=<url of the .viser file>``; ``initialCameraPosition``,
``initialCameraLookAt`` and ``initialCameraFov`` set the view. It fetches the file, so
it needs a web server (any static one), not ``file://``. :func:`replay_files` gives that
client as ``viewer.html`` next to the recording, plus a small page that opens it; the
explorer sends them to the browser as one zip (:func:`replay_zip`) and writes nothing.
"""

from __future__ import annotations

import html
import io
import math
import re
import zipfile
from pathlib import Path

import numpy as np
import viser

from explorer.scene import scene as sc
from explorer.scene.runs import Prepared, patch_half_length

RECORDING_FPS = 30.0
VIEWER_NAME = "viewer.html"


def viewer_html() -> bytes:
    """viser's own client build, which replays ``.viser`` files (``?playbackPath=``)."""
    return (Path(viser.__file__).parent / "client" / "build" / "index.html").read_bytes()


def _camera(prepared: Prepared) -> tuple[np.ndarray, np.ndarray]:
    """Fixed side view on the obstacle (a recording's camera does not follow the wheel)."""
    s = prepared.anim.sample(prepared.anim.time_at_distance(prepared.focus_x))
    # The replay page is a full window (about 1.7 wide); a little wider view than live,
    # as the camera stays put while the wheel rolls past.
    return sc.side_view_camera(prepared.dims, prepared.focus_x, s.axle_z, look_ahead=0.0,
                               aspect=1.2)


def record(prepared: Prepared, *, exaggeration: float, rate: float,
           fps: float = RECORDING_FPS, start: float | None = None,
           end: float | None = None) -> bytes:
    """The run from ``start`` to ``end`` [s] played at ``rate`` × real time.

    By default the passage over the obstacle (:meth:`Prepared.passage`), which keeps
    the file small and the fixed camera on the action.
    """
    anim = prepared.anim
    passage = prepared.passage()
    t0 = max(passage[0] if start is None else float(start), anim.t[0])
    t1 = min(passage[1] if end is None else float(end), anim.t[-1])
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        position, look_at = _camera(prepared)
        server.initial_camera.position = position
        server.initial_camera.look_at = look_at
        server.initial_camera.fov = sc.CAMERA_FOV
        scene = sc.SwiftScene(server.scene, prepared.dims, prepared.road_x, prepared.road_z,
                              plane_length=prepared.plane_length)
        scene.set_basic_curves(*prepared.overview())
        _, _, state = prepared.frame(t0, exaggeration)
        scene.update(state, half_length=patch_half_length(anim.sample(t0)))
        serializer = server.get_scene_serializer()
        n = max(math.ceil((t1 - t0) / rate * fps), 1)
        for i in range(1, n + 1):
            t = min(t0 + i * rate / fps, t1)
            serializer.insert_sleep(1.0 / fps)
            _, _, state = prepared.frame(t, exaggeration)
            scene.update(state, half_length=patch_half_length(anim.sample(t)))
        serializer.insert_sleep(1.0)  # hold the last frame a moment before looping
        return serializer.serialize()
    finally:
        server.stop()


def replay_query(prepared: Prepared, recording_url: str) -> str:
    """The viewer's query string: the file and the side-view camera."""
    position, look_at = _camera(prepared)

    def vec(v) -> str:
        return ",".join(f"{c:.4f}" for c in v)

    return (f"?playbackPath={recording_url}&initialCameraPosition={vec(position)}"
            f"&initialCameraLookAt={vec(look_at)}&initialCameraUp=0,0,1"
            f"&initialCameraFov={sc.CAMERA_FOV:.4f}")  # radians, as the server API


def safe_name(name: str) -> str:
    """A file-name stem from free text (letters, digits, ``-`` and ``_``)."""
    stem = re.sub(r"[^A-Za-z0-9_-]+", "_", name).strip("_")
    return stem[:80] or "swift"


def replay_page(title: str, query: str, description: str) -> str:
    """A page that shows the replaying viewer full-window under a one-line caption."""
    t = html.escape(title)
    return f"""<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{t}</title>
<style>
  html, body {{ margin: 0; height: 100%; font: 14px system-ui, sans-serif; }}
  body {{ display: flex; flex-direction: column; }}
  header {{ padding: 6px 12px; background: #f4f4f2; border-bottom: 1px solid #ddd; }}
  header small {{ color: #555; }}
  iframe {{ flex: 1; border: 0; width: 100%; }}
</style>
</head>
<body>
<header><strong>{t}</strong> — <small>{html.escape(description)} Replayed by viser's
own client from the recording next to this page; space bar pauses, the bar at the bottom
scrubs. Serve this folder with any static web server (e.g.
<code>python -m http.server</code>); browsers do not fetch files from file://.</small>
</header>
<iframe src="{VIEWER_NAME}{html.escape(query)}" title="{t}"></iframe>
</body>
</html>
"""


def replay_files(prepared: Prepared, name: str, *, exaggeration: float, rate: float,
                 recording: bytes | None = None) -> dict[str, bytes]:
    """File name → content: ``NAME.viser``, the page ``NAME.html`` that replays it, and
    viser's client as ``viewer.html`` (which the page opens)."""
    stem = safe_name(name)
    data = recording if recording is not None else record(
        prepared, exaggeration=exaggeration, rate=rate)
    i = prepared.inputs
    description = (f"SWIFT-Tyre rolling over {prepared.road_name} at {i.speed:g} m/s, "
                   f"shown at {rate:g}× real time, belt motion ×{exaggeration:g} about its "
                   "steady state.")
    page = replay_page(f"SWIFT-Tyre: {prepared.road_name}",
                       replay_query(prepared, f"{stem}.viser"), description)
    return {f"{stem}.viser": data, f"{stem}.html": page.encode("utf-8"),
            VIEWER_NAME: viewer_html()}


def replay_zip(files: dict[str, bytes], folder: str) -> bytes:
    """The replay files in one zip, under ``folder/`` (what the browser downloads)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for file_name, content in files.items():
            archive.writestr(f"{folder}/{file_name}", content)
    return buffer.getvalue()


def save_replay(prepared: Prepared, directory: Path, name: str, *, exaggeration: float,
                rate: float, recording: bytes | None = None) -> dict[str, Path]:
    """Write the replay files into ``directory`` (for a page kept in the repository, e.g.
    ``static/recordings/``; the explorer itself never writes: it sends :func:`replay_zip`
    to the browser)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    files = replay_files(prepared, name, exaggeration=exaggeration, rate=rate,
                         recording=recording)
    paths = {}
    for file_name, content in files.items():
        path = directory / file_name
        if not (file_name == VIEWER_NAME and path.exists() and path.read_bytes() == content):
            path.write_bytes(content)
        kind = ("viewer" if file_name == VIEWER_NAME
                else "recording" if file_name.endswith(".viser") else "page")
        paths[kind] = path
    return paths
