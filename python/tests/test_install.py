"""`pip install ./python` into a fresh virtual environment, offline, with Debian's setuptools, wheel
and numpy (the README's commands), then the installed package imports and plans from elsewhere."""

import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[1]

CHECK = """
import math, sys
import numpy as np
import safe_terrain_planner as stp
assert stp.__file__.startswith(sys.prefix), stp.__file__
import pathlib
package = pathlib.Path(stp.__file__).parent
assert (package / "_core.pyi").is_file() and (package / "py.typed").is_file()
dem = stp.make_terrain(stp.GridGeometry(0.0, 2000.0, 10.0, 60, 200), stp.VValley(side_slope=math.radians(10)))
band = stp.SafetyMap(dem)
start = stp.nearest_valid_loiter(band, 300.0, 1700.0, stp.LoiterDirection.CW)
goal = stp.nearest_valid_loiter(band, 300.0, 300.0)
result = stp.SafePlanner(band).plan(start, goal, stp.PlanBudget(seconds=5.0, max_iterations=20))
assert result.solved and isinstance(result.path.sample(10.0).x, np.ndarray)
print(stp.__version__)
"""


def test_pip_install_into_a_fresh_venv_offline(tmp_path):
    build = os.environ.get("STP_CMAKE_BUILD_DIR")
    if not build:
        pytest.skip("STP_CMAKE_BUILD_DIR is not set (the ctest sets it to its build folder)")
    checkout_before = sorted(p.name for p in SOURCE.iterdir())
    venv = pathlib.Path(build) / "python" / "venv"
    shutil.rmtree(venv, ignore_errors=True)
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PIP_FIND_LINKS")}
    env["STP_CMAKE_BUILD_DIR"] = build
    env["PIP_CONFIG_FILE"] = os.devnull  # this machine's pip settings (extra wheel folders) play no part
    python = str(venv / "bin" / "python")
    done = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", str(SOURCE)],
                          env=env, capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    done = subprocess.run([python, "-c", CHECK], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    version = re.search(r"project\(safe_terrain_planner VERSION ([0-9.]+)", (SOURCE.parent / "CMakeLists.txt").read_text())
    assert version is not None and done.stdout.strip() == version.group(1)
    # Built from the build folder, pip leaves nothing behind in the checkout.
    assert sorted(p.name for p in SOURCE.iterdir()) == checkout_before
