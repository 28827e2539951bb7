"""The plot views of the Plots tab: which charts are on screen, chosen on the server.

viser's tabs switch in the browser alone and never tell the server which one is open, so
a tab group would make every redraw compute and send every chart. The Plots tab instead
holds a row of view buttons (a viser button group): the server knows the view on screen,
computes only its curves (one vectorised call over their sweeps) and sends only their
data; the charts of the other views are hidden and catch up when they are shown.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from types import MappingProxyType

from explorer.plot_specs import PLOT_SPECS, views_of

# View name -> the plot keys it shows, top to bottom (from the one table of plots).
VIEWS: Mapping[str, tuple[str, ...]] = MappingProxyType(views_of(PLOT_SPECS))
DEFAULT_VIEW = "Forces"
# A button group shows no selection of its own: the selected view's label is marked.
# Only that one: ten views then fit one row of the plot panel at 1400×900 (with a mark
# on every button they wrapped onto two rows).
SELECTED, UNSELECTED = "● ", ""
# Shorter labels where a view's name is long (the view keeps its name elsewhere).
SHORT = {"Camber & load": "Camber, Fz", "Sensitivity": "Sensitivity"}


def button_labels(selected: str) -> tuple[str, ...]:
    """The view buttons' labels, the selected one marked."""
    return tuple((SELECTED if name == selected else UNSELECTED) + SHORT.get(name, name)
                 for name in VIEWS)


def view_of(label: str) -> str:
    """The view a button label names (with or without its mark); ValueError if none."""
    name = label.removeprefix(SELECTED).removeprefix("○ ").strip()
    name = next((full for full, short in SHORT.items() if short == name), name)
    if name not in VIEWS:
        raise ValueError(f"no plot view {label!r}")
    return name


class PlotViews:
    """The current view and the GUI elements of each, shown and hidden together.

    ``members`` maps a view name to the handles (anything with ``visible``) it shows;
    :meth:`apply` makes the browser show the current view's and hide the rest, sending
    only the visibility that changed.
    """

    def __init__(self, members: Mapping[str, Iterable], current: str = DEFAULT_VIEW) -> None:
        self.members = {name: list(members.get(name, ())) for name in VIEWS}
        self.current = view_of(current)
        self._shown: str | None = None

    @property
    def plots(self) -> tuple[str, ...]:
        """The plot keys of the view on screen (what a redraw computes)."""
        return VIEWS[self.current]

    def select(self, label: str) -> bool:
        """Make the view ``label`` names current; True if it changed."""
        name = view_of(label)
        changed = name != self.current
        self.current = name
        return changed

    @property
    def pending(self) -> bool:
        """The browser does not show the current view yet."""
        return self._shown != self.current

    def show_all(self) -> None:
        """Show every element of the current view again (after a single-chart mode)."""
        self._shown = None
        for handle in self.members[self.current]:
            handle.visible = True
        self.apply()

    def apply(self) -> None:
        """Show the current view's elements and hide the others' (changes only)."""
        for name, handles in self.members.items():
            visible = name == self.current
            for handle in handles:
                if handle.visible != visible:
                    handle.visible = visible
        self._shown = self.current
