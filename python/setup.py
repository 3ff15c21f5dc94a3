"""Builds safe_terrain_planner's extension module with the project's own CMake build.

The C++ sources are the checkout this folder sits in (pip builds in place). By default a fresh
CMake build folder under build/ here is configured with only the libraries and the module; with
STP_CMAKE_BUILD_DIR set to an existing build folder of the same checkout (configured with
STP_BUILD_PYTHON=ON for the same Python), that folder's module target is brought up to date and
used, so that nothing is compiled twice; setuptools' own build files then go there too.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
REUSED = os.environ.get("STP_CMAKE_BUILD_DIR")


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(safe_terrain_planner VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if REUSED:
            build_dir = pathlib.Path(REUSED).resolve()
        else:
            build_dir = pathlib.Path(self.build_temp).resolve() / "cmake"
            configure = [
                "cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                "-DSTP_BUILD_PYTHON=ON", "-DSTP_BUILD_TESTS=OFF", "-DSTP_BUILD_BENCHMARKS=OFF",
                "-DSTP_BUILD_EXAMPLES=OFF", "-DSTP_BUILD_CLI=OFF", "-DPython3_EXECUTABLE=" + sys.executable,
            ]
            if shutil.which("ninja"):
                configure += ["-G", "Ninja"]
            if shutil.which("ccache"):
                configure += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
            subprocess.check_call(configure)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "stp_python", "-j", jobs])
        built = build_dir / "python" / "safe_terrain_planner" / ("_core" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.is_file():
            raise RuntimeError(
                f"{built} is missing: the CMake build in {build_dir} has no Python module for this Python "
                f"({sys.version.split()[0]}); configure it with -DSTP_BUILD_PYTHON=ON "
                f"-DPython3_EXECUTABLE={sys.executable}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


options = {}
if REUSED:
    # Keep setuptools' intermediate files out of the checkout when building from a build folder.
    scratch = pathlib.Path(REUSED).resolve() / "python" / "pip"
    scratch.mkdir(parents=True, exist_ok=True)
    options = {"build": {"build_base": str(scratch / "build")}, "egg_info": {"egg_base": str(scratch)}}

setup(
    version=project_version(),
    packages=["safe_terrain_planner"],
    package_data={"safe_terrain_planner": ["py.typed", "*.pyi"]},
    ext_modules=[Extension("safe_terrain_planner._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options=options,
    zip_safe=False,
)
