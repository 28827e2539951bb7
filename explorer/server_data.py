"""`serve --data PATH`: the measured data file read in the background while the server runs.

A file of a million rows takes seconds to read, and it is given before any browser tab
exists. So the server starts at once and :class:`ServerData` reads the file in a thread
of its own: every Data tab open meanwhile shows a progress bar (each tab's Data panel is
a listener: ``data_progress(fraction)``, then ``data_read(source)``), a tab opened later
gets the state reached (the bar where it is, or the data), and the terminal prints the
progress in steps of ``ECHO_STEP``. A file that cannot be read is said as
``FILE:LINE: message`` in every Data tab and in the terminal; the server keeps running
(another file can still be uploaded).
"""

from __future__ import annotations

import logging
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol

from models.errors import TyreFileError

log = logging.getLogger(__name__)

ECHO_STEP = 0.1  # the terminal hears the progress in tenths


class DataListener(Protocol):
    """What hears a server-side read (explorer.panels.data.DataPanel)."""

    def data_progress(self, fraction: float) -> None: ...

    def data_read(self, source: ServerData) -> None: ...


def _stderr(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


class ServerData:
    """One data file of the server, read once in the background (see the module text).

    ``data`` (a MeasuredData) or ``error`` (the ``FILE:LINE: message``) once ``done``
    is set; ``fraction`` of the rows parsed meanwhile."""

    def __init__(self, path: str | Path, *, echo: Callable[[str], None] | None = _stderr
                 ) -> None:
        self.path = Path(path)
        self.name = self.path.name
        self.fraction = 0.0
        self.data: Any = None
        self.error: str | None = None
        self.done = threading.Event()
        self._echo = echo
        self._echoed = 0.0
        self._lock = threading.Lock()
        self._listeners: list[DataListener] = []
        self._thread: threading.Thread | None = None

    def start(self) -> ServerData:
        """Begin reading (once); returns self."""
        with self._lock:
            if self._thread is None:
                self._thread = threading.Thread(target=self._read, daemon=True,
                                                name=f"read {self.name}")
                self._thread.start()
        return self

    def subscribe(self, listener: DataListener) -> bool:
        """Hear the rest of the read; False when it has ended already (read ``data`` /
        ``error`` then: no call will come)."""
        with self._lock:
            if self.done.is_set():
                return False
            self._listeners.append(listener)
            return True

    def unsubscribe(self, listener: DataListener) -> None:
        with self._lock:
            if listener in self._listeners:
                self._listeners.remove(listener)

    # -- the reading thread ------------------------------------------------------------
    def _say(self, text: str) -> None:
        if self._echo is not None:
            self._echo(text)

    def _progress(self, fraction: float) -> None:
        with self._lock:
            self.fraction = fraction
            listeners = list(self._listeners)
        if fraction >= self._echoed + ECHO_STEP and fraction < 1.0:
            self._echoed = fraction - fraction % ECHO_STEP
            self._say(f"reading {self.path}: {fraction:.0%}")
        for listener in listeners:
            try:
                listener.data_progress(fraction)
            except Exception as err:  # a tab that went away: the others still hear
                log.debug("progress not shown: %s", err)

    def _read(self) -> None:
        from models.measured import read_data

        self._say(f"reading {self.path} in the background (the explorer is usable "
                  "meanwhile)")
        data: Any = None
        error: str | None = None
        try:
            data = read_data(self.path, progress=self._progress)
        except TyreFileError as err:
            error = str(err)
        except (OSError, ValueError, MemoryError) as err:  # said, never a traceback
            error = f"{self.path}: {type(err).__name__}: {err}"
        with self._lock:
            self.data, self.error, self.fraction = data, error, 1.0
            self.done.set()
            listeners, self._listeners = self._listeners, []
        if error is not None:
            self._say(f"error: {error} (the server keeps running; the Data tab says so)")
        else:
            self._say(f"read {self.path}: {len(data)} rows")
        for listener in listeners:
            try:
                listener.data_read(self)
            except Exception as err:
                log.error("data not shown in a tab: %s: %s", type(err).__name__, err)
