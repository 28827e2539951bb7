"""The `Tyre` API of ARCHITECTURE.md: loading, parameters, immutability, editing that the
writer shares, model dispatch, and the shape of results."""

from __future__ import annotations

import dataclasses
import sys
import types

import numpy as np
import pytest

import models
from models import MFResult, Tyre, load_tyre
from models.errors import TyreFileError
from models.schema import ModelKind
from tests.conftest import MANUAL_TYRE


@pytest.fixture(scope="module")
def tyre() -> Tyre:
    return load_tyre(MANUAL_TYRE)


def test_load_from_path_and_bytes(tyre) -> None:
    assert isinstance(tyre, Tyre)
    assert tyre.model == ModelKind.SWIFT10  # PROPERTY_FILE_FORMAT = 'SWIFT-TYRE'
    assert tyre.use_mode == 24
    assert tyre.document.name == MANUAL_TYRE.name
    same = load_tyre(MANUAL_TYRE.read_bytes(), name="copy.tir")
    assert same.document.name == "copy.tir"
    assert dict(same.params) == dict(tyre.params)
    assert models.load_tyre is load_tyre


def test_params_are_si_with_defaults_and_read_only(tyre) -> None:
    p = tyre.params
    assert p["UNLOADED_RADIUS"] == 0.3135 and p["FNOMIN"] == 4000.0 and p["LONGVL"] == 16.667
    assert all(isinstance(v, float) for v in p.values())
    with pytest.raises(TypeError):
        p["LMUY"] = 2.0  # type: ignore[index]
    with pytest.raises(AttributeError):
        tyre.model = ModelKind.MF52  # type: ignore[misc]
    # A file lacking keys gets the schema's defaults, and says so.
    text = MANUAL_TYRE.read_text(encoding="utf-8").replace("PDX3          = 0\n", "")
    text = text.replace("LGAX                      = 1\n", "")
    lean = load_tyre(text.encode(), name="lean.tir")
    assert lean.params["PDX3"] == 0.0 and lean.params["LGAX"] == 1.0
    assert any("LGAX" in w for w in lean.warnings) and any("PDX3" in w for w in lean.warnings)
    assert all(isinstance(w, str) for w in lean.warnings)


def test_unedited_tyre_writes_the_file_back_byte_for_byte(tyre) -> None:
    assert tyre.to_tir() == MANUAL_TYRE.read_bytes()
    assert tyre.edits == {}
    assert tyre.with_params() is tyre


@pytest.mark.parametrize(
    "edits",
    [{"LMUY": 0.8}, {"lmux": 1.0 / 3.0}, {"PKY1": -14.946000000000002, "QSY1": 1e-17},
     {"FNOMIN": 4321.123456789}, {"PDX3": 0.1 + 0.2}],
)
def test_with_params_round_trips_through_the_file_exactly(tyre, edits) -> None:
    edited = tyre.with_params(**edits)
    again = load_tyre(edited.to_tir(), name="edited.tir")
    for key, value in edits.items():
        assert edited.params[key.upper()] == value
        assert again.params[key.upper()] == value  # exactly: what is tuned is exported
    assert dict(again.params) == dict(edited.params)
    # The original is untouched and the edits say what changed.
    assert dict(tyre.params) == dict(load_tyre(MANUAL_TYRE).params)
    assert set(edited.edits) == {k.upper() for k in edits}
    for key, value in edits.items():
        assert edited.edits[key.upper()] == (tyre.params[key.upper()], value)


def test_edits_accumulate_and_can_be_undone(tyre) -> None:
    a = tyre.with_params(LMUY=0.8).with_params(LKY=1.2)
    assert a.edits == {"LMUY": (1.0, 0.8), "LKY": (1.0, 1.2)}
    back = a.with_params(LMUY=1.0, LKY=1.0)
    assert back.edits == {}
    assert load_tyre(back.to_tir()).params["LMUY"] == 1.0


def test_an_edit_changes_the_evaluation(tyre) -> None:
    base = float(tyre.evaluate(4000, 0, 0.3, 0).Fy)
    scaled = float(tyre.with_params(LMUY=0.8).evaluate(4000, 0, 0.3, 0).Fy)
    assert scaled == pytest.approx(0.8 * base, rel=0.02) and scaled != base
    # A key absent from the file is added to its section by the writer.
    text = MANUAL_TYRE.read_text(encoding="utf-8").replace("PDX3          = 0\n", "")
    lean = load_tyre(text.encode(), name="lean.tir").with_params(PDX3=2.0)
    assert load_tyre(lean.to_tir()).params["PDX3"] == 2.0
    assert float(lean.evaluate(4000, 0.1, 0, 0.1).mux) < float(tyre.evaluate(4000, 0.1, 0, 0.1).mux)


