"""Edits survive a reload of the page: a per-tab key, and the state kept under it.

The server cannot see the page's URL, and viser's local storage is shared by every tab
of the origin; the browser's ``sessionStorage`` is per tab and survives a reload. So a
small handler in the page (put in with ``add_html``, as the undo keys are: an image's
``onerror``, since viser's HTML element runs no ``<script>``) keeps a random key in
``sessionStorage`` and types it into the "Tab key" field, which sends it to the server
as any field edit does; the handler hides that field's row (it is the key's carrier, not
a control: viser has no hidden text input, and a field made invisible from Python would
not be rendered at all, so the handler could not type into it). When a tab goes away
its Session (tyre, edits and their history, operating point, settings, comparison)
and its view are kept under its key (:class:`TabStore`, the newest MAX_KEPT for
KEEP_SECONDS); a tab that then sends that
key gets them back. A key still in use by a live tab (a duplicated tab copies its
``sessionStorage``) is not shared: the new tab gets a fresh key from the server, which
the handler stores.

The key is a random 128-bit value that only that tab's page holds; it restores state,
it grants nothing the tab could not do itself.
"""

from __future__ import annotations

import secrets
import threading
import time
from collections import OrderedDict

KEY_LABEL = "Tab key"
MAX_KEPT = 32
KEEP_SECONDS = 3600.0

KEY_HOOK = """<img alt="" src="data:," style="display:none" onerror="
(function () {
  var NAME = 'dte-tab-key';
  function field() {
    var labels = Array.from(document.querySelectorAll('label'));
    var label = labels.find(function (l) { return l.textContent.trim() === 'Tab key'; });
    if (!label) return null;
    var row = label.parentElement && label.parentElement.parentElement
              && label.parentElement.parentElement.parentElement;
    field.row = row;
    return row ? row.querySelector('input') : null;
  }
  function hide(input) {  // the carrier is no control of the user's: out of sight
    var row = field.row;
    row.classList.add('dte-tab-key');
    row.style.display = 'none';
    return row;
  }
  function send(input, value) {
    var setter = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value').set;
    setter.call(input, value);
    input.dispatchEvent(new Event('input', {bubbles: true}));
  }
  var sent = false, after = 0;
  var timer = setInterval(function () {
    if (sent && ++after > 40) { clearInterval(timer); return; }  // 10 s for a fresh key
    var input = field();
    if (!input) return;
    if (!input.closest('.dte-tab-key')) hide(input);
    var key = sessionStorage.getItem(NAME);
    if (!sent) {
      if (!key) {
        var a = new Uint8Array(16); crypto.getRandomValues(a);
        key = Array.from(a, function (b) { return b.toString(16).padStart(2, '0'); }).join('');
        sessionStorage.setItem(NAME, key);
      }
      send(input, key);
      sent = true;
    } else if (input.value && input.value !== key && /^[0-9a-f]{32}$/.test(input.value)) {
      sessionStorage.setItem(NAME, input.value);  // a fresh key from the server
    }
  }, 250);
})();">"""


def new_key() -> str:
    return secrets.token_hex(16)


def valid_key(text: str) -> bool:
    return len(text) == 32 and all(c in "0123456789abcdef" for c in text)


class TabStore:
    """What tabs that went away leave behind, by their key; which keys are live."""

    def __init__(self, *, max_kept: int = MAX_KEPT, keep_seconds: float = KEEP_SECONDS,
                 clock=time.monotonic) -> None:
        self._lock = threading.Lock()
        self._kept: OrderedDict[str, tuple[float, object, str]] = OrderedDict()
        self._live: dict[str, int] = {}
        self._max, self._keep, self._clock = max_kept, keep_seconds, clock

    def claim(self, key: str, owner: int):
        """Make ``key`` live for ``owner``; returns what was kept under it ((session,
        view) or None), or raises KeyError if another live tab holds the key."""
        with self._lock:
            holder = self._live.get(key)
            if holder is not None and holder != owner:
                raise KeyError(key)
            self._live[key] = owner
            self._expire()
            kept = self._kept.pop(key, None)
            return None if kept is None else kept[1:]

    def keep(self, key: str, owner: int, session, view: str) -> None:
        """The tab ``owner`` went away: keep its session and view under its key."""
        with self._lock:
            if self._live.get(key) == owner:
                del self._live[key]
            self._kept[key] = (self._clock(), session, view)
            self._kept.move_to_end(key)
            self._expire()

    def _expire(self) -> None:
        now = self._clock()
        for key in [k for k, (t, *_rest) in self._kept.items() if now - t > self._keep]:
            del self._kept[key]
        while len(self._kept) > self._max:
            self._kept.popitem(last=False)


class TabKeyPanel:
    """The "Tab key" field and the page's handler (built in the current container)."""

    def __init__(self, view, gui, store: TabStore) -> None:
        self.view = view
        self.store = store
        self.key: str | None = None
        self.field = gui.add_text(KEY_LABEL, "", hint="This tab's key: its edits come back "
                                  "after a reload of the page (kept by the browser per tab)")
        self.field.on_update(view.guard(self._on_key))
        self.hook = gui.add_html(KEY_HOOK)

    def _on_key(self, event) -> None:
        text = str(event.target.value).strip()
        if self.key is not None or not valid_key(text):
            if self.key is not None and text != self.key:
                self.field.value = self.key  # the key is the server's; keep showing it
            return
        owner = id(self.view)
        try:
            kept = self.store.claim(text, owner)
        except KeyError:  # a duplicated tab: a key of its own
            text = new_key()
            kept = self.store.claim(text, owner)
            self.field.value = text
        self.key = text
        if kept is not None:
            session, view_name = kept
            self.view.restore(session, view_name)

    def close(self) -> None:
        if self.key is not None:
            self.store.keep(self.key, id(self.view), self.view.session,
                            self.view.views.current)
