"""The example script plans on the demo DEM and writes its two pictures (matplotlib, no display)."""

import os
import pathlib
import struct
import subprocess
import sys

SCRIPT = pathlib.Path(__file__).resolve().parents[1] / "examples" / "plan_and_plot.py"


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", data[16:24])


def test_the_example_writes_the_loiter_map_and_the_profile(demo_dem_path, out_dir):
    folder = out_dir / "example"
    done = subprocess.run([sys.executable, str(SCRIPT), demo_dem_path, "--out", str(folder), "--iterations", "300"],
                          capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.startswith("status: solved")
    assert png_size(folder / "loiter_map.png") == (770, 682)
    assert png_size(folder / "profile.png") == (770, 352)
