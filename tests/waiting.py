"""The one way tests wait for something the server does in its own threads.

Tests synchronise on events, not on sleeps. Where the event is a state of the server (a
session value, a built control, a message received) and no callback announces it,
:func:`wait_until` polls that state with a deadline and names what it waited for when
the deadline passes. :func:`loop_barrier` waits until viser's event loop has run
everything queued on it before; :func:`gui_settled` until a tab's GUI rebuild and redraw
are done.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


def wait_until(predicate: Callable[[], T], timeout: float = 30.0, *, what: str) -> T:
    """Poll ``predicate`` until it returns something true, and return that; after
    ``timeout`` seconds raise TimeoutError saying ``what`` was awaited (and the last
    value). The polling interval grows from 2 ms to 50 ms."""
    deadline = time.monotonic() + timeout
    interval = 0.002
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise TimeoutError(f"timed out after {timeout:g} s waiting for {what} "
                               f"(last: {value!r})")
        time.sleep(interval)  # the poll of this one helper, not a synchronisation
        interval = min(2.0 * interval, 0.05)


def loop_barrier(loop: asyncio.AbstractEventLoop, timeout: float = 30.0) -> None:
    """Return once ``loop`` (viser's event loop) has run a callback queued now, so every
    callback and task step queued on it before has run too (several passes: a task that
    a callback started gets its first steps)."""
    async def passes() -> None:
        for _ in range(5):
            await asyncio.sleep(0)

    asyncio.run_coroutine_threadsafe(passes(), loop).result(timeout)


def gui_settled(view: Any, timeout: float = 30.0) -> None:
    """Wait until a tab's TabView has no GUI change and no redraw in progress: a rebuild
    holds its ``gui_lock`` (taken here once it is free); a redraw is scheduled on the
    event loop (``_redraw_pending``) or queued or running in the session's ``redraw``
    runner (a :class:`explorer.session.LatestOnly`)."""
    if not view.gui_lock.acquire(timeout=timeout):
        raise TimeoutError(f"the tab's GUI stayed busy for {timeout:g} s")
    view.gui_lock.release()
    runner = view.session.redraw
    wait_until(lambda: not (view._redraw_pending or runner.pending or runner._busy),
               timeout, what="the tab's redraw to finish")
