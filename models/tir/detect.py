"""Which model a `.tir` file is for, from what the file says about itself.

Every model of the registry (models.registry) lists the indications a file gives of being
it (its ``detect``); this module weighs them. Indications of the 2002 models and MF 6.x,
strongest first (the first one present decides; any that disagree become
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

A three-digit USE_MODE (MF 6.x files write 124) is not Table 18's rigid-ring digit and is
no SWIFT indication.

SWIFT-Tyre computes its slip forces with MF-Tyre 5.2, so an MF-Tyre 5.2 indication
(FITTYP 21 in the manual's example) agrees with SWIFT.
"""

from __future__ import annotations

import math
import re

from models.tir.document import TirDocument
from models.tir.lexer import Kind

_TIRE_VERSION_RE = re.compile(r"TIRE_VERSION\s*:\s*(.+)", re.IGNORECASE)


def tire_version(doc: TirDocument) -> str | None:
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


def detect_model(doc: TirDocument) -> tuple[str, list[str]]:
    """The model (registry kind) ``doc`` is for, and notes on how that was decided
    (conflicts, the model's own note)."""
    from models import registry

    votes: list[tuple[int, int, str, str]] = []  # (rank, order, kind, reason)
    for order, spec in enumerate(registry.specs()):
        if spec.detect is None:
            continue
        votes += [(i.rank, order, spec.kind, i.reason) for i in spec.detect(doc)]
    votes.sort()
    notes: list[str] = []

    fmt = doc.value("PROPERTY_FILE_FORMAT")
    if (isinstance(fmt, str) and fmt.strip()
            and not any(rank == registry.FORMAT for rank, *_ in votes)):
        notes.append(f"PROPERTY_FILE_FORMAT {fmt!r} is not one of the Delft-Tyre models")
    fit_entry = doc.entry("FITTYP")  # falls back to FITITYP
    fittyp = fit_entry.value if fit_entry is not None else None
    if fit_entry is not None and isinstance(fittyp, float) and math.isfinite(fittyp):
        if not any(rank == registry.FITTYP for rank, *_ in votes):
            notes.append(f"{fit_entry.key} = {fittyp:g} is not a known Magic Formula "
                         "version")
        elif fittyp == 5:
            says_52 = isinstance(fmt, str) and "PAC2002" in fmt.upper()
            conflict = (f" while PROPERTY_FILE_FORMAT {fmt!r} is a 5.2-level format "
                        "(they disagree)") if says_52 else ""
            notes.append(f"{fit_entry.key} = 5 is MF-Tyre 5.0/5.1{conflict}: read as "
                         "MF-Tyre 5.2, which reduces to 5.0/5.1 with the new parameters of "
                         "Table 1 at their defaults")
    # Keys shared with other models count only in a file that says nothing else.
    strong = [v for v in votes if v[0] != registry.WEAK_KEYS]
    votes = strong or votes

    if not votes:
        notes.append("the file names no model (no PROPERTY_FILE_FORMAT, FITTYP or "
                     "model-specific keys): read as MF-Tyre 5.2")
        return registry.DEFAULT_KIND, notes

    _, _, kind, reason = votes[0]
    # An indication of a model gives way to one of a model it yields to (MF-Tyre 5.2 to
    # SWIFT-Tyre, whose slip forces are MF-Tyre 5.2): the two agree.
    yields_to = {str(k) for k in registry.get(kind).yields_to}
    stronger = next(((k, r) for _, _, k, r in votes if k in yields_to), None)
    if stronger is not None:
        kind, reason = stronger
    agreeing = {kind} | {s.kind for s in registry.specs() if kind in map(str, s.yields_to)}
    seen: set[tuple[str, str]] = set()
    for _, _, other, why in votes:
        if other in agreeing or (other, why) in seen:
            continue
        seen.add((other, why))
        notes.append(f"{why} suggests {other}, but {reason} says {kind}: read as {kind}")
    return kind, notes
