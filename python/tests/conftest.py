"""Shared fixtures: the demo DEM, the stp tool (the C++ side the bindings are compared with) and an
output folder in the build tree."""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]

# The demo DEM's start and goal loiter centres used by the CLI tests too (both valid centres).
DEMO_START = (2600855.0, 1198315.0)
DEMO_GOAL = (2603335.0, 1195145.0)


@pytest.fixture(scope="session")
def demo_dem_path():
    return os.environ.get("STP_DEMO_DEM", str(REPO / "data" / "demo_alpine.tif"))


@pytest.fixture(scope="session")
def out_dir(tmp_path_factory):
    base = os.environ.get("STP_PYTHON_TEST_OUT")
    if base:
        path = pathlib.Path(base) / os.environ.get("PYTEST_XDIST_WORKER", "main")
        path.mkdir(parents=True, exist_ok=True)
        return path
    return tmp_path_factory.mktemp("stp")


@pytest.fixture(scope="session")
def stp_cli():
    """Runs the stp tool (the C++ reference); the ctest sets STP_CLI."""
    cli = os.environ.get("STP_CLI")
    if not cli:
        pytest.skip("STP_CLI is not set (the ctest sets it to the stp tool of the same build)")

    def run(*args):
        done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
        assert done.returncode == 0, done.stdout + done.stderr
        return done.stdout

    return run
