"""A model registered in models.registry (nothing else changed) is in the GUI's model
dropdown: the page shows its label, offers the models it may be evaluated as, and choosing
one evaluates the tyre as that model (tests/test_registry.py has the toy model)."""

from __future__ import annotations

import pytest

from models import registry
from models.schema import ModelKind
from tests.browser.conftest import click, labelled
from tests.test_registry import TOY_KIND, toy_file, toy_spec
from tests.waiting import wait_until


@pytest.fixture(scope="module")
def explorer_app(tmp_path_factory):
    from explorer.app import ExplorerApp

    with registry.registered(toy_spec()):
        path = toy_file(tmp_path_factory.mktemp("toy"))
        app = ExplorerApp(path, host="127.0.0.1", port=0, verbose=False)
        try:
            yield app
        finally:
            app.stop()


def test_the_toy_model_is_in_the_dropdown_and_can_be_chosen(open_page):
    page = open_page()
    view = page.view
    assert view.session.model == TOY_KIND
    assert list(view.inputs.model_dropdown.options) == ["Toy tyre (test)", "MF-Tyre 5.2"]
    model = labelled(page, "Model")
    assert model.input_value() == "Toy tyre (test)"
    click(page, model)
    option = page.get_by_role("option", name="MF-Tyre 5.2", exact=True)
    option.wait_for(timeout=15_000)
    click(page, option)
    page.wait_for_function(
        "() => [...document.querySelectorAll('input')].some(i => i.value === 'MF-Tyre 5.2')",
        timeout=15_000)
    # the server hears the choice in its own time
    wait_until(lambda: view.session.model == ModelKind.MF52, 15, what="the model MF-Tyre 5.2")
    assert view.session.model == ModelKind.MF52
    assert not page.errors, page.errors
