"""The MF-Tyre 6.1/6.2 example files of ../shared/tyre-files/tir6 through models.mf6x:
read, prepare, evaluate; the 6.2 loaded radius solved at any load; relaxation lengths
(paper (17)–(19)) and contact patch (paper (9), (10)); λ edits."""

from __future__ import annotations

import numpy as np
import pytest

from models import mf6x
from models.mf6x import radius
from tests.mf6x_data import MF61_FILE, MF62_FILE, synthetic, tir6_params


@pytest.fixture(scope="module", params=[MF61_FILE, MF62_FILE], ids=["mf61", "mf62"])
def example(request):
    return mf6x.prepare(tir6_params(request.param), source=request.param.name)


def test_files_prepare_with_their_6x_values(example) -> None:
    assert example.NOMPRES == example.INFLPRES == 260000.0
    assert (example.PRESMIN, example.PRESMAX) == (200000.0, 400000.0)
    assert example.is_62 == (example.FITTYP == 62)
    mode = mf6x.parse_use_mode(124)  # both files' USE_MODE
    assert mode.steady.mode == 4 and not mode.turn_slip


def test_files_evaluate_with_sensible_signs(example) -> None:
    Fz = example.FNOMIN
    drive = mf6x.evaluate(example, Fz, 0.1, 0.0, 0.0)
    brake = mf6x.evaluate(example, Fz, -0.1, 0.0, 0.0)
    assert float(drive.Fx) > 0.5 * Fz and float(brake.Fx) < -0.5 * Fz
    left = mf6x.evaluate(example, Fz, 0.0, 0.1, 0.0)
    assert float(left.Fy) < -0.5 * Fz  # ISO: positive α gives negative F_y
    assert float(left.Mz) > 0.0        # aligning
    assert float(mf6x.evaluate(example, Fz, 0.0, 0.0, 0.0).My) < 0.0  # rolling resistance
    # more pressure, less peak friction here (PPY3 > 0 but PPY4 < 0 … as the file says)
    grid = mf6x.evaluate(example, Fz, 0.0, np.linspace(-0.5, 0.5, 201)[:, None], 0.0,
                         p=np.array([2.0e5, 2.6e5, 3.4e5]))
    assert grid.shape == (201, 3) and np.isfinite(grid.Fy).all()
    dpi = (np.array([2.0e5, 2.6e5, 3.4e5]) - 2.6e5) / 2.6e5
    mu_ratio = grid.muy[100] / grid.muy[100, 1]
    expected = (1 + example.PPY3 * dpi + example.PPY4 * dpi**2)
    assert np.allclose(mu_ratio, expected, rtol=1e-12)


@pytest.mark.parametrize("Fz", [0.0, 1e-3, 50.0, 2000.0, 6752.0, 15000.0])
@pytest.mark.parametrize("gamma", [0.0, 0.05, -0.08])
def test_62_loaded_radius_solves_its_load_equation(Fz, gamma) -> None:
    p = mf6x.prepare(tir6_params(MF62_FILE))
    r = mf6x.evaluate(p, Fz, 0.02, 0.03, gamma, 15.0, p=2.4e5)
    Rl, Romega = float(r.Rl), float(r.R_omega)
    assert np.isfinite(Rl) and 0.0 < Rl <= Romega
    load, _ = radius.load_62(p, Rl, float(r.gamma_eval), float(r.Fx), float(r.Fy),
                             float(r.omega), Romega, float(r.dpi))
    at_free = radius.load_62(p, Romega, float(r.gamma_eval), float(r.Fx), float(r.Fy),
                             float(r.omega), Romega, float(r.dpi))[0]
    if float(at_free) <= Fz:  # a root exists below R_Ω: it is found
        assert float(load) == pytest.approx(Fz, abs=radius.RL_TOLERANCE * p.FNOMIN)
    else:  # camber alone carries more than F_z: R_l = R_Ω (the least load of the model)
        assert Rl == Romega


def test_61_deflection_and_stiffness() -> None:
    p = mf6x.prepare(tir6_params(MF61_FILE))
    r = mf6x.evaluate(p, np.array([0.0, 2000.0, 6752.0]), 0.0, 0.0, 0.0, 16.0)
    assert r.rho[0] == 0.0 and np.all(np.diff(r.rho) > 0)
    assert np.allclose(r.Rl, r.R_omega - r.rho)
    assert r.Cz[0] == pytest.approx(p.VERTICAL_STIFFNESS)  # C_z of (5) at no load


