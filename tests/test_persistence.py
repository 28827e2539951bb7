"""The per-tab key store behind "edits survive a reload" (explorer.panels.persistence)."""

from __future__ import annotations

import pytest

from explorer.panels.persistence import TabStore, new_key, valid_key
from explorer.session import Session
from tests.conftest import MANUAL_TYRE


class _Clock:
    now = 0.0

    def __call__(self) -> float:
        return self.now


def test_a_key_brings_back_what_its_tab_left_once():
    store = TabStore()
    key = new_key()
    assert valid_key(key) and not valid_key("x" * 32) and not valid_key(key[:-1])
    assert store.claim(key, owner=1) is None  # a new tab: nothing kept
    session = object()
    store.keep(key, owner=1, session=session, view="Teaching")
    assert store.claim(key, owner=2) == (session, "Teaching")  # the reloaded tab
    assert store.claim(key, owner=2) is None  # taken: not handed out twice


def test_a_live_key_is_not_shared_with_a_duplicated_tab():
    store = TabStore()
    key = new_key()
    store.claim(key, owner=1)
    with pytest.raises(KeyError):
        store.claim(key, owner=2)


def test_kept_states_expire_and_are_bounded():
    clock = _Clock()
    store = TabStore(max_kept=2, keep_seconds=10.0, clock=clock)
    keys = [new_key() for _ in range(3)]
    for owner, key in enumerate(keys):
        store.claim(key, owner)
        store.keep(key, owner, session=owner, view="Forces")
    assert store.claim(keys[0], 9) is None  # the oldest went (at most 2 kept)
    clock.now = 11.0
    assert store.claim(keys[2], 9) is None  # expired


def test_a_session_adopts_another_ones_whole_state():
    old = Session.from_file(MANUAL_TYRE)
    old.edit("LMUY", 0.9)
    old.edit("LKY", 1.1)
    old.set_point(Fz=3300.0)
    old.set_settings(load_family=True)
    old.freeze_comparison()
    new = Session.from_file(MANUAL_TYRE)
    new.adopt(old)
    assert new.edits() == old.edits() and new.point == old.point
    assert new.settings == old.settings and new.comparison is old.comparison
    assert new.export() == old.export()
    assert new.undo() and new.edits() == [("LMUY", 1.0, 0.9)]
    assert old.edits() == [("LKY", 1.0, 1.1), ("LMUY", 1.0, 0.9)]  # its own history
