"""The unit names a `.tir` [UNITS] section may use, and the exact factors to SI.

A [UNITS] section names one unit for each base quantity (LENGTH, ANGLE, FORCE, MASS,
TIME). A parameter's factor to SI follows from its :class:`models.units.Dimension`:
``factor = Π unit_factor(q) ** exponent(q)``, so N/m in a kN/mm file is 1000/0.001 = 1e6.

Factors are exact rationals (:class:`fractions.Fraction`): every unit here is an exact
decimal multiple of its SI unit except the degree, whose π is a 50-digit rational far
beyond double precision. Converting exactly and rounding once is what lets the writer
choose a text that re-loads to exactly the SI value that was edited
(see :mod:`models.tir.numbers`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction

from models.units import Dimension

# π to 50 digits: the degree's factor is π/180; double precision needs 17.
_PI = Fraction("3.14159265358979323846264338327950288419716939937510")

# [UNITS] key -> the Dimension field it sets.
QUANTITY_OF_UNIT_KEY: dict[str, str] = {
    "LENGTH": "length",
    "ANGLE": "angle",
    "FORCE": "force",
    "MASS": "mass",
    "TIME": "time",
}

SI_NAMES: dict[str, str] = {
    "length": "m",
    "angle": "rad",
    "force": "N",
    "mass": "kg",
    "time": "s",
}

_ONE = Fraction(1)

# Unit names (as usually spelt; matched case-insensitively) -> exact factor to SI.
UNIT_FACTORS: dict[str, dict[str, Fraction]] = {
    "length": {
        **dict.fromkeys(("meter", "meters", "metre", "metres", "m"), _ONE),
        **dict.fromkeys(("mm", "millimeter", "millimeters", "millimetre"), Fraction(1, 1000)),
        **dict.fromkeys(("cm", "centimeter", "centimeters", "centimetre"), Fraction(1, 100)),
        **dict.fromkeys(("km", "kilometer", "kilometers", "kilometre"), Fraction(1000)),
        **dict.fromkeys(("inch", "inches", "in"), Fraction("0.0254")),
        **dict.fromkeys(("foot", "feet", "ft"), Fraction("0.3048")),
    },
    "angle": {
        **dict.fromkeys(("radian", "radians", "rad"), _ONE),
        **dict.fromkeys(("degree", "degrees", "deg"), _PI / 180),
    },
    "force": {
        **dict.fromkeys(("newton", "newtons", "N"), _ONE),
        **dict.fromkeys(("kN", "kilonewton", "kilonewtons"), Fraction(1000)),
        # The pound-force: 0.45359237 kg × 9.80665 m/s² (exact by definition).
        **dict.fromkeys(("lbf", "pound_force"), Fraction("0.45359237") * Fraction("9.80665")),
    },
    "mass": {
        **dict.fromkeys(("kg", "kilogram", "kilograms"), _ONE),
        **dict.fromkeys(("gram", "grams", "g"), Fraction(1, 1000)),
        **dict.fromkeys(("lbm", "pound_mass"), Fraction("0.45359237")),
        **dict.fromkeys(("tonne", "ton_metric"), Fraction(1000)),
    },
    "time": {
        **dict.fromkeys(("second", "seconds", "sec", "s"), _ONE),
        **dict.fromkeys(("ms", "millisecond", "milliseconds"), Fraction(1, 1000)),
        **dict.fromkeys(("minute", "minutes", "min"), Fraction(60)),
        **dict.fromkeys(("hour", "hours", "h"), Fraction(3600)),
    },
}


_BY_LOWER_NAME = {
    quantity: {name.lower(): factor for name, factor in names.items()}
    for quantity, names in UNIT_FACTORS.items()
}


def unit_factor(quantity: str, name: str) -> Fraction:
    """Exact factor from the named unit to SI; ``KeyError`` for an unknown name."""
    return _BY_LOWER_NAME[quantity][name.strip().lower()]


def known_names(quantity: str) -> list[str]:
    return list(UNIT_FACTORS[quantity])


@dataclass(frozen=True, slots=True)
class Conversion:
    """File units -> SI for one dimension: ``si = file_value * factor`` (exactly, then rounded)."""

    factor: Fraction
    file_unit: str  # as the file's [UNITS] spell it, e.g. "mm", "kN/mm", "1/degree"
    si_unit: str  # e.g. "m", "N/m", "1/rad"

    @property
    def is_identity(self) -> bool:
        return self.factor == 1

    def __str__(self) -> str:
        if not self.file_unit or self.file_unit == self.si_unit:
            return self.si_unit or "1"
        if self.is_identity:
            return f"{self.file_unit} = {self.si_unit}"
        return f"{self.file_unit} -> {self.si_unit} (x {float(self.factor):.10g})"


IDENTITY = Conversion(_ONE, "", "")


def _unit_expression(exponents: Mapping[str, int], names: Mapping[str, str]) -> str:
    """"N/m", "N*s/m", "kg*m^2", "1/rad" from exponents and per-quantity unit names."""

    def power(name: str, exp: int) -> str:
        return name if exp == 1 else f"{name}^{exp}"

    num = [power(names[q], e) for q, e in exponents.items() if e > 0]
    den = [power(names[q], -e) for q, e in exponents.items() if e < 0]
    text = "*".join(num) or ("1" if den else "")
    if den:
        text += "/" + ("*".join(den) if len(den) == 1 else "(" + "*".join(den) + ")")
    return text


def conversion_for(dimension: Dimension, file_units: Mapping[str, str]) -> Conversion:
    """The conversion of a parameter of ``dimension`` given the file's unit name per quantity.

    ``file_units`` maps quantity ("length", ...) to a name already validated with
    :func:`unit_factor`; quantities it lacks are SI.
    """
    exponents = {q: getattr(dimension, q) for q in SI_NAMES if getattr(dimension, q)}
    if not exponents:
        return IDENTITY
    factor = _ONE
    for q, e in exponents.items():
        name = file_units.get(q)
        if name is not None:
            factor *= unit_factor(q, name) ** e
    names = {q: file_units.get(q, SI_NAMES[q]) for q in exponents}
    return Conversion(factor, _unit_expression(exponents, names),
                      _unit_expression(exponents, SI_NAMES))
