"""Numbers in `.tir` files: what counts as one, its SI value, and the text to write back.

Reading: ``si = round(exact(text) × factor)`` — the decimal text and the unit factor are
multiplied exactly (fractions) and rounded to a double once. With factor 1 this is plain
``float(text)``.

Writing: for an SI value ``v`` the writer wants the *shortest* decimal text ``t`` with
``read(t) == v`` exactly. With factor 1 that is ``repr(v)``. Otherwise the set of reals
that round to ``v`` is an interval of width ulp(v); divided by the factor it is an interval
of file-unit values, which always holds decimals — the shortest one is found by rounding
``v / factor`` to 1, 2, … significant digits until one re-reads to ``v``. (Multiplying a
parsed double by a float factor instead would make some SI values unreachable.)
"""

from __future__ import annotations

import math
import re
from decimal import Context, Decimal
from fractions import Fraction

# A .tir number: optional sign, digits with an optional point, optional exponent
# (3-digit exponents such as 1.75e+005 occur; Fortran's D exponent is accepted too).
# Deliberately stricter than float(): ASCII digits only, no "inf", "nan" or "1_000".
NUMBER = r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eEdD][-+]?[0-9]+)?"
_NUMBER_RE = re.compile(NUMBER)
_EXPONENT_RE = re.compile(r"[eEdD]([-+]?)([0-9]+)$")

# Exponents beyond this are rejected before Fraction arithmetic (1e999999 would be slow).
_MAX_EXPONENT = 400


def is_number(text: str) -> bool:
    return _NUMBER_RE.fullmatch(text) is not None


def _normalise(text: str) -> str:
    return text.replace("d", "e").replace("D", "e") if "d" in text or "D" in text else text


# Digits beyond these cannot change the double a text rounds to (17 are enough).
_EXACT_DIGITS = Context(prec=40)


def to_si(text: str, factor: Fraction) -> float:
    """SI value of a number text (which must satisfy :func:`is_number`) in file units.

    Raises ``OverflowError`` when the value is out of double range.
    """
    text = _normalise(text)
    if factor == 1:
        value = float(text)  # correctly rounded, any length or exponent
        if math.isinf(value):
            raise OverflowError(text)
        return value
    m = _EXPONENT_RE.search(text)
    if m and (len(m.group(2)) > 4 or int(m.group(2)) > _MAX_EXPONENT):
        # Far outside double range: zero, or an overflow (without building 10**huge).
        if m.group(1) == "-" or all(c in "0.+-" for c in text[: m.start()]):
            return 0.0
        raise OverflowError(text)
    exact = Fraction(text) if len(text) < 60 else Fraction(_EXACT_DIGITS.create_decimal(text))
    return float(exact * factor)  # float(Fraction) raises OverflowError if too big


def _decimal(value: Fraction, digits: int) -> Decimal:
    """``value`` rounded to ``digits`` significant decimal digits (half-even)."""
    ctx = Context(prec=digits)
    return ctx.divide(Decimal(value.numerator), Decimal(value.denominator))


def shortest_decimal(value: float, factor: Fraction) -> Decimal:
    """The shortest decimal ``d`` (in file units) with ``to_si(str(d), factor) == value``."""
    if not math.isfinite(value):
        raise ValueError(f"not a finite number: {value!r}")
    if value == 0.0:
        return Decimal(0)
    if factor == 1:
        return Decimal(repr(value))
    target = Fraction(value) / factor
    for digits in range(1, 40):
        d = _decimal(target, digits)
        # The nearest `digits`-digit decimal, and its neighbours: the interval of
        # texts that re-read to `value` is not symmetric at a power of two.
        exponent = d.as_tuple().exponent
        assert isinstance(exponent, int)  # d is finite
        ulp = Decimal((0, (1,), exponent))
        for candidate in (d, d - ulp, d + ulp):
            if float(Fraction(candidate) * factor) == value:
                return candidate
    raise AssertionError(f"no decimal re-reads to {value!r}")  # pragma: no cover


def format_decimal(d: Decimal, *, style: str = "") -> str:
    """Write ``d`` like the text it replaces: ``style`` is the old value's text ("" for new).

    E-notation when the old text used it (keeping its 'e'/'E' and exponent width, so
    MF-Tool's ``1.75e+005`` stays in kind), or when the number is very large or small;
    otherwise plain, with ".0" kept for integers if the old text had a point.
    """
    sign, digit_tuple, exponent = d.normalize().as_tuple()
    assert isinstance(exponent, int)
    digits = "".join(map(str, digit_tuple)) or "0"
    if digits == "0":
        return "0.0" if "." in style else "0"
    minus = "-" if sign else ""
    sci_exp = len(digits) - 1 + exponent  # value = d.ddd × 10^sci_exp
    old_exp = _EXPONENT_RE.search(_normalise(style)) if style else None
    if old_exp or not -5 <= sci_exp < 16:
        mantissa = digits[0] + ("." + digits[1:] if len(digits) > 1 else "")
        letter, width = "e", 2
        if old_exp:
            raw = style[old_exp.start()]
            letter = raw  # e, E, or Fortran's d/D as the file wrote it
            width = len(old_exp.group(2))
            if "." in style.split(raw)[0] and "." not in mantissa:
                mantissa += ".0"
        exp_sign = "-" if sci_exp < 0 else "+"
        return f"{minus}{mantissa}{letter}{exp_sign}{abs(sci_exp):0{width}d}"
    if exponent >= 0:
        text = digits + "0" * exponent
        return minus + text + (".0" if "." in style else "")
    point = len(digits) + exponent
    if point > 0:
        return f"{minus}{digits[:point]}.{digits[point:]}"
    return f"{minus}0.{'0' * -point}{digits}"


def number_text(value: float, factor: Fraction, *, style: str = "") -> str:
    """The text to write for SI ``value`` in a file whose unit factor is ``factor``."""
    return format_decimal(shortest_decimal(value, factor), style=style)
