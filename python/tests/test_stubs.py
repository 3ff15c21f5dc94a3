"""The type stub (_core.pyi) is what python/tools/generate_stubs.py writes for the built module, covers
every public name, and every class and function has a docstring."""

import ast
import importlib.util
import inspect
import pathlib

import safe_terrain_planner as stp
import safe_terrain_planner._core as core

PYTHON = pathlib.Path(__file__).resolve().parents[1]


def generator():
    spec = importlib.util.spec_from_file_location("generate_stubs", PYTHON / "tools" / "generate_stubs.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_committed_stub_is_current():
    committed = (PYTHON / "safe_terrain_planner" / "_core.pyi").read_text()
    assert generator().stub(core) == committed, (
        "regenerate: PYTHONPATH=build/python python3 python/tools/generate_stubs.py "
        "> python/safe_terrain_planner/_core.pyi")


def test_the_stub_covers_every_public_name():
    tree = ast.parse((PYTHON / "safe_terrain_planner" / "_core.pyi").read_text())
    stubbed = {node.name for node in tree.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))
               and not node.name.startswith("_")}  # _pybind11_type: the stub's own
    public = {name for name in dir(core) if not name.startswith("_")}
    assert public == stubbed
    assert public <= set(dir(stp))  # the package re-exports all of it


def test_every_class_and_function_is_documented():
    for name in dir(core):
        value = getattr(core, name)
        if name.startswith("_"):
            continue
        if inspect.isclass(value):
            assert (value.__doc__ or "").strip(), name
        elif callable(value):
            doc = value.__doc__ or ""
            assert doc.partition("\n")[2].strip(), name  # more than pybind11's signature line


def test_every_bound_name_is_used_by_a_test():
    """A guard against a binding nobody calls: every public class, function, member and enum value of
    the module is named in some test file."""
    import re

    text = "".join(p.read_text() for p in PYTHON.joinpath("tests").glob("test_*.py"))
    words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text))
    unused = []
    for name in dir(core):
        if name.startswith("_"):
            continue
        value = getattr(core, name)
        if name not in words:
            unused.append(name)
        if inspect.isclass(value) and not issubclass(value, BaseException):
            unused += [name + "." + a for a in value.__dict__ if not a.startswith("_") and a not in words]
    assert unused == []
