"""Keys a `.tir` file lacks: each lands in its own section, whatever the order of the edits.

A key of an existing section goes after that section's last key; a section the file lacks
is created as its own block ([SECTION] header, its keys, the file's banner style) at its
place in the manual's section order. Every line the edit does not add stays as it was.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from models import schema
from models.tir import read_tir
from tests.conftest import PRESETS, shared_tir_files

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
NEGATIVE = "jcmadsen_NOT_TNO_matlab_style_235_60R16.tir"

# Ends in [DIMENSION], has no [SCALING_COEFFICIENTS] and no final newline.
ENDS_IN_DIMENSION = (
    "[MODEL]\nFITTYP = 6\n[VERTICAL]\nFNOMIN = 4000\n"
    "[DIMENSION]\nUNLOADED_RADIUS = 0.3135"
)


def added_lines(before, after) -> list[str]:
    """The texts of ``after``'s lines that are not ``before``'s, asserting that every line
    of ``before`` is in ``after``, unchanged and in order (a line that had no final
    newline may have gained one, when lines were added after it)."""
    old = [(line.text, line.ending) for line in before.lines]
    added, i = [], 0
    for line in after.lines:
        if i < len(old) and line.text == old[i][0] and (
                line.ending == old[i][1] or (i == len(old) - 1 and not old[i][1])):
            i += 1
        else:
            added.append(line.text)
    assert i == len(old), f"original line {i + 1} changed or lost: {old[i][0]!r}"
    return added


def assert_at_home(before, after, edits):
    """Every edited key is found in its schema section with the edited value; keys of a
    section the file had come after all of that section's keys, in edit order."""
    again = read_tir(after.to_bytes(), name=after.name)
    homes: dict[str, list[str]] = {}
    for name, value in edits.items():
        key = name.rpartition(".")[2]
        spec = schema.find(key)
        entry = again.entry(key, spec.section)
        assert entry is not None, f"{key} is not in [{spec.section}]"
        assert entry.value == value
        homes.setdefault(spec.section, []).append(key)
    for section, keys in homes.items():
        if section in before.sections():
            original = [e.key for e in before.entries(section)]
            assert [e.key for e in again.entries(section)] == original + keys


# --- the reviewer's reproductions --------------------------------------------------------

def test_a_key_of_the_last_section_and_a_new_section_at_the_end_of_the_file():
    doc = read_tir(ENDS_IN_DIMENSION, name="t.tir")
    for edits in ({"WIDTH": 0.205, "LMUY": 0.9}, {"LMUY": 0.9, "WIDTH": 0.205}):
        out = doc.with_values(edits)
        assert out.text() == ENDS_IN_DIMENSION + (
            "\nWIDTH           = 0.205\n"
            "[SCALING_COEFFICIENTS]\n"
            "LMUY            = 0.9"  # still no final newline
        )
        assert out.entry("WIDTH").section == "DIMENSION"
        assert out.entry("LMUY").section == "SCALING_COEFFICIENTS"


@pytest.mark.parametrize("edits", [{"Q_RE0": 0.5, "C_BX0": 0.25},
                                   {"C_BX0": 0.25, "Q_RE0": 0.5}])
def test_a_vertical_key_and_a_new_structural_section_in_the_car_preset(edits):
    doc = read_tir(CAR)
    out = doc.with_values(edits)
    lines = out.text().splitlines()
    at = lines.index("FNOMIN                   = 4000")  # the last key of [VERTICAL]
    assert lines[at + 1 : at + 6] == [
        "Q_RE0                    = 0.5",
        "$-----structural",  # a banner like the file's "$-----vertical"
        "[STRUCTURAL]",
        "C_BX0                    = 0.25",
        "$-----long_slip_range",
    ]
    assert (out.entry("Q_RE0").section, out.entry("C_BX0").section) == (
        "VERTICAL", "STRUCTURAL")
    assert len(added_lines(doc, out)) == 4


