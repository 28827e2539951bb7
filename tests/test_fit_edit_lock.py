"""Edits made while a fit runs never become part of the fit's undo step: they are refused
(explorer.session.EditsLockedError, said in the tab) until the fit ends."""

from __future__ import annotations

import threading

import pytest

from explorer.panels.fit import fit_as_one_step
from explorer.session import EditsLockedError, Session
from models import load_tyre
from models.measured.synthetic import synthetic_measurement
from tests.conftest import PRESETS


class _Clock:
    now = 1000.0

    def __call__(self) -> float:
        return self.now


def test_edits_from_another_thread_are_refused_while_a_fit_runs():
    car = load_tyre(PRESETS / "tyres" / "mf52_205_60R15_car.tir")
    data = synthetic_measurement(car.with_params(LMUY=0.9, LKY=1.1), noise=0.0, drift=0.0)
    session = Session(car)
    session.clock = _Clock()
    session.edit("LCX", 1.05)  # before the fit: its own step
    in_fit, tried = threading.Event(), threading.Event()
    refused: list[str] = []
    locked_during: list[str] = []

    def progress(_p) -> None:  # in the fit's thread
        if not in_fit.is_set():
            in_fit.set()
            assert tried.wait(60.0)

    result: dict = {}

    def run() -> None:
        result["fit"] = fit_as_one_step(session, data, mode="pure-fy", keys=["LMUY", "LKY"],
                                        progress=progress, progress_interval=0.0)

    thread = threading.Thread(target=run)
    thread.start()
    try:
        assert in_fit.wait(60.0)
        locked_during.append(session.edits_locked)
        for attempt in (lambda: session.edit("LMUX", 1.3),         # a slider
                        lambda: session.edit_many({"LMUY": 0.5}),  # a fitted key
                        lambda: session.reset(["LCX"]),            # a group's reset
                        lambda: session.reset()):                  # reset all
            with pytest.raises(EditsLockedError, match="a fit is running") as err:
                attempt()
            refused.append(str(err.value))
        assert not session.undo() and not session.redo()  # refused inside the step too
    finally:
        tried.set()
        thread.join(120.0)
    assert not thread.is_alive() and result["fit"].report.status == "converged"
    assert locked_during == ["a fit"] and session.edits_locked == ""
    assert len(refused) == 4 and all("Cancel it to edit" in r for r in refused)
    # Nothing of the refused edits is in the edit set or the history.
    assert session.value("LMUX") == 1.0 and session.value("LCX") == 1.05
    assert session.value("LMUY") == pytest.approx(0.9, abs=1e-6)
    fitted = session.edits()
    assert session.can_undo == 2
    assert session.undo() and session.edits() == [("LCX", 1.0, 1.05)]  # before the fit
    assert session.redo() and session.edits() == fitted
    # After the fit, edits are free again and each is its own step.
    session.edit("LMUX", 1.3)
    assert session.can_undo == 3
    assert session.undo() and session.edits() == fitted


def test_the_fitting_thread_itself_and_a_plain_step_are_not_locked():
    session = Session(load_tyre(PRESETS / "tyres" / "mf52_205_60R15_car.tir"))
    with session.one_step(exclusive="a fit"):
        session.edit("LMUY", 0.9)  # the owner's own edits pass
        assert session.edits_locked == "a fit"
        with session.one_step():  # nests in the owner's thread
            session.edit("LKY", 1.1)
    with session.one_step():  # not exclusive: no lock
        assert session.edits_locked == ""
        errors: list[BaseException] = []
        t = threading.Thread(target=lambda: _try(session, errors))
        t.start()
        t.join(10.0)
        assert errors == []
    assert session.can_undo == 2


def _try(session: Session, errors: list[BaseException]) -> None:
    try:
        session.edit("LMUX", 1.2)
    except BaseException as err:  # collected for the assertion
        errors.append(err)


def test_loading_a_tyre_or_switching_model_is_refused_while_a_fit_runs():
    """A load or a model switch would replace the tyre under the running fit, which would
    then go on writing its values onto the new one: both are refused, nothing changes."""
    car = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
    session = Session(load_tyre(car))
    other = (PRESETS / "tyres" / "mfmc_120_70R17_front.tir").read_bytes()
    choices = [m for m in session.model_choices() if m != session.model]
    assert choices, "the car preset can be evaluated as another model"
    attempts = [lambda: session.load(other, "mfmc_120_70R17_front.tir"),
                lambda: session.set_model(choices[0])]
    errors: list[BaseException] = []
    with session.one_step(exclusive="a fit"):
        session.edit("LMUY", 0.9)
        for attempt in attempts:
            t = threading.Thread(target=lambda a=attempt: _run(a, errors))
            t.start()
            t.join(30.0)
    assert [type(e) for e in errors] == [EditsLockedError, EditsLockedError]
    assert all("a fit is running" in str(e) for e in errors)
    assert session.tyre.document.name == car.name and session.model == "MF-Tyre 5.2"
    assert session.value("LMUY") == 0.9 and session.can_undo == 1
    session.load(other, "mfmc_120_70R17_front.tir")  # free again once the fit has ended
    assert session.tyre.document.name == "mfmc_120_70R17_front.tir"


def _run(attempt, errors: list[BaseException]) -> None:
    try:
        attempt()
    except BaseException as err:  # collected for the assertion
        errors.append(err)
