"""Shared fixtures: the demo DEM, the stp tool (the C++ side the bindings are compared with) and an
output folder in the build tree."""

import os
import pathlib
import subprocess
from typing import List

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
    cli = os.environ.get("STP_CLI", "")
    if not cli:
        pytest.skip("STP_CLI is not set (the ctest sets it to the stp tool of the same build)")

    class Cli:
        """cli(*args) runs it and returns its output; cli.with_status(*args) returns (status, output);
        cli.completed(*args) the subprocess.CompletedProcess (stderr too)."""

        def completed(self, *args, exit_codes=(0,)):
            done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
            assert done.returncode in exit_codes, done.stdout + done.stderr
            return done

        def with_status(self, *args, exit_codes=(0,)):
            done = self.completed(*args, exit_codes=exit_codes)
            return done.returncode, done.stdout

        def __call__(self, *args, exit_codes=(0,)):
            return self.with_status(*args, exit_codes=exit_codes)[1]

    return Cli()


PLAN_SEED = 3
PLAN_ITERATIONS = 300


@pytest.fixture(scope="session")
def cli_plan_dir(demo_dem_path, stp_cli, out_dir):
    """`stp plan --out` on the demo DEM with a fixed seed and iteration budget: repeatable bit for bit."""
    folder = out_dir / "plan"
    stp_cli("plan", demo_dem_path, "--start", "%r,%r,ccw" % DEMO_START, "--goal", "%r,%r" % DEMO_GOAL,
            "--seed", PLAN_SEED, "--iterations", PLAN_ITERATIONS, "--budget", 60, "--out", folder)
    return folder


def plan_like_the_cli(band):
    """The query of cli_plan_dir through the bindings: (planner, start loiter, result)."""
    import safe_terrain_planner as stp

    planner = stp.SafePlanner(band, stp.DubinsAirplaneLimits(), stp.PlannerOptions(seed=PLAN_SEED))
    start = planner.make_loiter(*DEMO_START, stp.LoiterDirection.CCW)
    goal = planner.make_loiter(*DEMO_GOAL)
    result = planner.plan(start, goal, stp.PlanBudget(seconds=60.0, max_iterations=PLAN_ITERATIONS))
    return planner, start, result


def longest_stall(call):
    """Runs call() while a second Python thread ticks as fast as it can, and returns (call's result, its
    duration [s], the longest part of it [s] without a tick). A call that holds the GIL stops the ticks
    for its whole duration; one that releases it leaves gaps of the scheduler's order only."""
    import threading
    import time

    began: List[float] = []  # the call's start and end, once known
    ended: List[float] = []
    stall = [0.0]
    ticking, past = threading.Event(), threading.Event()

    def tick():
        last = time.perf_counter()
        while not past.is_set():
            now = time.perf_counter()
            if began:
                # The part of the call between the previous tick and this one.
                stall[0] = max(stall[0], (min(now, ended[0]) if ended else now) - max(last, began[0]))
                if ended and now > ended[0]:
                    past.set()
            last = now
            ticking.set()

    worker = threading.Thread(target=tick)
    worker.start()
    ticking.wait()
    began.append(time.perf_counter())
    try:
        result = call()
    finally:
        ended.append(time.perf_counter())
        worker.join()  # it ends at its first tick after the call
    return result, ended[0] - began[0], stall[0]
