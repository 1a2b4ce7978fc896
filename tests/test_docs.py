"""Every public name of the library documents itself: numpydoc sections and a runnable example.

The examples themselves run as doctests (pytest's --doctest-modules over lib/); this checks that
each public function and class has one, and that a function with parameters describes them.
"""

from __future__ import annotations

import importlib
import inspect

import pytest

MODULES = ("grasping", "grasping.plotting", "grasping.scenes", "grasping.widgets")


def public_names():
    seen = {}
    for name in MODULES:
        module = importlib.import_module(name)
        for attr in module.__all__:
            obj = getattr(module, attr)
            if (inspect.isfunction(obj) or inspect.isclass(obj)) and id(obj) not in seen:
                seen[id(obj)] = (f"{name}.{attr}", obj)
    return sorted(seen.values())


@pytest.mark.parametrize("qualname, obj", public_names(), ids=[q for q, _ in public_names()])
def test_public_name_has_an_example_and_documents_its_parameters(qualname, obj):
    doc = inspect.getdoc(obj) or ""
    assert "Examples\n--------" in doc and ">>> " in doc.split("Examples\n--------", 1)[1], \
        f"{qualname} has no Examples section with a doctest"
    target = obj.__init__ if inspect.isclass(obj) else obj
    try:
        params = [p for p in inspect.signature(target).parameters.values() if p.name not in ("self", "cls")
                  and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    except (TypeError, ValueError):
        params = []
    if params and not inspect.isclass(obj):
        assert "Parameters\n----------" in doc, f"{qualname} takes {[p.name for p in params]} but has no Parameters"
        section = doc.split("Parameters\n----------", 1)[1]
        for p in params:
            assert p.name in section, f"{qualname}: parameter {p.name!r} is not described"
