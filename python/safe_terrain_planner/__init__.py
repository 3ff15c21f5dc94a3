"""Safe low-altitude path planning for fixed-wing aircraft over steep terrain (Lim et al., RA-L 2024).

Python bindings of the C++ library safe_terrain_planner. Conventions, as in the library:

* Frame: x = easting, y = northing, z = height [m] in the DEM's projected CRS and vertical datum.
* Headings [rad] from +x (east), counter-clockwise, in [-pi, pi).
* Grids are north-up; arrays are (rows, cols), row 0 the northern row; a cell's value is a sample at
  its centre; NaN is unknown (and unknown is unsafe).
* Bad input raises a subclass of ``Error`` (one per error code); planning outcomes are statuses
  (``PlanResult.status``), never exceptions.

Typical use::

    import safe_terrain_planner as stp
    dem = stp.read_elevation_grid("dem.tif")
    band = stp.SafetyMap(dem, stp.SurfaceParameters(min_clearance=50.0, max_clearance=120.0))
    planner = stp.SafePlanner(band, stp.DubinsAirplaneLimits())
    start = planner.make_loiter(x0, y0, stp.LoiterDirection.CW)
    goal = planner.make_loiter(x1, y1, stp.LoiterDirection.CCW)
    result = planner.plan(start, goal, stp.PlanBudget(seconds=5.0))
    if result.solved:
        samples = result.path.sample(10.0)   # numpy arrays samples.x, .y, .z, .heading, ...
"""

from ._core import *  # noqa: F401,F403 (the compiled classes and functions)
from ._core import __version__  # noqa: F401
