"""Sine and cosine from the half-angle tangent, and the Magic Formula (12)/(13) with them.

Why: on a CPU with AVX-512, numpy's float64 ``sin``/``cos`` cost ≈ 13 ns a point, while
``tan`` and ``arctan`` are vectorised (≈ 1.5 ns). With h = tan(x/2),

    sin x = 2h/(1 + h²),   cos x = (1 − h²)/(1 + h²),

exact identities whose float64 error is at most a few 1e-16 absolute, for every finite x
(h stays finite: tan of a float never reaches its pole). The Magic Formula evaluates
sin/cos of C·arctan(·) a dozen times per point, so this is most of the speed of a
combined-slip evaluation. The helpers work in place on the arrays they create
themselves (never on their inputs): each temporary of a large block is memory the
allocator may have to fetch from the kernel again. Shared by MF-Tyre 5.2, MF-MCTyre 1.1
and MF-Tyre 6.x.

Which is faster depends on the CPU: numpy vectorises float64 ``tan`` and ``arctan`` only
with AVX-512 (its X86_V4 target). Without it (an AVX2 machine: tan ≈ 17 ns, sin ≈ 12 ns
a point) sin(C·arctan y) by the half angle costs arctan + tan + four array passes, where
numpy's own sine costs arctan + sin: about 40 % less. :data:`HALF_ANGLE` is chosen once,
from numpy's public dispatch report (``numpy.lib.introspect.opt_func_info``), so every
run on one machine takes the same path; both agree to a few 1e-16 (tested).
"""

from __future__ import annotations

import numpy as np


def _tan_is_vectorised() -> bool:
    """True when numpy's float64 tan runs a SIMD kernel on this CPU (not its baseline)."""
    try:
        from numpy.lib.introspect import opt_func_info
    except ImportError:  # numpy < 2.0: no report; keep the half-angle forms
        return True
    kernels = opt_func_info(func_name="^tan$", signature="float64").get("tan", {})
    current = str(next(iter(kernels.values()), {}).get("current", "baseline"))
    return not current.startswith("baseline")


HALF_ANGLE = _tan_is_vectorised()  # sin/cos from tan(x/2) (else numpy's sin and cos)


def _fits(factor, x) -> bool:
    """``factor`` does not enlarge ``x`` (a number, or of x's shape); a float is checked
    first, as np.ndim is slow for one."""
    return (isinstance(factor, float) or np.ndim(factor) == 0
            or np.shape(factor) == x.shape)


def _owned(x) -> bool:
    """True for a fresh array this module may overwrite (not a scalar, not an input)."""
    return isinstance(x, np.ndarray) and x.ndim > 0


def _sin_from(h):
    """2h/(1 + h²), in place on a fresh ``h`` (fewer temporaries: see the module docstring)."""
    if not _owned(h):
        return 2.0 * h / (1.0 + h * h)
    d = h * h
    d += 1.0
    h *= 2.0
    h /= d
    return h


def _cos_from(h):
    """(1 − h²)/(1 + h²), in place on a fresh ``h``."""
    if not _owned(h):
        h2 = h * h
        return (1.0 - h2) / (1.0 + h2)
    np.multiply(h, h, out=h)
    d = h + 1.0
    np.subtract(1.0, h, out=h)
    h /= d
    return h


def _half_tan(x, factor):
    """tan(factor·x), in place on a fresh ``x`` when ``factor`` does not enlarge it."""
    if _owned(x) and _fits(factor, x):
        x *= factor
        return np.tan(x, out=x)
    return np.tan(factor * x)


def _scaled(x, factor):
    """factor·x, in place on a fresh ``x`` when ``factor`` does not enlarge it."""
    if _owned(x) and _fits(factor, x):
        x *= factor
        return x
    return factor * x


def _sin(x):
    return np.sin(x, out=x) if _owned(x) else np.sin(x)


def _cos(x):
    return np.cos(x, out=x) if _owned(x) else np.cos(x)


def sin_half_tan(x, *, half_angle: bool | None = None) -> np.ndarray:
    """sin x as 2h/(1 + h²), h = tan(x/2) (:data:`HALF_ANGLE`; else numpy's sin)."""
    if not (HALF_ANGLE if half_angle is None else half_angle):
        return np.sin(x)
    return _sin_from(np.tan(0.5 * x))


def cos_half_tan(x, *, half_angle: bool | None = None) -> np.ndarray:
    """cos x as (1 − h²)/(1 + h²), h = tan(x/2) (:data:`HALF_ANGLE`; else numpy's cos)."""
    if not (HALF_ANGLE if half_angle is None else half_angle):
        return np.cos(x)
    return _cos_from(np.tan(0.5 * x))


def sin_c_arctan(C, y, *, half_angle: bool | None = None) -> np.ndarray:
    """sin(C·arctan y), the outer part of (12), with the half angle folded into C."""
    if not (HALF_ANGLE if half_angle is None else half_angle):
        return _sin(_scaled(np.arctan(y), C))
    return _sin_from(_half_tan(np.arctan(y), 0.5 * C))


def cos_c_arctan(C, y, *, half_angle: bool | None = None) -> np.ndarray:
    """cos(C·arctan y), the outer part of (13), with the half angle folded into C."""
    if not (HALF_ANGLE if half_angle is None else half_angle):
        return _cos(_scaled(np.arctan(y), C))
    return _cos_from(_half_tan(np.arctan(y), 0.5 * C))


def magic_argument(B, E, x) -> np.ndarray:
    """B·x − E·(B·x − arctan(B·x)) of (12)/(13), as models.magic.magic_argument (the
    formula's one statement), computed in place on its own temporaries."""
    Bx = B * x
    if not _owned(Bx) or np.shape(E) not in ((), Bx.shape):
        return Bx - E * (Bx - np.arctan(Bx))
    inner = np.arctan(Bx)
    np.subtract(Bx, inner, out=inner)
    inner *= E
    Bx -= inner
    return Bx


def magic_sine(B, C, D, E, x) -> np.ndarray:
    """(12) Y(x) = D·sin[C·arctan{B·x − E·(B·x − arctan(B·x))}], sine from tan(·/2)."""
    return D * sin_c_arctan(C, magic_argument(B, E, x))


def magic_cosine(B, C, D, E, x) -> np.ndarray:
    """(13) Y(x) = D·cos[C·arctan{B·x − E·(B·x − arctan(B·x))}], cosine from tan(·/2)."""
    return D * cos_c_arctan(C, magic_argument(B, E, x))
