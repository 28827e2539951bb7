"""Exact integration of the first-order relaxation equations (86)–(87), (187)–(188).

Both read dx/dt = −a(t)·x + f(t) with a = |V_x|/σ ≥ 0: for u, f = −V_sx; for v, f = V_sy.
Over a step of length h the rate a is held at its interval mean and f is taken linear
between its value after the left node (f0) and before the right node (f1). The solution
of that is exact ("ramp-invariant", first-order hold):

    x1 = φ·x0 + f1·c0 − (f1 − f0)·q,  φ = e^(−z), z = a·h,
    c0 = (1 − φ)/a,  q = (1 − φ·(1 + z))/(a²·h),

so it is stable for any step (σ → 0, V_x large), exact for steps and ramps in the inputs,
reduces to the trapezoidal rule at standstill (a = 0) and is second-order accurate for
smooth inputs. The recurrence x_{n+1} = φ_n·x_n + β_n is solved for the whole grid at once
by a cumulative sum of exponentially weighted terms, in blocks that keep the exponents
finite; there is no Python loop over time steps.
"""

from __future__ import annotations

import numpy as np

Array = np.ndarray

# A step with z > Z_CAP forgets its start value completely (e^-50 ≈ 2e-22); capping z
# there changes nothing but keeps the block exponents bounded.
Z_CAP = 50.0
# Largest exponent growth inside one block of the cumulative sum (e^600 < 1.8e308).
BLOCK = 500.0


def _c0_over_h(z: Array) -> Array:
    """c0/h = (1 − e^(−z))/z, → 1 as z → 0."""
    small = z < 1e-8
    zs = np.where(small, 1.0, z)
    return np.where(small, 1.0 - 0.5 * z, -np.expm1(-zs) / zs)


def _q_over_h(z: Array) -> Array:
    """q/h = (1 − e^(−z)·(1 + z))/z², → 1/2 − z/3 + z²/8 − z³/30 as z → 0."""
    small = z < 1e-3
    zs = np.where(small, 1.0, z)
    exact = (-np.expm1(-zs) - zs * np.exp(-zs)) / (zs * zs)
    series = 0.5 - z / 3.0 + z * z / 8.0 - z**3 / 30.0
    return np.where(small, series, exact)


def step_coefficients(a: Array, h: Array, f0: Array, f1: Array) -> tuple[Array, Array]:
    """(z, β) of x_{n+1} = e^(−z)·x_n + β for each interval (a ≥ 0, h > 0)."""
    z = a * h
    beta = h * (f1 * _c0_over_h(z) - (f1 - f0) * _q_over_h(z))
    return z, beta


def solve_recurrence(x0: Array | float, z: Array, beta: Array) -> Array:
    """x_0 = x0, x_{n+1} = e^(−z_n)·x_n + β_n along axis 0; returns all N + 1 nodes.

    Inside a block starting at node s, with L_n = Σ_{s≤k<n} z_k,
        x_n = e^(−L_n)·(x_s + Σ_{s≤k<n} β_k·e^(L_{k+1})),
    one cumulative sum. Blocks end before L would outgrow BLOCK in any column.
    """
    z = np.minimum(np.asarray(z, dtype=float), Z_CAP)
    beta = np.asarray(beta, dtype=float)
    z, beta = np.broadcast_arrays(z, beta)
    steps = z.shape[0]
    x = np.empty((steps + 1, *z.shape[1:]))
    x[0] = x0
    if steps == 0:
        return x
    worst = z if z.ndim == 1 else z.reshape(steps, -1).max(axis=1)
    bound = np.concatenate(([0.0], np.cumsum(worst)))  # ≥ every column's L from node 0
    s = 0
    while s < steps:
        # the last node e with bound[e] − bound[s] ≤ BLOCK, and at least one step
        e = max(int(np.searchsorted(bound, bound[s] + BLOCK, side="right")) - 1, s + 1)
        e = min(e, steps)
        L = np.cumsum(z[s:e], axis=0)  # L_{s+1} … L_e
        S = np.cumsum(beta[s:e] * np.exp(L), axis=0)
        x[s + 1 : e + 1] = np.exp(-L) * (x[s] + S)
        s = e
    return x