def test_two_new_sections_at_one_place_come_in_the_manuals_order():
    doc = read_tir(CAR)
    # [CONTACT_PATCH] goes before [VERTICAL], [STRUCTURAL] and [INERTIA] after it...
    out = doc.with_values({"C_BX0": 0.25, "Q_A1": 0.5, "MASS": 9.0, "Q_RE0": 0.5})
    sections = out.sections()
    assert sections.index("INERTIA") < sections.index("CONTACT_PATCH") \
        < sections.index("VERTICAL") < sections.index("STRUCTURAL")
    # ... [INERTIA] and [CONTACT_PATCH] both before [VERTICAL]'s banner: in that order.
    lines = out.text().splitlines()
    at = lines.index("$-----vertical")
    assert [line.split()[0] for line in lines[at - 6 : at]] == [
        "$-----inertia", "[INERTIA]", "MASS", "$-----contact_patch", "[CONTACT_PATCH]", "Q_A1"]
    assert_at_home(doc, out, {"C_BX0": 0.25, "Q_A1": 0.5, "MASS": 9.0, "Q_RE0": 0.5})


def test_a_fixed_width_banner_style_is_kept(shared_tir_dir):
    path = shared_tir_dir / "chrono_pac2002_sedan_noheader_missing_sections.tir"
    doc = read_tir(path)
    out = doc.with_values({"QSY1": 0.01, "PTY2": 2.0, "QSY2": 0.0})
    lines = out.text().split("\r\n")
    at = lines.index("[ROLLING_COEFFICIENTS]")
    # the file's banners end in one column (70): "$-----...-----aligning"
    assert lines[at - 1] == "$" + "-" * 49 + "rolling_coefficients"
    assert len(lines[at - 1]) == len(lines[at + 3]) == 70
    assert lines[at + 3].endswith("aligning")
    assert lines[at + 1 : at + 3] == ["QSY1                     = 0.01",
                                      "QSY2                     = 0"]


def test_a_section_before_the_first_one_stays_below_the_files_header_comments():
    text = "$ my tyre, measured 2002\n$-----vertical\n[VERTICAL]\nFNOMIN = 4000\n"
    out = read_tir(text).with_values({"FILE_TYPE": "tir"})
    assert out.text() == ("$ my tyre, measured 2002\n$-----mdi_header\n[MDI_HEADER]\n"
                          "FILE_TYPE = 'tir'\n$-----vertical\n[VERTICAL]\nFNOMIN = 4000\n")


# --- any set of missing keys, in any order -------------------------------------------------

SOURCES = [*sorted((PRESETS / "tyres").glob("*.tir")),
           *(p for p in shared_tir_files() if p.name != NEGATIVE)]
TEXT_VALUES = ["tir", "ASCII", "MF_05", "CAR", "LEFT"]


def missing_specs(doc) -> list[schema.ParamSpec]:
    """Schema keys outside [UNITS] that ``doc`` has neither in their section nor, by the
    bare key, anywhere else (an edit of those would change the existing line)."""
    return [spec for spec in schema.PARAMETERS.values()
            if spec.section != "UNITS" and doc.entry(spec.key) is None
            and doc.entry(spec.key, spec.section) is None]


@pytest.mark.parametrize("source", [ENDS_IN_DIMENSION, *SOURCES],
                         ids=lambda s: getattr(s, "name", "ends_in_dimension"))
@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_random_missing_keys_land_in_their_sections(source, data):
    doc = read_tir(source)
    specs = missing_specs(doc)
    chosen = data.draw(st.lists(st.sampled_from(specs), min_size=1, max_size=8,
                                unique_by=lambda s: s.key))  # drawn in random order
    edits: dict[str, float | str] = {}
    for spec in chosen:
        name = spec.name if data.draw(st.booleans()) else spec.key
        if spec.value_type == "text":
            edits[name] = data.draw(st.sampled_from(TEXT_VALUES))
        else:
            edits[name] = data.draw(st.floats(-1e6, 1e6, allow_nan=False))
    out = doc.with_values(edits)
    added = added_lines(doc, out)
    new_sections = {s.section for s in chosen} - set(doc.sections())
    banners = [line for line in added if line.startswith("$")]
    assert len(added) == len(chosen) + len(new_sections) + len(banners)
    assert len(banners) <= len(new_sections)
    assert_at_home(doc, out, edits)
    # the same edits in the opposite order put every key in the same section
    backwards = doc.with_values(dict(reversed(list(edits.items()))))
    assert {(e.section, e.key) for e in backwards.entries()} == \
        {(e.section, e.key) for e in out.entries()}
