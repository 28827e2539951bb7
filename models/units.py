"""Physical dimensions of parameters, as exponents of the base quantities a `.tir` [UNITS]
section can name (LENGTH, ANGLE, FORCE, MASS, TIME).

The conversion factors from a file's unit names to SI live with the `.tir` reader; this
module only says what a parameter *is*, so the schema can state it once per key.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Dimension:
    length: int = 0
    angle: int = 0
    force: int = 0
    mass: int = 0
    time: int = 0

    @property
    def is_dimensionless(self) -> bool:
        return self == DIMENSIONLESS

    def __str__(self) -> str:
        parts = [
            f"{name}^{exp}" if exp != 1 else name
            for name, exp in vars(self).items()
            if exp
        ]
        return "·".join(parts) or "1"


DIMENSIONLESS = Dimension()
LENGTH = Dimension(length=1)
ANGLE = Dimension(angle=1)
FORCE = Dimension(force=1)
MASS = Dimension(mass=1)
TIME = Dimension(time=1)
SPEED = Dimension(length=1, time=-1)
ACCELERATION = Dimension(length=1, time=-2)
STIFFNESS = Dimension(force=1, length=-1)  # N/m
DAMPING = Dimension(force=1, time=1, length=-1)  # N·s/m
INERTIA = Dimension(mass=1, length=2)  # kg·m²
FREQUENCY = Dimension(time=-1)  # 1/s
