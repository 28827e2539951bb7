"""Which Delft-Tyre model a `.tir` file is for, from what the file says about itself.

Indications, strongest first (the first one present decides; any that disagree become
notes, so the user sees the conflict and can override the model):

1. PROPERTY_FILE_FORMAT: 'SWIFT-TYRE'; 'MCTYRE'/'MF-MCTYRE' (anything with MC); 'PAC2002',
   'MF_05', 'MF-TYRE' (MF-Tyre 5.x); 'MF_61', 'PAC_MF6…' (MF 6.x).
2. FITTYP (or the manual's misspelt FITITYP): 6 or 21 MF-Tyre 5.2, 5 MF-Tyre 5.0/5.1
   (read as 5.2, which reduces to it with Table 1's new parameters at their defaults),
   61/62 MF 6.x.
3. TYPE = 'MOTORCYCLE' -> MF-MCTyre.
4. SWIFT's rigid ring: [STRUCTURAL]/[CONTACT_PATCH] keys of Table 53 with values (not
   Q_BVX/Q_BVT, which MF 6.1's [STRUCTURAL] has too), or USE_MODE's +20 rigid-ring digit.
5. A TIRE_VERSION (a key, FILE_VERSION written as text, or the header comment
   ``! : TIRE_VERSION : SWIFT-Tyre 1.0``).
6. MF-MCTyre-only keys. PCY2, LCC, LKC, LEC, LKYKA exist only there; PKY4..PKY7, PEY5,
   QDZ10, QDZ11, RBX3, RBY4, PTY3 also occur in MF 6.x and Adams PAC2002 files, so they
   count only in a file that says nothing else, and only three or more of them.

SWIFT-Tyre computes its slip forces with MF-Tyre 5.2, so an MF-Tyre 5.2 indication
(FITTYP 21 in the manual's example) agrees with SWIFT.
"""

from __future__ import annotations

import math
import re

from models.schema import ModelKind
from models.tir.document import TirDocument
from models.tir.lexer import Kind

MF52, MC11, SWIFT10, MF6X = ModelKind.MF52, ModelKind.MC11, ModelKind.SWIFT10, ModelKind.MF6X

MC_ONLY_KEYS = ("PCY2", "LCC", "LKC", "LEC", "LKYKA")
MC_SHARED_KEYS = ("PKY4", "PKY5", "PKY6", "PKY7", "PEY5", "QDZ10", "QDZ11", "RBX3", "RBY4",
                  "PTY3")
SWIFT_RING_KEYS = {
    "STRUCTURAL": ("C_BX0", "C_RX", "C_BT0", "C_BY", "C_RY", "C_BGAM", "C_RP", "K_BX",
                   "K_RX", "K_BT", "K_BY", "K_RY", "K_BGAM", "K_RP"),
    "CONTACT_PATCH": ("Q_A1", "Q_A2", "Q_LBF", "Q_LOS1", "Q_LOS2", "Q_LIMP1", "Q_LIMP2",
                      "Q_KC1", "Q_KC2", "Q_AMIN", "FLT_A"),
}

# The point first: `check` shows the note shortened on its one-line summary.
MF6X_NOTE = (
    "MF 6.x file: loaded for viewing, evaluated only if you choose that model (CLI: --model "
    "mf6x), then with the MF-Tyre 5.2 equations, MF 6.x-only parameters ignored (the "
    "explorer implements MF-Tyre 5.2, not MF 6.x)"
)

_TIRE_VERSION_RE = re.compile(r"TIRE_VERSION\s*:\s*(.+)", re.IGNORECASE)


def _kind_of_format(text: str) -> ModelKind | None:
    t = text.upper().replace(" ", "")
    if "SWIFT" in t:
        return SWIFT10
    if "MC" in t or "MOTORCYCLE" in t:
        return MC11
    if re.search(r"MF_?6|MF-?TYRE6|PAC_?MF6|MF6[12]", t):
        return MF6X
    if "PAC2002" in t or re.search(r"MF_?0?5|MF-?TYRE5|MF5", t):
        return MF52
    return None


def _kind_of_fittyp(fittyp: float) -> ModelKind | None:
    return {5: MF52, 6: MF52, 21: MF52, 61: MF6X, 62: MF6X}.get(int(fittyp)) \
        if fittyp == int(fittyp) else None


