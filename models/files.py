"""Writing a file so that it is never lost: the text goes to a temporary file beside the
target, which replaces the target (``os.replace``, atomic on one file system) only once it
is complete and on disk. A full disk, an error half-way or a killed process leave the
target as it was (``edit F -o F`` used to truncate F to a file that no longer loaded).
"""

from __future__ import annotations

import contextlib
import io
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO


def _mode_for(target: Path) -> int:
    """The target's permissions if it exists, else those a plain ``open`` would give."""
    try:
        return target.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike[str], *, text: bool = True,
                newline: str | None = "") -> Iterator[IO]:
    """A handle on a temporary file beside ``path``; on a clean exit the file replaces
    ``path`` (a symbolic link is followed: its target is replaced), on an exception it is
    removed and ``path`` is untouched. Raises OSError when the folder cannot be written."""
    target = Path(os.path.realpath(path))
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as raw:
            wrapper = (io.TextIOWrapper(raw, encoding="utf-8", newline=newline)
                       if text else None)
            yield wrapper if wrapper is not None else raw
            if wrapper is not None:
                wrapper.flush()
                wrapper.detach()  # the raw file is closed by its own `with`
            raw.flush()
            os.fsync(raw.fileno())
        os.chmod(tmp, _mode_for(target))
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def atomic_write(path: str | os.PathLike[str], data: bytes | str) -> None:
    """Write ``data`` (bytes, or text as UTF-8) to ``path`` atomically."""
    with atomic_open(path, text=isinstance(data, str)) as out:
        out.write(data)