@pytest.mark.parametrize(
    ("edits", "message"),
    [({"NOT_A_KEY": 1.0}, "unknown parameter"), ({"LMUY": "high"}, "not a number"),
     ({"LMUY": float("nan")}, "not finite"), ({"FNOMIN": -5.0}, "must be positive"),
     ({"USE_MODE": 7}, "not in 0–4")],
)
def test_bad_edits_raise_tyre_file_error(tyre, edits, message) -> None:
    with pytest.raises(TyreFileError) as err:
        tyre.with_params(**edits)
    assert message in str(err.value)
    assert str(err.value).startswith(MANUAL_TYRE.name)


def test_evaluate_broadcasts_and_returns_an_mfresult(tyre) -> None:
    scalar = tyre.evaluate(4000.0, 0.1, 0.05, 0.0)
    assert isinstance(scalar, MFResult) and scalar.shape == ()
    assert scalar.Fx.shape == () and scalar["Kx"].shape == ()
    grid = tyre.evaluate(np.array([[2000.0], [4000.0], [6000.0]]), np.linspace(-0.2, 0.2, 5),
                         0.05, 0.0)
    assert grid.shape == (3, 5)
    for name in (*("Fx", "Fy", "Fz", "Mx", "My", "Mz"), *grid.names()):
        assert grid[name].shape == (3, 5), name
    # load-only quantities: constant along a row, different between rows
    assert np.all(grid.Kx == grid.Kx[:, :1]) and len(set(grid.Kx[:, 0])) == 3
    assert set(grid.as_dict()) == set(grid)
    for name in ("Bx", "Cx", "Dx", "Ex", "SHx", "SVx", "Kx", "By", "Cy", "Dy", "Ey", "SHy",
                 "SVy", "Ky", "Bt", "Ct", "Dt", "Et", "SHt", "t", "Br", "Dr", "Mzr", "Gxa",
                 "Gyk", "SVyk", "s", "alpha_t_eq", "mux", "muy", "Re", "sigma_kappa",
                 "sigma_alpha", "Fx0", "Fy0", "Mz0"):
        assert name in grid.names(), name
    with pytest.raises(KeyError):
        grid["nothing"]
    with pytest.raises(AttributeError):
        grid.Fx = 0  # type: ignore[misc]
    assert grid.clipped.kappa.shape == (3, 5)


def test_use_mode_argument_is_checked(tyre) -> None:
    for bad in (2.5, 7, 35):
        with pytest.raises(ValueError):
            tyre.evaluate(4000, 0, 0, 0, use_mode=bad)
    assert tyre.evaluate(4000, 0, 0, 0, use_mode=-12).use_mode == -2


def test_vx_defaults_to_longvl(tyre) -> None:
    t = tyre.with_params(QSY3=0.01, QSY4=0.001)
    assert float(t.evaluate(4000, 0, 0, 0).My) == float(t.evaluate(4000, 0, 0, 0, Vx=16.667).My)
    assert float(t.evaluate(4000, 0, 0, 0).My) != float(t.evaluate(4000, 0, 0, 0, Vx=30.0).My)


def test_parameters_are_prepared_once(tyre) -> None:
    _backend, prepared = tyre._prepare()
    tyre.evaluate(4000, 0, 0, 0)
    assert tyre._prepare()[1] is prepared


def test_model_override_and_errors(tyre) -> None:
    as_mf52 = load_tyre(MANUAL_TYRE, model="MF-Tyre 5.2")
    assert as_mf52.model == ModelKind.MF52
    assert any("evaluated as MF-Tyre 5.2" in w for w in as_mf52.warnings)
    a, b = as_mf52.evaluate(4000, 0.1, 0.1, 0.01), tyre.evaluate(4000, 0.1, 0.1, 0.01)
    assert float(a.Mz) == float(b.Mz)  # SWIFT's steady state is MF-Tyre 5.2
    with pytest.raises(TyreFileError, match="unknown model"):
        load_tyre(MANUAL_TYRE, model="MF-Tyre 9")