def _tire_version(doc: TirDocument) -> str | None:
    """A TIRE_VERSION key, a FILE_VERSION given as text ('MF-MCTyre 1.1'), or the
    ``TIRE_VERSION :`` line of the header comments."""
    for key in ("TIRE_VERSION", "FILE_VERSION"):
        entry = doc.entry(key)
        text = entry.raw.strip("'\" ") if entry is not None else ""
        if text and not isinstance(entry.value, float):  # type: ignore[union-attr]
            return text
    for line in doc.lines[:80]:
        if line.kind is Kind.COMMENT and (m := _TIRE_VERSION_RE.search(line.text)):
            return m.group(1).strip()
    return None


def _numeric_keys(doc: TirDocument, keys: tuple[str, ...], section: str | None = None
                  ) -> list[str]:
    return [k for k in keys if isinstance(doc.value(k, section), float)]


def detect_model(doc: TirDocument) -> tuple[ModelKind, list[str]]:
    """The model ``doc`` is for, and notes on how that was decided (conflicts, MF 6.x)."""
    votes: list[tuple[ModelKind, str]] = []  # strongest first
    notes: list[str] = []

    fmt = doc.value("PROPERTY_FILE_FORMAT")
    if isinstance(fmt, str) and fmt.strip():
        kind = _kind_of_format(fmt)
        if kind is None:
            notes.append(f"PROPERTY_FILE_FORMAT {fmt!r} is not one of the Delft-Tyre models")
        else:
            votes.append((kind, f"PROPERTY_FILE_FORMAT {fmt!r}"))

    fit_entry = doc.entry("FITTYP")  # falls back to FITITYP
    fittyp = fit_entry.value if fit_entry is not None else None
    fit_key = fit_entry.key if fit_entry is not None else "FITTYP"
    if isinstance(fittyp, float) and math.isfinite(fittyp):
        kind = _kind_of_fittyp(fittyp)
        if kind is None:
            notes.append(f"{fit_key} = {fittyp:g} is not a known Magic Formula version")
        else:
            votes.append((kind, f"{fit_key} = {fittyp:g}"))
            if fittyp == 5:
                says_52 = isinstance(fmt, str) and "PAC2002" in fmt.upper()
                conflict = (f" while PROPERTY_FILE_FORMAT {fmt!r} is a 5.2-level format "
                            "(they disagree)") if says_52 else ""
                notes.append(f"{fit_key} = 5 is MF-Tyre 5.0/5.1{conflict}: read as MF-Tyre "
                             "5.2, which reduces to 5.0/5.1 with the new parameters of "
                             "Table 1 at their defaults")

    tyre_type = doc.value("TYPE")
    if isinstance(tyre_type, str) and "MOTORCYCLE" in tyre_type.upper():
        votes.append((MC11, f"TYPE {tyre_type!r}"))

    ring = [k for section, keys in SWIFT_RING_KEYS.items()
            for k in _numeric_keys(doc, keys, section)]
    use_mode = doc.value("USE_MODE")
    if ring:
        votes.append((SWIFT10, f"SWIFT rigid-ring parameters ({', '.join(ring[:3])}, ...)"))
    elif isinstance(use_mode, float) and math.isfinite(use_mode) and abs(use_mode) >= 20:
        votes.append((SWIFT10, f"USE_MODE = {use_mode:g} (rigid ring)"))

    version = _tire_version(doc)
    if version is not None and (kind := _kind_of_format(version)) is not None:
        votes.append((kind, f"version {version!r}"))

    mc_only = _numeric_keys(doc, MC_ONLY_KEYS)
    if mc_only:
        votes.append((MC11, f"MF-MCTyre keys {', '.join(mc_only)}"))
    mc_shared = _numeric_keys(doc, MC_SHARED_KEYS)
    if not votes and len(mc_shared) >= 3:
        votes.append((MC11, f"MF-MCTyre keys {', '.join(mc_shared[:4])}, ..."))

    if not votes:
        notes.append("the file names no model (no PROPERTY_FILE_FORMAT, FITTYP or "
                     "model-specific keys): read as MF-Tyre 5.2")
        return MF52, notes

    kind, reason = votes[0]
    # An MF-Tyre 5.2 indication agrees with SWIFT (its slip forces are MF-Tyre 5.2); a
    # stronger MF 5.2 indication gives way to SWIFT's own structure.
    if kind is MF52 and any(k is SWIFT10 for k, _ in votes[1:]):
        kind, reason = next((k, r) for k, r in votes if k is SWIFT10)
    for other, why in votes:
        if other is kind or (kind is SWIFT10 and other is MF52):
            continue
        notes.append(f"{why} suggests {other}, but {reason} says {kind}: read as {kind}")
    if kind is MF6X:
        notes.append(MF6X_NOTE)
    return kind, notes
