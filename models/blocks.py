"""Steady-state evaluation over broadcast inputs, in cache-sized blocks: one driver for
MF-Tyre 5.2 (models.mf52) and MF-MCTyre 1.1 (models.mfmc).

Each model supplies its one vectorised pass, a :data:`Pass`:
``one_pass(p, Fz, kappa, alpha, gamma, Vx, mode, limits, *, full, outputs=None) ->
(outputs, intermediates, clipped)``, where ``full=False`` skips what only the
intermediates need and ``outputs`` (a frozenset of output names, with ``full=False``)
computes only what those outputs need and returns only them.
:func:`evaluate_points` broadcasts the inputs and

- up to :data:`BLOCK` points (every GUI curve): one full pass, everything at once;
- more: the pass over slices of BLOCK points written into full output arrays, so the
  formulas' temporaries stay in cache and in the allocator's pool instead of each being
  a fresh, page-faulted block of memory (which costs more than the arithmetic on it).
  It is a loop over blocks, never over points. The intermediates are then computed when
  first asked for (a second pass over a private copy of the inputs, so a caller reusing
  its arrays cannot change them), so 10⁶ points do not allocate sixty arrays nobody reads.

Both passes also end alike: :func:`pass_outputs` (low-load scale, F_z, mirroring, the
Table 18 mask) and :func:`add_evaluation_point` (the point the formulas saw, mirroring).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from models.limits import LimitedInputs, broadcast_clipped
from models.result import Clipped, MFResult
from models.use_mode import UseMode, mask_outputs, mirror_outputs, parse_use_mode

BLOCK = 65536  # points per block for large inputs

Arrays = dict[str, np.ndarray]
Pass = Callable[..., tuple[Arrays, Arrays, Clipped]]


def as_float(x) -> np.ndarray:
    return np.asarray(x, dtype=np.float64)  # no copy of a float64 array


def evaluate_points(
    one_pass: Pass,
    p: Any,
    Fz,
    kappa,
    alpha,
    gamma,
    Vx,
    *,
    use_mode: int,
    limits: bool,
    model: str,
    names: Callable[[UseMode], list[str]],
    outputs: frozenset[str] | None = None,
) -> MFResult:
    """``one_pass`` at every broadcast point of the inputs, as one :class:`MFResult`.

    ``names(mode)`` lists the intermediates a full pass gives (for a large input whose
    intermediates are computed on first access). ``outputs`` (checked by
    :func:`models.result.asked_outputs`): only those, and no intermediates.
    """
    # Written out, not looped: this runs once per GUI curve, where microseconds count.
    inputs = [as_float(Fz), as_float(kappa), as_float(alpha), as_float(gamma), as_float(Vx)]
    shape = np.broadcast_shapes(inputs[0].shape, inputs[1].shape, inputs[2].shape,
                                inputs[3].shape, inputs[4].shape)
    mode = parse_use_mode(use_mode)
    common: dict[str, Any] = {"shape": shape, "use_mode": mode.value, "model": model}
    if outputs is not None:
        if math.prod(shape) <= BLOCK:
            values, _, clipped = one_pass(p, *inputs, mode, limits, full=False,
                                          outputs=outputs)
            clipped = broadcast_clipped(clipped, shape)
        else:
            flat = [np.broadcast_to(x, shape).reshape(-1) for x in inputs]
            values, _, clipped = in_blocks(one_pass, p, flat, shape, mode, limits,
                                           full=False, outputs=outputs)
        return MFResult(values, {}, clipped=clipped, asked=outputs, **common)
    if math.prod(shape) <= BLOCK:
        outputs, intermediates, clipped = one_pass(p, *inputs, mode, limits, full=True)
        return MFResult(outputs, intermediates, clipped=broadcast_clipped(clipped, shape),
                        **common)  # fmt: skip
    flat = [np.array(np.broadcast_to(x, shape).reshape(-1)) for x in inputs]  # private copy
    outputs, _, clipped = in_blocks(one_pass, p, flat, shape, mode, limits, full=False)

    def compute_rest() -> Arrays:
        return in_blocks(one_pass, p, flat, shape, mode, limits, full=True)[1]

    return MFResult(outputs, {}, clipped=clipped, names=names(mode),
                    compute_rest=compute_rest, **common)  # fmt: skip


def in_blocks(
    one_pass: Pass,
    p: Any,
    flat: list[np.ndarray],
    shape: tuple[int, ...],
    mode: Any,  # the model's own parsed USE_MODE, passed through to ``one_pass``
    limits: bool,
    *,
    full: bool,
    outputs: frozenset[str] | None = None,
) -> tuple[Arrays, Arrays, Clipped]:
    """``one_pass`` block by block over the flattened inputs, assembled into full arrays.

    A 0-d input (the same number at every point) goes to every block as it is.
    ``outputs`` is passed on to ``one_pass`` only when given (a pass without that path
    is called as before)."""
    size = math.prod(shape)
    asked: dict[str, Any] = {} if outputs is None else {"outputs": outputs}
    results: list[Arrays] = [{}, {}, {}]
    clipped: Clipped | None = None
    for start in range(0, size, BLOCK):
        block = slice(start, min(start + BLOCK, size))
        outputs, intermediates, clipped = one_pass(  # a 0-d input is one number for all
            p, *(x[block] if x.ndim else x for x in flat), mode, limits, full=full, **asked
        )
        for target, part in zip(results, (outputs, intermediates, clipped.as_dict()),
                                strict=True):  # fmt: skip
            for name, value in part.items():
                if start == 0:
                    # Every input is a full block or one number here, so a 0-d value
                    # depends on the parameters and those numbers: the same in every block.
                    if np.ndim(value) == 0:
                        target[name] = value
                        continue
                    target[name] = np.empty(size, dtype=np.result_type(value))
                if np.ndim(target[name]) == 1:
                    target[name][block] = value
    outputs, intermediates, flags = (
        {k: (v.reshape(shape) if np.ndim(v) else v) for k, v in part.items()}
        for part in results
    )
    assert clipped is not None  # size > 0: at least one block
    return outputs, intermediates, clipped.with_flags(flags)


def pass_outputs(
    mode: UseMode, lim: LimitedInputs, Fz: np.ndarray, *,
    asked: frozenset[str] | None = None, **forces: np.ndarray
) -> Arrays:
    """The outputs of one pass from F_x, F_y, M_x, M_y, M_z at the evaluation point
    (with ``asked``: of those it was asked for, which are all it gets).

    They carry the low-load scale F_z/FZMIN and the lift-off zero (models.limits); F_z is
    the input load (0 when lifted off); then the mirroring and the Table 18 mask.
    Reading: the intermediates are not scaled; at low load they stay those of the
    evaluation point F_z = FZMIN (:func:`add_evaluation_point`).
    """
    outputs = forces
    if not (np.ndim(lim.scale) == 0 and lim.scale == 1.0):  # below FZMIN, lift-off
        outputs = {name: value * lim.scale for name, value in outputs.items()}
    if asked is None or "Fz" in asked:
        outputs["Fz"] = np.maximum(Fz, 0.0)
    mirror_outputs(mode, outputs)
    mask_outputs(mode, outputs)
    return outputs


def add_evaluation_point(mode: UseMode, lim: LimitedInputs, intermediates: Arrays) -> None:
    """The point the formulas were evaluated at (clipped; mirrored inputs for a negative
    USE_MODE) joins the intermediates, whose lateral forces and moments are mirrored."""
    intermediates["Fz_eval"] = lim.Fz
    intermediates["kappa_eval"] = lim.kappa
    intermediates["alpha_eval"] = lim.alpha
    intermediates["gamma_eval"] = lim.gamma
    mirror_outputs(mode, intermediates)
