"""The type stub agrees with the built module (mypy's stubtest), and the example type-checks against it
with mypy --strict, as do the tests (strict but for annotations on every test: see below)."""

import os
import pathlib
import subprocess
import sys

PYTHON = pathlib.Path(__file__).resolve().parents[1]
CONFIG = PYTHON / "mypy.ini"


def built_package_dir():
    """The folder holding the built safe_terrain_planner (the ctest puts it on PYTHONPATH)."""
    import safe_terrain_planner

    return pathlib.Path(safe_terrain_planner.__file__).resolve().parents[1]


def run_mypy(module, *args):
    env = dict(os.environ, MYPYPATH=os.pathsep.join([str(built_package_dir()), str(PYTHON / "tests")]))
    done = subprocess.run([sys.executable, "-m", module, *args], capture_output=True, text=True, env=env,
                          cwd=built_package_dir())
    assert done.returncode == 0, done.stdout + done.stderr


def cache_dir(tmp_path, name):
    base = os.environ.get("STP_PYTHON_TEST_OUT")
    return str(pathlib.Path(base) / name if base else tmp_path / name)


def test_the_stub_agrees_with_the_module(tmp_path):
    # Every class, function, method, property, enum member and constant of the stub against the module as
    # built: present on both sides, of the same kind, values of the stubbed type. (pybind11's functions have
    # no __text_signature__, so stubtest cannot read their parameters: test_stubs.py checks those, the stub
    # being what tools/generate_stubs.py writes from pybind11's signatures.) The allowlist names the classes
    # without a constructor, and fails when one gains a constructor.
    config = tmp_path / "stubtest.ini"
    config.write_text(CONFIG.read_text().replace("[mypy]\n", "[mypy]\ncache_dir = %s\n" % cache_dir(
        tmp_path, "stubtest_cache"), 1))
    run_mypy("mypy.stubtest", "--mypy-config-file", str(config), "--allowlist",
             str(PYTHON / "tests" / "stubtest_allowlist.txt"), "safe_terrain_planner._core")


def test_the_example_and_the_tests_type_check_strictly(tmp_path):
    cache = ["--cache-dir", cache_dir(tmp_path, "mypy_cache"), "--config-file", str(CONFIG)]
    run_mypy("mypy", *cache, str(PYTHON / "examples" / "plan_and_plot.py"))
    # The tests: strict, with their bodies checked, but without an annotation on every test and
    # fixture: pytest passes fixtures by name, so annotations there would check nothing of the API.
    tests = sorted(str(p) for p in (PYTHON / "tests").glob("*.py"))
    run_mypy("mypy", *cache, "--allow-untyped-defs", "--allow-incomplete-defs", "--allow-untyped-calls",
             "--check-untyped-defs", *tests)