def test_mf6x_files_evaluate_as_their_own_model_and_as_asked(shared_tir_dir) -> None:
    path = shared_tir_dir / "dannyhsu_mf61_template_ws_after_sections.tir"
    if not path.exists():
        pytest.skip(f"{path.name} is not in the shared files")
    detected = load_tyre(path)
    assert detected.model == "MF-Tyre 6.1" and detected.spec.takes_pressure
    assert np.isfinite(float(detected.evaluate(4000, 0.1, 0.1, 0).Fx))
    as_52 = load_tyre(path, model="mf52")
    asked = load_tyre(path, model="mf6x")  # the 5.2 equations, as --model mf6x always did
    assert asked.model == "MF-Tyre 6.x as 5.2"
    assert any("MF-Tyre 5.2 equations as asked" in w for w in asked.warnings)
    a, b = asked.evaluate(4000, 0.1, 0.1, 0), as_52.evaluate(4000, 0.1, 0.1, 0)
    assert float(a.Fx) == float(b.Fx) and float(a.Mz) == float(b.Mz)


def test_mc11_is_dispatched_to_models_mfmc(monkeypatch, tyre) -> None:
    """MF-MCTyre 1.1 goes to models.mfmc: prepare once, evaluate with the same arguments."""
    calls: list[tuple] = []
    fake = types.ModuleType("models.mfmc")
    fake.prepare = lambda params, source: ("prepared", source, params["FNOMIN"])  # type: ignore[attr-defined]

    def evaluate(prepared, Fz, kappa, alpha, gamma, Vx, *, use_mode, limits):
        calls.append((prepared, Fz, kappa, alpha, gamma, Vx, use_mode, limits))
        return "result"

    fake.evaluate = evaluate  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "models.mfmc", fake)
    # The model's conditions (models.param_checks.mc11_conditions) read a real prepared
    # set; the fake's tuple has none to read.
    from models import param_checks, registry

    monkeypatch.setitem(registry._SPECS, registry.MC11.kind, dataclasses.replace(
        registry.MC11, check_parameters=param_checks.no_conditions))
    mc = load_tyre(MANUAL_TYRE, model=ModelKind.MC11)
    calls.clear()  # the load's own check of the outputs (models.param_checks) evaluated once
    assert mc.evaluate(3000.0, 0.1, 0.2, 0.03, use_mode=-13, limits=False) == "result"
    assert mc.evaluate(3000.0, 0.1, 0.2, 0.03) == "result"
    assert calls[0] == (("prepared", MANUAL_TYRE.name, 4000.0), 3000.0, 0.1, 0.2, 0.03, None,
                        -3, False)
    assert calls[1][6] == 4  # the file's 24, reduced
    assert calls[1][0] is calls[0][0] or calls[1][0] == calls[0][0]


def test_repr_and_mirrored_flag(tyre) -> None:
    assert "SWIFT-Tyre 1.0" in repr(tyre) and not tyre.mirrored
    assert tyre.with_params(USE_MODE=-12).mirrored


