"""One checker for loads, GUI edits and the models' own conditions (models.param_checks):
an edit that makes the set impossible is refused with the checker's message and not
applied; the registry's per-model conditions are the checker's functions."""

from __future__ import annotations

import pytest

from explorer.session import Session
from models import load_tyre, mfmc, param_checks, registry
from models.errors import TyreFileError
from tests.conftest import PRESETS

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
BIKE = PRESETS / "tyres" / "mfmc_120_70R17_front.tir"


def _with(path, key: str, value: str) -> bytes:
    """The preset's text with ``key``'s value replaced (the preset has the key)."""
    lines = path.read_text().splitlines(keepends=True)
    for i, line in enumerate(lines):
        if line.split("=")[0].strip() == key:
            lines[i] = f"{key} = {value}\n"
            return "".join(lines).encode()
    raise AssertionError(f"{key} not in {path.name}")


def _load_message(key: str, value: str) -> str:
    """The checker's message when a file has ``key = value`` (what a load says)."""
    with pytest.raises(TyreFileError) as err:
        load_tyre(_with(CAR, key, value), name=CAR.name)
    return err.value.message


@pytest.fixture
def session() -> Session:
    return Session(load_tyre(CAR))


@pytest.mark.parametrize(("key", "value", "match"), [
    ("FZMIN", 20000.0, "FZMIN = 20000 is above FZMAX"),
    ("FZMAX", -10.0, "FZMIN = 0 is above FZMAX = -10"),
    ("KPUMIN", 2.0, "KPUMIN = 2 is above KPUMAX"),
    ("ALPMAX", -2.0, "ALPMIN = -1.5708 is above ALPMAX = -2"),
    ("FNOMIN", 1e308, "overflow"),
    ("PKX3", 1e3, "overflow"),
    ("USE_MODE", 124.0, "Table 18"),
])
def test_an_impossible_edit_is_refused_and_not_applied(session, key, value, match):
    before = session.tyre
    version = session.version
    with pytest.raises(TyreFileError, match=match) as err:
        session.edit(key, value)
    assert err.value.key == key.replace("MAX", "MIN")  # a range is named by its minimum
    assert "the edit is not applied" in err.value.message or key == "USE_MODE"
    assert session.tyre is before and session.version == version
    assert session.edits() == [] and not session.can_undo


@pytest.mark.parametrize(("key", "value"), [("FZMIN", "20000"), ("KPUMIN", "2"),
                                            ("FNOMIN", "1e308")])
def test_the_edit_is_refused_with_the_message_of_a_load(session, key, value):
    """The same checker: the message of the refused edit is the one a file with that value
    gets on load (before the edit's own suffix)."""
    with pytest.raises(TyreFileError) as err:
        session.edit(key, float(value))
    load = _load_message(key, value).removesuffix(" (strict=False or --lenient loads it anyway)")
    assert err.value.message == f"{load}: the edit is not applied"


@pytest.mark.parametrize(("key", "value", "match"), [
    ("FNOMIN", 0.0, "nominal load must be positive"),
    ("FNOMIN", -1.0, "nominal load must be positive"),
    ("UNLOADED_RADIUS", 0.0, "unloaded radius must be positive"),
])
def test_a_non_positive_dimension_is_refused(session, key, value, match):
    with pytest.raises(TyreFileError, match=match):
        session.edit(key, value)
    assert session.edits() == []


def test_a_possible_edit_still_applies_and_the_refusal_keeps_earlier_edits(session):
    session.edit("FZMIN", 500.0)
    session.edit("LMUY", 0.9)
    with pytest.raises(TyreFileError):
        session.edit("FZMIN", 1e5)
    assert session.value("FZMIN") == 500.0 and session.value("LMUY") == 0.9
    assert dict((k, new) for k, _old, new in session.edits()) == {"FZMIN": 500.0,
                                                                  "LMUY": 0.9}


def test_edit_many_is_refused_as_a_whole(session):
    with pytest.raises(TyreFileError, match="FZMIN"):
        session.edit_many({"LMUY": 0.8, "FZMIN": 1e5})
    assert session.edits() == []


def test_a_finding_the_loaded_file_already_had_does_not_block_edits():
    """A file loaded with strict=False (its inverted range said in the warnings) can still
    be edited; a new impossible value is refused."""
    tyre = load_tyre(_with(CAR, "FZMIN", "20000"), name=CAR.name, strict=False)
    session = Session(tyre)
    session.edit("LMUY", 0.9)
    session.edit("FZMIN", 30000.0)  # still the range the file had inverted
    assert session.value("FZMIN") == 30000.0
    with pytest.raises(TyreFileError, match="KPUMIN"):
        session.edit("KPUMIN", 2.0)


def test_the_models_conditions_after_an_edit_are_warnings(tmp_path):
    """MF-MCTyre 1.1's C_y + C_γ < 2 (129) is a condition the model states: an edit that
    breaks it applies, and the tyre says so."""
    session = Session(load_tyre(BIKE))
    assert not any("(129)" in w for w in session.tyre.warnings)
    session.edit("PCY2", 1.9)
    assert session.value("PCY2") == 1.9
    assert any("(129)" in w for w in session.tyre.warnings)


# -- the registry's per-model check is the checker's function --------------------------
def test_the_registry_entries_are_the_checker_s_functions():
    for spec in registry.specs():
        check = spec.checks()
        assert check.__module__ == "models.param_checks", spec.kind
    assert registry.MC11.checks() is param_checks.mc11_conditions
    assert registry.MF52.checks() is param_checks.no_conditions
    assert mfmc.check_parameters is param_checks.mc11_conditions  # the package's old name


@pytest.mark.parametrize("edit", [{"PCY2": 1.2}, {"LCC": 1.9}, {"PCY2": 0.0},
                                  {"PEY5": 1.5}, {"WIDTH": 0.0}])
def test_the_registry_entry_and_the_loaded_tyre_say_the_same(edit):
    tyre = load_tyre(BIKE)
    edited = tyre.with_params(**edit)
    said = registry.get(edited.model).checks()(edited.params, source=BIKE.name)
    assert said, edit  # each edit breaks a condition
    assert said == param_checks.mc11_conditions(edited.params, source=BIKE.name)
    assert set(said) <= set(edited.warnings)
