"""Undo / redo of the edits: two buttons under the header, and Ctrl+Z / Ctrl+Shift+Z.

viser sends no key events to the server. The keys are caught in the page by one small
handler (the hook below, put in with ``add_html``: viser renders that HTML with React's
``dangerouslySetInnerHTML``, which runs no ``<script>`` but does run an element's
``onerror`` attribute, so the handler is an image that fails to load on purpose). It
clicks the Undo / Redo button, so a key press is the same event as a click; it leaves
the keys to the browser while a text field has the focus (its own text undo).
"""

from __future__ import annotations

UNDO, REDO = "Undo", "Redo"

# Installed once per page (a rebuilt GUI would add it again: the flag stops that).
KEY_HOOK = """<img alt="" src="data:," style="display:none" onerror="
if (!window.__dteUndoKeys) {
  window.__dteUndoKeys = true;
  document.addEventListener('keydown', function (e) {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    var k = e.key.toLowerCase();
    if (k !== 'z' && k !== 'y') return;
    var t = e.target;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.isContentEditable))
      return;
    var name = (k === 'y' || e.shiftKey) ? 'Redo' : 'Undo';
    var b = Array.from(document.querySelectorAll('button')).find(function (x) {
      return x.textContent.trim().indexOf(name + ' (') === 0; });
    if (b) { e.preventDefault(); b.click(); }
  });
}">"""


def labels(undo: int, redo: int) -> tuple[str, str]:
    """The two buttons' labels with the number of steps each can go."""
    return (f"{UNDO} ({undo})", f"{REDO} ({redo})")


class HistoryPanel:
    """The Undo / Redo buttons (built in the current container) and the key hook."""

    def __init__(self, view, gui) -> None:
        self.view = view
        self.session = view.session
        self._labels = labels(0, 0)
        self.buttons = gui.add_button_group(
            "Edits", self._labels,
            hint="Undo / redo parameter edits (also Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y)")
        self.buttons.on_click(view.guard(self._on_click))
        self.hook = gui.add_html(KEY_HOOK)

    def _on_click(self, event) -> None:
        name = str(event.target.value).split(" ")[0]
        moved = self.session.undo() if name == UNDO else self.session.redo()
        if not moved:
            self.view.notify(f"Nothing to {name.lower()}", "")
            return
        self.view.edits_changed()

    def draw_text(self) -> None:
        """Labels with the present counts (sent only when they change)."""
        new = labels(self.session.can_undo, self.session.can_redo)
        if new != self._labels:
            self._labels = new
            self.buttons.options = new
