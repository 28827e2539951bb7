"""Types of the viser GUI handles the explorer keeps.

viser 1.1.1 declares an input handle's ``value`` as a property whose setter sits on a
generic base that mypy reads as read-only ("Property value ... is read-only"), although
assigning it is viser's documented way to update a control. The explorer assigns values
all the time, so a kept input handle is typed as :data:`InputHandle` (``Any``); handles
whose ``value`` it never assigns keep their viser type.
"""

from __future__ import annotations

from typing import Any, Protocol

InputHandle = Any  # a viser GuiInputHandle (slider, text, dropdown, checkbox …): see above


class Removable(Protocol):
    """Any GUI handle the explorer removes on a rebuild."""

    def remove(self) -> None: ...