def test_large_inputs_give_the_same_numbers_as_small_ones(tyre) -> None:
    """Above BLOCK points the pass runs in blocks and the intermediates come on first
    access; the numbers are those of separate small evaluations, bit for bit."""
    from models.mf52.evaluate import BLOCK

    rng = np.random.default_rng(5)
    n = BLOCK + 1000
    Fz, kappa = rng.uniform(-500, 10000, n), rng.uniform(-2, 2, n)
    alpha, gamma = rng.uniform(-1, 1, n), rng.uniform(-0.3, 0.3, n)
    big = tyre.evaluate(Fz, kappa, alpha, gamma)
    Fz_copy = Fz.copy()
    Fz[:] = 1.0  # the caller reuses its array: the lazy intermediates must not see it
    halves = [tyre.evaluate(Fz_copy[s], kappa[s], alpha[s], gamma[s])
              for s in (np.s_[: n // 2], np.s_[n // 2 :])]
    assert big.names() == halves[0].names()
    for name in big:
        np.testing.assert_array_equal(big[name], np.concatenate([h[name] for h in halves]),
                                      err_msg=name)
    for flag in big.clipped.FIELDS:
        np.testing.assert_array_equal(getattr(big.clipped, flag),
                                      np.concatenate([getattr(h.clipped, flag) for h in halves]))


MC_PRESET = MANUAL_TYRE.parent / "mfmc_120_70R17_front.tir"


def test_mc11_parameter_checks_show_in_warnings_on_load_and_after_with_params() -> None:
    """models.mfmc.check_parameters runs at construction: C_y + C_γ < 2 (129)."""
    bike = load_tyre(MC_PRESET)
    assert bike.model == ModelKind.MC11
    assert not [w for w in bike.warnings if "(129)" in w]  # 0.95·1 + 0.7·1 = 1.65 < 2
    # PCY1·LCY + PCY2·LCC = 0.95 + 1.05 = 2.0: not below 2.
    edited = bike.with_params(PCY2=1.05)
    found = [w for w in edited.warnings if "(129)" in w]
    assert len(found) == 1 and found[0].startswith(f"{MC_PRESET.name}: PCY1, PCY2:")
    assert not [w for w in edited.with_params(PCY2=0.7).warnings if "(129)" in w]
    # The same through the text of a file: PCY1 = 1.4, 1.4 + 0.7 = 2.1.
    text = MC_PRESET.read_bytes().replace(b"PCY1                     = 0.95",
                                          b"PCY1                     = 1.4")
    assert text != MC_PRESET.read_bytes()
    from_text = load_tyre(text, name="bike.tir")
    assert [w for w in from_text.warnings if w.startswith("bike.tir: PCY1, PCY2:")
            and "2.1" in w and "(129)" in w]
    # LCC scales C_γ (138): 0.95 + 0.7·1.6 = 2.07.
    assert [w for w in bike.with_params(LCC=1.6).warnings if "(129)" in w]


@pytest.mark.parametrize("path", [MANUAL_TYRE, MC_PRESET], ids=["mf52", "mc11"])
@pytest.mark.parametrize("value", [0.0, -0.5])
def test_lfzo_not_positive_is_an_error_naming_the_key(path, value) -> None:
    """λFz0 ≤ 0 has no nominal load F'_z0 (15)/(114): an error, not inf from exp(p_Kx3·df_z)."""
    tyre = load_tyre(path)
    with pytest.raises(TyreFileError) as caught:
        tyre.with_params(LFZO=value)
    err = caught.value
    assert err.key == "LFZO" and err.file == path.name and err.line is not None
    assert "nominal load must be positive" in str(err) and "LFZO" in str(err)
    # In the text of a file: the error names the file and the line of LFZO.
    lines = path.read_bytes().split(b"\n")
    (index,) = [i for i, line in enumerate(lines) if line.startswith(b"LFZO ")]
    lines[index] = b"LFZO = " + str(value).encode()
    with pytest.raises(TyreFileError) as caught:
        load_tyre(b"\n".join(lines), name="bad.tir")
    assert str(caught.value).startswith(f"bad.tir:{index + 1}: ")
    assert caught.value.key == "LFZO"
    # A small positive λFz0 is still a tyre with finite forces.
    r = tyre.with_params(LFZO=0.2).evaluate(3000.0, 0.1, 0.05, 0.02)
    assert all(np.isfinite(r[name]).all() for name in ("Fx", "Fy", "Mz", "My", "Mx"))


@pytest.mark.parametrize("path", [MANUAL_TYRE, MC_PRESET], ids=["mf52", "mc11"])
def test_mirrored_result_satisfies_76_in_its_own_intermediates(path) -> None:
    """USE_MODE −4: M_z = −t·F'_y + M_zr + s·F_x ((76), (178)) with the result's own
    t, F'_y, M_zr, s; F_y = F_y0·G_yκ + S_Vyκ (65)/(167); S_Vyκ = D_Vyκ·sin(r_Vy5·arctan(
    r_Vy6·κ))·λ (73)/(175); and each mirrored intermediate is the unmirrored one negated."""
    tyre = load_tyre(path)
    left = tyre.with_params(USE_MODE=-4)
    Fz = 0.8 * tyre.params["FNOMIN"]
    kappa = np.array([-0.08, -0.02, 0.0, 0.03, 0.1])[:, None]
    alpha = np.linspace(-0.15, 0.15, 7)
    gamma = 0.04 if tyre.model != ModelKind.MC11 else 0.3
    r = left.evaluate(Fz, kappa, alpha, gamma)
    assert r.use_mode == -4 and not r.clipped.any.any()
    np.testing.assert_allclose(r.Mz, -r["t"] * r["Fy_prime"] + r["Mzr"] + r["s"] * r.Fx,
                               rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(r.Fy, r.Fy0 * r.Gyk + r.SVyk, rtol=1e-12, atol=1e-9)
    lam = tyre.params["LKYKA" if tyre.model == ModelKind.MC11 else "LVYKA"]
    p = tyre.params
    np.testing.assert_allclose(
        r.SVyk, r.DVyk * np.sin(p["RVY5"] * np.arctan(p["RVY6"] * kappa)) * lam,
        rtol=1e-12, atol=1e-9)
    right = tyre.evaluate(Fz, kappa, -alpha, -gamma, use_mode=4)
    for name in ("Fy", "Mz", "Fy0", "SVyk", "DVyk", "Fy_prime", "Mzr", "s"):
        np.testing.assert_array_equal(r[name], -right[name], err_msg=name)
    for name in ("t", "Ky", "Gyk", "By"):  # shape quantities stay those at (−α, −γ)
        np.testing.assert_array_equal(r[name], right[name], err_msg=name)
    if tyre.model == ModelKind.MC11:  # (143): M_z0 = −t_0·F_y0,γ=0 + M_zr0
        np.testing.assert_allclose(r["Mz0"], -r["t0"] * r["Fy0_gamma0"] + r["Mzr0"],
                                   rtol=1e-12, atol=1e-9)


PRESET_TYRES = sorted(MANUAL_TYRE.parent.glob("*.tir"))
_POINTS = (np.array([800.0, 3000.0, 5200.0]), np.array([-0.1, 0.02, 0.3]),
           np.array([0.05, -0.2, 0.01]), np.array([0.0, 0.03, -0.05]),
           np.array([5.0, 20.0, 35.0]))


@pytest.mark.parametrize("path", PRESET_TYRES, ids=lambda p: p.stem)
def test_an_edit_of_values_equals_the_tyre_built_from_scratch(path, monkeypatch) -> None:
    """with_params keeps defaults and file notes of the tyre it edits (when only values
    changed): the result must equal a Tyre made from the edited document alone."""
    import models.mf52
    import models.mfmc

    full_builds: list[str] = []
    for module in (models.mf52, models.mfmc):
        def counting(params, *, source="<parameters>", _prepare=module.prepare):
            full_builds.append(source)
            return _prepare(params, source=source)

        monkeypatch.setattr(module, "prepare", counting)
    rng = np.random.default_rng(7)
    tyre = load_tyre(path)
    numeric = sorted(k for k in tyre.document.numeric_params()
                     if k not in ("FNOMIN", "UNLOADED_RADIUS", "LFZO", "USE_MODE"))
    edited = tyre
    for _ in range(20):  # a chain of edits, each from the previous tyre
        keys = rng.choice(numeric, size=3, replace=False)
        edits = {k: float(edited.params[k] * rng.uniform(0.5, 1.5) + rng.normal(0, 1e-3))
                 for k in keys}
        builds_before = len(full_builds)
        edited = edited.with_params(**edits)
        rebuilt = len(full_builds) > builds_before
        fresh = Tyre(edited.document, edited.model, asked=False,
                     notes=tyre._notes, loaded=tyre.params)
        assert dict(edited.params) == dict(fresh.params)
        assert list(edited.params) == list(fresh.params)
        assert edited.warnings == fresh.warnings
        assert edited.edits == fresh.edits
        assert edited._file_notes is tyre._file_notes  # the fast path was the one tested
        for key, value in edits.items():
            assert edited.params[key] == value
        # The prepared coefficients were edited in place of a rebuild where they could
        # be (not for validity-range keys): the model gives exactly the fresh tyre's.
        rebuild = {"KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX", "FZMIN",
                   "FZMAX", "LONGVL"}
        assert rebuilt == bool(rebuild & set(keys)), keys
        a = edited.evaluate(*_POINTS)
        b = fresh.evaluate(*_POINTS)
        for name in ("Fx", "Fy", "Mz", "Mx", "My", "Kx", "Ky", "Bt", "Dr", "Re",
                     "sigma_alpha"):
            np.testing.assert_array_equal(a[name], b[name], err_msg=name)
    # A new key (not in the file) changes which keys take defaults: built from scratch.
    lean = load_tyre(MANUAL_TYRE.read_text(encoding="utf-8")
                     .replace("LGAX                      = 1\n", "").encode(), name="lean.tir")
    assert any("LGAX" in w for w in lean.warnings)
    added = lean.with_params(LGAX=0.5)
    assert added.params["LGAX"] == 0.5 and not any("LGAX" in w for w in added.warnings)