@pytest.mark.parametrize("Fz", [0.0, 300.0, 4000.0, 12000.0])
@pytest.mark.parametrize("pres", [1.8e5, 2.2e5, 3.0e5])
def test_61_vertical_force_and_deflection_are_inverse(Fz, pres) -> None:
    """(A3.3): F_z(ρ(F_z)) = F_z with speed (q_V2), pressure (p_Fz1) and F_x, F_y terms; at
    p > NOMPRES the tyre is stiffer (p_Fz1 > 0): less deflection for the same load."""
    p = synthetic()
    dpi = (pres - p.NOMPRES) / p.NOMPRES
    rho = radius.deflection_61(p, Fz, 800.0, -1500.0, 60.0, dpi)
    assert float(radius.load_61(p, rho, 800.0, -1500.0, 60.0, dpi)) == pytest.approx(
        Fz, rel=1e-12, abs=1e-9)
    if Fz > 0:
        stiffer = radius.deflection_61(p, Fz, 800.0, -1500.0, 60.0, dpi + 0.1)
        faster = radius.deflection_61(p, Fz, 800.0, -1500.0, 90.0, dpi)
        assert float(stiffer) < float(rho) and float(faster) < float(rho)


def test_relaxation_lengths_from_the_structural_stiffness() -> None:
    """(17)–(19) σ_κ = |K_xκ/C_x|, σ_α = |K_yα/C_y| with their load and pressure terms."""
    p = synthetic()
    Fz, pres = 5000.0, 2.8e5
    r = mf6x.evaluate(p, Fz, 0.0, 0.0, 0.0, p=pres)
    dfz, dpi = (Fz - p.Fz0s) / p.Fz0s, (pres - p.NOMPRES) / p.NOMPRES
    Cx = p.LONGITUDINAL_STIFFNESS * (1 + p.PCFX1 * dfz + p.PCFX2 * dfz**2) * (1 + p.PCFX3 * dpi)
    Cy = p.LATERAL_STIFFNESS * (1 + p.PCFY1 * dfz + p.PCFY2 * dfz**2) * (1 + p.PCFY3 * dpi)
    assert float(r.sigma_kappa) == pytest.approx(abs(float(r.Kx)) / Cx, rel=1e-13)
    assert float(r.sigma_alpha) == pytest.approx(abs(float(r.Ky)) / Cy, rel=1e-13)
    sk, sa = mf6x.relaxation_lengths(p, Fz, 0.0, pres)
    assert (float(sk), float(sa)) == (float(r.sigma_kappa), float(r.sigma_alpha))
    none = mf6x.prepare({**p.as_dict(), "LONGITUDINAL_STIFFNESS": 0.0})
    assert float(mf6x.evaluate(none, Fz, 0.0, 0.0, 0.0).sigma_kappa) == 0.0


def test_contact_patch() -> None:
    """(9) a = R0·(q_ra2·F_z/(C_z·R0) + q_ra1·√(F_z/(C_z·R0))), (10) b likewise with ∛."""
    p = synthetic()
    r = mf6x.evaluate(p, 3000.0, 0.0, 0.0, 0.0, p=2.6e5)
    Cz = p.VERTICAL_STIFFNESS * (1 + p.PFZ1 * (2.6e5 - p.NOMPRES) / p.NOMPRES)
    x = 3000.0 / (Cz * p.R0)
    assert float(r.a) == pytest.approx(p.R0 * (p.Q_RA2 * x + p.Q_RA1 * np.sqrt(x)))
    assert float(r.b) == pytest.approx(p.WIDTH * (p.Q_RB2 * x + p.Q_RB1 * np.cbrt(x)))


def test_prepare_edit_equals_prepare() -> None:
    p = synthetic()
    edited = mf6x.prepare_edit(p, {"LMUY": 0.8, "PPY3": 0.2, "LKYC": 1.3})
    built = synthetic(LMUY=0.8, PPY3=0.2, LKYC=1.3)
    a = mf6x.evaluate(edited, 4000.0, 0.05, 0.05, 0.03, p=2.5e5)
    b = mf6x.evaluate(built, 4000.0, 0.05, 0.05, 0.03, p=2.5e5)
    for name in ("Fx", "Fy", "Mx", "My", "Mz"):
        assert float(a[name]) == float(b[name])
    assert mf6x.prepare_edit(p, {"NOMPRES": 2.5e5}) is None  # needs the full build


def test_missing_pressure_is_refused_with_the_key() -> None:
    from models.errors import TyreFileError

    params = synthetic().as_dict()
    params.pop("NOMPRES"), params.pop("INFLPRES")
    params = {k: v for k, v in params.items() if np.isfinite(v)}
    with pytest.raises(TyreFileError, match="NOMPRES"):
        mf6x.prepare(params)


@pytest.mark.parametrize("path", [MF61_FILE, MF62_FILE], ids=["mf61", "mf62"])
def test_tir6_files_round_trip_byte_for_byte(path) -> None:
    from models.tir import read_tir

    tir6_params(path)  # skips with the reason when ../shared is absent
    assert read_tir(path).to_bytes() == path.read_bytes()


@pytest.mark.parametrize("path", [MF61_FILE, MF62_FILE], ids=["mf61", "mf62"])
def test_every_key_of_the_tir6_files_is_in_the_schema_for_6x(path) -> None:
    from models import schema
    from models.tir import read_tir

    tir6_params(path)
    doc = read_tir(path)
    unknown = [f"{e.section}.{e.key}" for e in doc if schema.find(e.key, e.section) is None]
    assert unknown == []
