"""Type stub of safe_terrain_planner._core, written by python/tools/generate_stubs.py."""

from typing import Any, Callable, ClassVar, Dict, Iterator, List, Optional, Tuple, Union, overload

import numpy
import numpy.typing

__version__: str

# The metaclass of every pybind11 class (pybind11_builtins.pybind11_type); private to the stub.
class _pybind11_type(type): ...

class Error(RuntimeError):
    """Base of every error the library raises on misuse or bad input (stp::Error).
    str(e) is the library's message, which starts with the code; e.code is the
    code's name ("io", "invalid-argument", ...). Planning outcomes are statuses.
    """
    code: str

class GeoreferenceError(Error):
    """A missing, rotated, sheared, non-square or non-metric georeference, or an unusable CRS."""
    code: str

class InvalidArgumentError(Error, ValueError):
    """A parameter outside its documented domain (NaN, a negative radius, ...)."""
    code: str

class IoError(Error, OSError):
    """A file could not be opened, read or written (stp::IoError)."""
    code: str

class LoiterPlacementError(Error):
    """A loiter centre without a safe circle. e.reason is "off-map", "unknown-terrain" or
    "band-too-narrow"; e.nearest_valid is the nearest valid Loiter (same direction) or None.
    """
    code: str
    reason: str
    nearest_valid: Optional[Loiter]

class NodataError(Error):
    """A query that needs a cell without data."""
    code: str

class OffMapError(Error):
    """A coordinate or cell outside the grid."""
    code: str

class ResourceLimitError(Error):
    """An input that would exceed a configured budget (cells, memory, samples)."""
    code: str

class UnsupportedFormatError(Error):
    """A readable file that is not a raster or path file the library accepts."""
    code: str

class AircraftCommand(metaclass=_pybind11_type):
    """what guidance asks of the inner loops: bank [rad, + left], airspeed [m/s],
    climb rate [m/s, + up]; saturated at the aircraft's limits before they act
    """
    def __init__(self, *, bank: float = ..., airspeed: float = ..., climb_rate: float = ...) -> None:
        ...
    @property
    def bank(self) -> float:
        """[rad], + left"""
        ...
    @bank.setter
    def bank(self, value: float) -> None: ...
    @property
    def airspeed(self) -> float:
        """[m/s]"""
        ...
    @airspeed.setter
    def airspeed(self, value: float) -> None: ...
    @property
    def climb_rate(self) -> float:
        """[m/s], + up"""
        ...
    @climb_rate.setter
    def climb_rate(self, value: float) -> None: ...

class AircraftParameters(metaclass=_pybind11_type):
    """a small fixed-wing aircraft as the simulator models it (m, s, rad)"""
    def __init__(self, *, airspeed: float = ..., max_bank: float = ..., max_climb_angle: float = ..., max_descent_angle: float = ..., roll_time_constant: float = ..., airspeed_time_constant: float = ..., climb_rate_time_constant: float = ...) -> None:
        ...
    @property
    def airspeed(self) -> float:
        """cruise airspeed [m/s]"""
        ...
    @airspeed.setter
    def airspeed(self, value: float) -> None: ...
    @property
    def max_bank(self) -> float:
        """[rad]"""
        ...
    @max_bank.setter
    def max_bank(self, value: float) -> None: ...
    @property
    def max_climb_angle(self) -> float:
        """[rad]"""
        ...
    @max_climb_angle.setter
    def max_climb_angle(self, value: float) -> None: ...
    @property
    def max_descent_angle(self) -> float:
        """[rad], a magnitude"""
        ...
    @max_descent_angle.setter
    def max_descent_angle(self, value: float) -> None: ...
    @property
    def roll_time_constant(self) -> float:
        """[s]"""
        ...
    @roll_time_constant.setter
    def roll_time_constant(self, value: float) -> None: ...
    @property
    def airspeed_time_constant(self) -> float:
        """[s]"""
        ...
    @airspeed_time_constant.setter
    def airspeed_time_constant(self, value: float) -> None: ...
    @property
    def climb_rate_time_constant(self) -> float:
        """[s]"""
        ...
    @climb_rate_time_constant.setter
    def climb_rate_time_constant(self, value: float) -> None: ...
    def max_climb_rate(self, airspeed: float) -> float:
        """largest climb rate [m/s] at `airspeed` [m/s]: airspeed sin(max_climb_angle)"""
        ...
    def max_sink_rate(self, airspeed: float) -> float:
        """largest sink rate [m/s, a magnitude] at `airspeed` [m/s]: airspeed sin(max_descent_angle)"""
        ...
    def validate(self) -> None:
        """raises InvalidArgumentError out of the domain"""
        ...

class AircraftState(metaclass=_pybind11_type):
    """the simulated aircraft's state, map frame (x east, y north, z up; m, s, rad)"""
    def __init__(self, *, position: numpy.typing.ArrayLike = ..., heading: float = ..., airspeed: float = ..., bank: float = ..., climb_rate: float = ...) -> None:
        ...
    @property
    def position(self) -> numpy.typing.NDArray[numpy.float64]:
        """(x, y, z) [m], map frame"""
        ...
    @position.setter
    def position(self, value: numpy.typing.NDArray[numpy.float64]) -> None: ...
    @property
    def heading(self) -> float:
        """air-relative heading [rad from east, ccw] in [-pi, pi): where it flies through the air"""
        ...
    @heading.setter
    def heading(self, value: float) -> None: ...
    @property
    def airspeed(self) -> float:
        """true airspeed [m/s] > 0"""
        ...
    @airspeed.setter
    def airspeed(self, value: float) -> None: ...
    @property
    def bank(self) -> float:
        """[rad], + left (a counter-clockwise turn)"""
        ...
    @bank.setter
    def bank(self, value: float) -> None: ...
    @property
    def climb_rate(self) -> float:
        """air-relative [m/s], + up"""
        ...
    @climb_rate.setter
    def climb_rate(self, value: float) -> None: ...
    def flight_path_angle(self) -> float:
        """air-relative [rad], + climbing"""
        ...
    def air_velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """velocity relative to the air mass [m/s], map frame"""
        ...

class AlpineTerrain(metaclass=_pybind11_type):
    """a seeded procedural alpine landscape (valley floor, relief [m])"""
    def __init__(self, seed: int = ..., valley_floor_height: float = ..., relief: float = ...) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, value: int) -> None: ...
    @property
    def valley_floor_height(self) -> float:
        ...
    @valley_floor_height.setter
    def valley_floor_height(self, value: float) -> None: ...
    @property
    def relief(self) -> float:
        ...
    @relief.setter
    def relief(self, value: float) -> None: ...

class AltitudeCase(metaclass=_pybind11_type):
    """how far the altitude change is from what the 2D path can climb

    Members:

      LOW

      MEDIUM

      HIGH
    """
    LOW: ClassVar[AltitudeCase]
    MEDIUM: ClassVar[AltitudeCase]
    HIGH: ClassVar[AltitudeCase]
    __members__: ClassVar[Dict[str, AltitudeCase]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class AuditReport(metaclass=_pybind11_type):
    """the independent audit of a path"""
    @property
    def passed(self) -> bool:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def min_lower_margin(self) -> float:
        """smallest z - D- [m]"""
        ...
    @property
    def min_upper_margin(self) -> float:
        """smallest D+ - z [m]"""
        ...
    @property
    def violations(self) -> List[str]:
        ...

class CancellationToken(metaclass=_pybind11_type):
    """stops a running plan() from another thread: plan() then returns promptly
    with CANCELLED, or SOLVED when a safe path already exists
    """
    def __init__(self) -> None:
        ...
    def cancel(self) -> None:
        ...
    @property
    def cancelled(self) -> bool:
        ...

class Cone(metaclass=_pybind11_type):
    """h = max(base_height, peak_height - tan(slope) r) [m; rad]"""
    def __init__(self, base_height: float = ..., peak_height: float = ..., slope: float = ...) -> None:
        ...
    @property
    def base_height(self) -> float:
        ...
    @base_height.setter
    def base_height(self, value: float) -> None: ...
    @property
    def peak_height(self) -> float:
        ...
    @peak_height.setter
    def peak_height(self, value: float) -> None: ...
    @property
    def slope(self) -> float:
        ...
    @slope.setter
    def slope(self, value: float) -> None: ...

class DubinsAirplane(metaclass=_pybind11_type):
    """Shortest Dubins airplane paths (Owen, Beard & McLain 2014) between states in the map
    frame. Raises InvalidArgumentError for bad limits or states.
    """
    def __init__(self, limits: DubinsAirplaneLimits = ..., medium_mode: MediumAltitudeMode = ..., word_search: PlanarWordSearch = ...) -> None:
        ...
    @property
    def limits(self) -> DubinsAirplaneLimits:
        ...
    def distance(self, start: DubinsState, goal: DubinsState) -> float:
        """length [m] of the shortest path"""
        ...
    def solve(self, start: DubinsState, goal: DubinsState) -> DubinsAirplaneSolution:
        """the shortest path itself"""
        ...
    def plan(self, start: DubinsState, goal: DubinsState) -> DubinsAirplanePlan:
        """the compact plan behind distance() and solve() (what a caller that needs both keeps)"""
        ...
    def path_of(self, plan: DubinsAirplanePlan, start: DubinsState, goal: DubinsState) -> DubinsAirplaneSolution:
        """the path of a plan this airplane made for the pair: solve(a, b) is path_of(plan(a, b), a, b)"""
        ...
    @property
    def medium_mode(self) -> MediumAltitudeMode:
        ...
    @property
    def word_search(self) -> PlanarWordSearch:
        ...
    def planar_distance(self, start: DubinsState, goal: DubinsState) -> float:
        """shortest planar Dubins length [m] between the horizontal projections"""
        ...

class DubinsAirplaneLimits(metaclass=_pybind11_type):
    """turn_radius R [m] > 0; max_climb_angle and max_descent_angle [rad] in (0, pi/2)
    (magnitudes). Defaults: the paper's vehicle, 66.67 m and 8.6 deg.
    """
    def __init__(self, turn_radius: float = ..., max_climb_angle: float = ..., max_descent_angle: float = ...) -> None:
        ...
    @property
    def turn_radius(self) -> float:
        ...
    @turn_radius.setter
    def turn_radius(self, value: float) -> None: ...
    @property
    def max_climb_angle(self) -> float:
        ...
    @max_climb_angle.setter
    def max_climb_angle(self, value: float) -> None: ...
    @property
    def max_descent_angle(self) -> float:
        ...
    @max_descent_angle.setter
    def max_descent_angle(self, value: float) -> None: ...

class DubinsAirplanePlan(metaclass=_pybind11_type):
    """The shortest path of a pair in compact form (DubinsAirplane.plan): the horizontal pieces in flight
    order, flown at one flight-path angle, and the lengths; DubinsAirplane.path_of builds the path.
    """
    @property
    def pieces(self) -> List[DubinsAirplanePlanPiece]:
        """the pieces (at most 6)"""
        ...
    @property
    def horizontal_length(self) -> float:
        """sum of the pieces' [m]"""
        ...
    @property
    def dz(self) -> float:
        """goal minus start altitude [m]"""
        ...
    @property
    def length(self) -> float:
        """3D length [m] of path_of's path"""
        ...
    @property
    def distance(self) -> float:
        """DubinsAirplane.distance of the pair [m], the same bits"""
        ...
    @property
    def altitude_case(self) -> AltitudeCase:
        ...
    @property
    def medium_fallback(self) -> bool:
        ...
    @property
    def helix_turns(self) -> int:
        ...

class DubinsAirplanePlanPiece(metaclass=_pybind11_type):
    """one horizontal piece of a DubinsAirplanePlan, lengths and radii in units of the turn radius R"""
    @property
    def turn(self) -> int:
        """+1 left (ccw), -1 right, 0 straight"""
        ...
    @property
    def helix(self) -> bool:
        """whole turns that only change the altitude"""
        ...
    @property
    def length(self) -> float:
        """horizontal length [R] >= 0"""
        ...
    @property
    def radius(self) -> float:
        """turn radius [R]: 1 for an arc or a straight, >= 1 for a helix"""
        ...

class DubinsAirplaneSolution(metaclass=_pybind11_type):
    """the shortest path and how it was found"""
    @property
    def path(self) -> DubinsPath:
        ...
    @property
    def altitude_case(self) -> AltitudeCase:
        ...
    @property
    def medium_fallback(self) -> bool:
        ...
    @property
    def helix_turns(self) -> int:
        ...

class DubinsPath(metaclass=_pybind11_type):
    """an exact Dubins airplane path of at most 6 segments"""
    @property
    def length(self) -> float:
        """3D length [m]: the sum of the segment lengths"""
        ...
    @property
    def segments(self) -> List[DubinsSegment]:
        ...
    @property
    def start_state(self) -> DubinsState:
        ...
    @property
    def end_state(self) -> DubinsState:
        ...
    def state_at(self, s: float) -> DubinsState:
        """exact state at arc length s [m] in [0, length]"""
        ...
    def curvature_at(self, s: float) -> float:
        """[1/m], + left"""
        ...
    def flight_path_angle_at(self, s: float) -> float:
        """[rad], + climbing"""
        ...
    def states_at(self, s: numpy.typing.ArrayLike) -> PathSamples:
        """exact states at every arc length of the array s [m], as PathSamples (segment None)"""
        ...
    def to_flight_path(self) -> FlightPath:
        """the path as a FlightPath (segments shorter than 1e-9 m left out)"""
        ...
    def sample(self, step: float = ...) -> PathSamples:
        """samples every `step` m plus every segment boundary and the end (of to_flight_path())"""
        ...

class DubinsSegment(metaclass=_pybind11_type):
    """one piece of constant signed curvature [1/m, + left] and flight-path angle
    [rad, + climbing]; length is the 3D arc length [m]
    """
    @property
    def kind(self) -> DubinsSegmentKind:
        ...
    @property
    def start(self) -> DubinsState:
        ...
    @property
    def length(self) -> float:
        ...
    @property
    def curvature(self) -> float:
        ...
    @property
    def flight_path_angle(self) -> float:
        ...
    @property
    def horizontal_length(self) -> float:
        """[m]"""
        ...
    def state_at(self, s: float) -> DubinsState:
        """exact state at arc length s [m] from its start"""
        ...
    def __repr__(self) -> str: ...

class DubinsSegmentKind(metaclass=_pybind11_type):
    """what a segment does in the horizontal plane

    Members:

      LEFT_ARC

      RIGHT_ARC

      STRAIGHT

      HELIX
    """
    LEFT_ARC: ClassVar[DubinsSegmentKind]
    RIGHT_ARC: ClassVar[DubinsSegmentKind]
    STRAIGHT: ClassVar[DubinsSegmentKind]
    HELIX: ClassVar[DubinsSegmentKind]
    __members__: ClassVar[Dict[str, DubinsSegmentKind]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class DubinsState(metaclass=_pybind11_type):
    """A Dubins airplane state: x east, y north, z up [m] in the DEM's CRS and datum;
    heading [rad] from +x (east) counter-clockwise.
    """
    def __init__(self, x: float = ..., y: float = ..., z: float = ..., heading: float = ...) -> None:
        ...
    @property
    def x(self) -> float:
        ...
    @x.setter
    def x(self, value: float) -> None: ...
    @property
    def y(self) -> float:
        ...
    @y.setter
    def y(self, value: float) -> None: ...
    @property
    def z(self) -> float:
        ...
    @z.setter
    def z(self, value: float) -> None: ...
    @property
    def heading(self) -> float:
        ...
    @heading.setter
    def heading(self, value: float) -> None: ...
    def __eq__(self, other: object) -> bool: ...
    def __iter__(self) -> Iterator[float]: ...
    def __repr__(self) -> str: ...

class ElevationGrid(metaclass=_pybind11_type):
    """Terrain heights [m, the DEM's vertical datum] on a north-up grid; unknown cells are NaN. Immutable."""
    def __init__(self, heights: numpy.typing.ArrayLike, geometry: GridGeometry) -> None:
        """A grid from an array of heights [m] of shape (rows, cols), row 0 north (copied as float32)."""
        ...
    @property
    def geometry(self) -> GridGeometry:
        ...
    @property
    def heights(self) -> numpy.typing.NDArray[numpy.float32]:
        """the heights [m] as a read-only float32 array (rows, cols) without a copy; NaN = unknown"""
        ...
    @property
    def stats(self) -> ElevationStats:
        ...
    def has_data(self, col: int, row: int) -> bool:
        """raises OffMapError off the grid"""
        ...
    def height_at(self, col: int, row: int) -> float:
        """height of a cell [m]; raises OffMapError or NodataError"""
        ...
    def height(self, x: float, y: float) -> float:
        """bilinear height at (x, y) [m]; raises OffMapError off the grid, NodataError next to unknown cells"""
        ...
    def height_at_points(self, x: numpy.typing.ArrayLike, y: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """bilinear heights [m] at every (x[i], y[i]) [m] of two arrays, NaN off the grid or next to unknown cells"""
        ...
    def try_height(self, x: float, y: float) -> Optional[float]:
        """bilinear height at (x, y) [m], or None off the grid or next to unknown cells"""
        ...

class ElevationStats(metaclass=_pybind11_type):
    """Height range [m] and data coverage of an elevation layer."""
    @property
    def min_height(self) -> float:
        ...
    @property
    def max_height(self) -> float:
        ...
    @property
    def valid_cells(self) -> int:
        ...
    @property
    def nodata_cells(self) -> int:
        ...
    @property
    def nodata_share(self) -> float:
        ...

class FixedWingModel(metaclass=_pybind11_type):
    """The simulator's aircraft: a point mass in coordinated flight through the moving air mass, its
    roll, airspeed and climb-rate loops first-order responses to saturated commands; step() is one
    RK4 step (stp::FixedWingModel). Default airspeed band: 0.8 to 1.3 times the cruise airspeed.
    """
    @overload
    def __init__(self, parameters: AircraftParameters) -> None:
        ...
    @overload
    def __init__(self, parameters: AircraftParameters, min_airspeed: float, max_airspeed: float) -> None:
        """an explicit airspeed band [m/s], min_airspeed <= parameters.airspeed <= max_airspeed"""
        ...
    @property
    def parameters(self) -> AircraftParameters:
        ...
    @property
    def min_airspeed(self) -> float:
        """[m/s]"""
        ...
    @property
    def max_airspeed(self) -> float:
        """[m/s]"""
        ...
    def saturated(self, command: AircraftCommand, airspeed: float) -> AircraftCommand:
        """the command clamped to the limits at `airspeed` [m/s]"""
        ...
    def validate_state(self, state: AircraftState) -> None:
        """raises InvalidArgumentError unless this model can fly `state`"""
        ...
    def step(self, state: AircraftState, command: AircraftCommand, wind: numpy.typing.ArrayLike, dt: float) -> AircraftState:
        """the state after dt [s] (0 < dt <= the smallest time constant) under `command`, in the wind
        (east, north, up) [m/s] held over the step
        """
        ...
    @staticmethod
    def ground_velocity(state: AircraftState, wind: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """air velocity + wind [m/s], map frame"""
        ...

class FlatTerrain(metaclass=_pybind11_type):
    """h = height [m]"""
    def __init__(self, height: float = ...) -> None:
        ...
    @property
    def height(self) -> float:
        ...
    @height.setter
    def height(self, value: float) -> None: ...

class FlightBandReport(metaclass=_pybind11_type):
    """whether and where the flown track left the band [m]"""
    @property
    def samples(self) -> int:
        ...
    @property
    def samples_outside(self) -> int:
        ...
    @property
    def worst_excursion(self) -> float:
        ...
    @property
    def stayed_in_band(self) -> bool:
        ...
    @property
    def min_lower_margin(self) -> float:
        ...
    @property
    def min_upper_margin(self) -> float:
        ...

class FlightLog(metaclass=_pybind11_type):
    """A simulated flight: one sample per step. Each column is a new numpy array (m, s, rad,
    m/s; map frame; errors signed: cross-track + left, vertical + above the path).
    """
    @property
    def summary(self) -> FlightSummary:
        ...
    def __len__(self) -> int: ...
    @property
    def time(self) -> numpy.typing.NDArray[numpy.float64]:
        """[s]"""
        ...
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def y(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def z(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def reference_x(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def reference_y(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def reference_z(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def arc_length(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def on_goal_loiter(self) -> numpy.typing.NDArray[numpy.bool_]:
        ...
    @property
    def cross_track_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def along_track_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def vertical_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m]"""
        ...
    @property
    def heading(self) -> numpy.typing.NDArray[numpy.float64]:
        """air-relative [rad]"""
        ...
    @property
    def bank(self) -> numpy.typing.NDArray[numpy.float64]:
        """[rad], + left"""
        ...
    @property
    def bank_command(self) -> numpy.typing.NDArray[numpy.float64]:
        """[rad]"""
        ...
    @property
    def bank_saturated(self) -> numpy.typing.NDArray[numpy.bool_]:
        ...
    @property
    def airspeed(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m/s]"""
        ...
    @property
    def climb_rate(self) -> numpy.typing.NDArray[numpy.float64]:
        """air-relative [m/s]"""
        ...
    @property
    def climb_rate_command(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m/s]"""
        ...
    @property
    def climb_saturated(self) -> numpy.typing.NDArray[numpy.bool_]:
        ...
    @property
    def wind_x(self) -> numpy.typing.NDArray[numpy.float64]:
        """the air's velocity [m/s]"""
        ...
    @property
    def wind_y(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m/s]"""
        ...
    @property
    def wind_z(self) -> numpy.typing.NDArray[numpy.float64]:
        """[m/s]"""
        ...

class FlightPath(metaclass=_pybind11_type):
    """A whole flyable path: exact constant-curvature, constant-angle segments end to end.
    Arc length s [m] is the 3D length from the start state.
    """
    def __init__(self) -> None:
        ...
    @property
    def empty(self) -> bool:
        ...
    @property
    def length(self) -> float:
        """[m]"""
        ...
    @property
    def segment_count(self) -> int:
        ...
    @property
    def segments(self) -> List[DubinsSegment]:
        ...
    def segment_start(self, i: int) -> float:
        """arc length [m] where segment i begins"""
        ...
    @property
    def start_state(self) -> DubinsState:
        ...
    @property
    def end_state(self) -> DubinsState:
        ...
    def append(self, leg: DubinsPath) -> None:
        """appends a DubinsPath leg starting where the path ends"""
        ...
    def segment_index_at(self, s: float) -> int:
        ...
    def state_at(self, s: float) -> DubinsState:
        """exact state at arc length s [m]"""
        ...
    def curvature_at(self, s: float) -> float:
        """[1/m], + left"""
        ...
    def flight_path_angle_at(self, s: float) -> float:
        """[rad], + climbing"""
        ...
    def max_vertical_slope(self) -> float:
        ...
    def states_at(self, s: numpy.typing.ArrayLike) -> PathSamples:
        """exact states at every arc length of the array s [m], as PathSamples (segment None)"""
        ...
    def sample(self, step: float = ...) -> PathSamples:
        """stp::samplePath: every `step` m from 0, plus every segment boundary and the end"""
        ...

class FlightSimulationOptions(metaclass=_pybind11_type):
    """how simulate_flight flies (s)"""
    def __init__(self, *, step: float = ..., steps_per_guidance_update: int = ..., goal_loiter_turns: float = ..., max_duration: float = ..., curvature_preview: float = ..., slope_preview: float = ..., measured_ground_velocity: bool = ..., tracker: PathTrackerOptions = ..., guidance: PathGuidanceOptions = ..., initial_state: Optional[AircraftState] = ...) -> None:
        ...
    @property
    def step(self) -> float:
        """integration step [s] in (0, 0.1]"""
        ...
    @step.setter
    def step(self, value: float) -> None: ...
    @property
    def steps_per_guidance_update(self) -> int:
        """>= 1: guidance runs every this many steps, its command held in between"""
        ...
    @steps_per_guidance_update.setter
    def steps_per_guidance_update(self, value: int) -> None: ...
    @property
    def goal_loiter_turns(self) -> float:
        """turns [>= 0] flown on the goal loiter after the path"""
        ...
    @goal_loiter_turns.setter
    def goal_loiter_turns(self, value: float) -> None: ...
    @property
    def max_duration(self) -> float:
        """[s], 0 = automatic"""
        ...
    @max_duration.setter
    def max_duration(self, value: float) -> None: ...
    @property
    def curvature_preview(self) -> float:
        """feed-forward lead of the curvature, in roll time constants (>= 0)"""
        ...
    @curvature_preview.setter
    def curvature_preview(self, value: float) -> None: ...
    @property
    def slope_preview(self) -> float:
        """feed-forward lead of the flight-path angle, in climb-rate time constants (>= 0)"""
        ...
    @slope_preview.setter
    def slope_preview(self, value: float) -> None: ...
    @property
    def measured_ground_velocity(self) -> bool:
        """guidance uses the measured ground velocity (gusts included); else air + steady wind"""
        ...
    @measured_ground_velocity.setter
    def measured_ground_velocity(self, value: bool) -> None: ...
    @property
    def tracker(self) -> PathTrackerOptions:
        """the reference's options; its airspeed is replaced by the aircraft's"""
        ...
    @tracker.setter
    def tracker(self, value: PathTrackerOptions) -> None: ...
    @property
    def guidance(self) -> PathGuidanceOptions:
        ...
    @guidance.setter
    def guidance(self, value: PathGuidanceOptions) -> None: ...
    @property
    def initial_state(self) -> Optional[AircraftState]:
        """the state at time 0, or None: at the path's start, in trim for it (crabbed into the
        steady wind, bank and climb rate at guidance's command)
        """
        ...
    @initial_state.setter
    def initial_state(self, value: Optional[AircraftState]) -> None: ...

class FlightSummary(metaclass=_pybind11_type):
    """worst figures of a flight [m, s, rad]"""
    @property
    def completed(self) -> bool:
        ...
    @property
    def duration(self) -> float:
        ...
    @property
    def path_end_time(self) -> float:
        ...
    @property
    def max_cross_track_on_path(self) -> float:
        ...
    @property
    def max_vertical_on_path(self) -> float:
        ...
    @property
    def max_cross_track_on_loiter(self) -> float:
        ...
    @property
    def max_vertical_on_loiter(self) -> float:
        ...
    @property
    def max_abs_bank(self) -> float:
        ...
    @property
    def bank_saturated_samples(self) -> int:
        ...
    @property
    def climb_saturated_samples(self) -> int:
        ...

class FloatPredictor(metaclass=_pybind11_type):
    """TIFF's predictor for float32 layers (both lossless)

    Members:

      FLOATING_POINT : predictor 3: the smallest files

      HORIZONTAL : predictor 2: a few per cent larger, cheaper
    """
    FLOATING_POINT: ClassVar[FloatPredictor]
    HORIZONTAL: ClassVar[FloatPredictor]
    __members__: ClassVar[Dict[str, FloatPredictor]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class GeoTiffCompression(metaclass=_pybind11_type):
    """the GeoTIFF codec

    Members:

      DEFLATE : read by every TIFF reader

      ZSTD : cheaper to write; needs a GDAL built with libzstd to read
    """
    DEFLATE: ClassVar[GeoTiffCompression]
    ZSTD: ClassVar[GeoTiffCompression]
    __members__: ClassVar[Dict[str, GeoTiffCompression]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class GeoTiffWriteOptions(metaclass=_pybind11_type):
    """how a GeoTIFF is compressed (lossless)"""
    def __init__(self, *, compression: GeoTiffCompression = ..., level: int = ..., predictor: FloatPredictor = ...) -> None:
        ...
    @property
    def compression(self) -> GeoTiffCompression:
        ...
    @compression.setter
    def compression(self, value: GeoTiffCompression) -> None: ...
    @property
    def level(self) -> int:
        """1 = fastest: DEFLATE 1-12, ZSTD 1-22"""
        ...
    @level.setter
    def level(self, value: int) -> None: ...
    @property
    def predictor(self) -> FloatPredictor:
        ...
    @predictor.setter
    def predictor(self, value: FloatPredictor) -> None: ...

class GeodeticTransform(metaclass=_pybind11_type):
    """From the DEM's CRS and vertical datum to WGS 84 longitude, latitude [deg] and a
    height [m] in the chosen reference; raises GeoreferenceError when PROJ cannot do it
    properly (ballpark operations are refused).
    """
    def __init__(self, geometry: GridGeometry, target: HeightReference = ..., dem_vertical_crs: str = ...) -> None:
        ...
    def to_wgs84(self, x: float, y: float, z: float) -> Tuple[float, float, float]:
        """(longitude [deg], latitude [deg], height [m])"""
        ...
    @property
    def target(self) -> HeightReference:
        ...
    @property
    def height_label(self) -> str:
        ...
    @property
    def dem_vertical_datum(self) -> str:
        ...
    @property
    def dem_crs_name(self) -> str:
        ...

class GridGeometry(metaclass=_pybind11_type):
    """Georeference of a north-up grid of square cells. (origin_x, origin_y) [m] is the
    north-west corner; column c grows east, row r south; a cell's value is a sample
    at its centre; storage is row-major, row 0 north. crs_wkt is the CRS as WKT.
    """
    def __init__(self, origin_x: float, origin_y: float, cell_size: float, cols: int, rows: int, crs_wkt: str = ...) -> None:
        ...
    @property
    def origin_x(self) -> float:
        """west edge of column 0 [m]"""
        ...
    @property
    def origin_y(self) -> float:
        """north edge of row 0 [m]"""
        ...
    @property
    def cell_size(self) -> float:
        """edge length of a cell [m]"""
        ...
    @property
    def cols(self) -> int:
        ...
    @property
    def rows(self) -> int:
        ...
    @property
    def shape(self) -> Tuple[int, int]:
        """(rows, cols): the shape of every layer's array"""
        ...
    @property
    def crs_wkt(self) -> str:
        ...
    @property
    def bounds(self) -> Tuple[float, float, float, float]:
        """outer edges (min_x, min_y, max_x, max_y) [m]"""
        ...
    @property
    def centre_x(self) -> float:
        """[m]"""
        ...
    @property
    def centre_y(self) -> float:
        """[m]"""
        ...
    def cell_centre(self, col: int, row: int) -> Tuple[float, float]:
        """(x, y) [m] of the centre of cell (col, row), on the grid or not"""
        ...
    def cell_at(self, x: float, y: float) -> Optional[Tuple[int, int]]:
        """(col, row) of the cell containing (x, y) [m], or None off the grid"""
        ...
    def contains(self, x: float, y: float) -> bool:
        """whether (x, y) [m] lies within the outer edges"""
        ...
    def __eq__(self, other: object) -> bool: ...
    def __repr__(self) -> str: ...

class GuidanceOutput(metaclass=_pybind11_type):
    """PathGuidance's command and the figures behind it (m, s, rad)"""
    @property
    def command(self) -> AircraftCommand:
        """saturated at the aircraft's limits"""
        ...
    @property
    def unsaturated_bank(self) -> float:
        """[rad] before the bank limit"""
        ...
    @property
    def unsaturated_climb(self) -> float:
        """[m/s] before the climb limits"""
        ...
    @property
    def track_error_bound(self) -> float:
        """e_b [m]"""
        ...
    @property
    def bearing(self) -> float:
        """desired ground course [rad]"""
        ...
    @property
    def course(self) -> float:
        """ground course assumed [rad]"""
        ...
    @property
    def ground_speed(self) -> float:
        """horizontal [m/s]"""
        ...
    @property
    def bank_saturated(self) -> bool:
        ...
    @property
    def climb_saturated(self) -> bool:
        ...

class GustParameters(metaclass=_pybind11_type):
    """one axis' Gauss-Markov gusts: sigma [m/s], correlation time [s]"""
    def __init__(self, sigma: float = ..., correlation_time: float = ...) -> None:
        ...
    @property
    def sigma(self) -> float:
        ...
    @sigma.setter
    def sigma(self, value: float) -> None: ...
    @property
    def correlation_time(self) -> float:
        ...
    @correlation_time.setter
    def correlation_time(self, value: float) -> None: ...

class HeightReference(metaclass=_pybind11_type):
    """which heights an export carries

    Members:

      DEM : the DEM's own heights, unchanged

      EGM96 : above the EGM96 geoid (EPSG:5773), the autopilots' AMSL

      ELLIPSOID : above the WGS 84 ellipsoid (EPSG:4979)
    """
    DEM: ClassVar[HeightReference]
    EGM96: ClassVar[HeightReference]
    ELLIPSOID: ClassVar[HeightReference]
    __members__: ClassVar[Dict[str, HeightReference]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class InclinedPlane(metaclass=_pybind11_type):
    """h = height_at_centre + tan(slope) * offset along uphill_heading [m; rad from east, ccw]"""
    def __init__(self, height_at_centre: float = ..., slope: float = ..., uphill_heading: float = ...) -> None:
        ...
    @property
    def height_at_centre(self) -> float:
        ...
    @height_at_centre.setter
    def height_at_centre(self, value: float) -> None: ...
    @property
    def slope(self) -> float:
        ...
    @slope.setter
    def slope(self, value: float) -> None: ...
    @property
    def uphill_heading(self) -> float:
        ...
    @uphill_heading.setter
    def uphill_heading(self, value: float) -> None: ...

class Loiter(metaclass=_pybind11_type):
    """A level loiter circle: centre [m] in the DEM's CRS, altitude [m] in its datum, radius [m]."""
    def __init__(self, centre_x: float, centre_y: float, altitude: float, radius: float, direction: LoiterDirection = ...) -> None:
        ...
    @property
    def centre_x(self) -> float:
        ...
    @centre_x.setter
    def centre_x(self, value: float) -> None: ...
    @property
    def centre_y(self) -> float:
        ...
    @centre_y.setter
    def centre_y(self, value: float) -> None: ...
    @property
    def altitude(self) -> float:
        ...
    @altitude.setter
    def altitude(self, value: float) -> None: ...
    @property
    def radius(self) -> float:
        ...
    @radius.setter
    def radius(self, value: float) -> None: ...
    @property
    def direction(self) -> LoiterDirection:
        ...
    @direction.setter
    def direction(self, value: LoiterDirection) -> None: ...
    @property
    def curvature(self) -> float:
        """signed curvature [1/m], + counter-clockwise"""
        ...
    def state_at(self, phi: float) -> DubinsState:
        """state at position angle phi [rad from +x, ccw, about the centre], heading along the circle"""
        ...
    def discretize(self, n: int) -> List[DubinsState]:
        """n states evenly spaced on the circle"""
        ...
    def __repr__(self) -> str: ...

class LoiterDirection(metaclass=_pybind11_type):
    """which way an aircraft circles, seen from above

    Members:

      CCW : counter-clockwise: a left turn

      CW : clockwise: a right turn
    """
    CCW: ClassVar[LoiterDirection]
    CW: ClassVar[LoiterDirection]
    __members__: ClassVar[Dict[str, LoiterDirection]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class LoiterTest(metaclass=_pybind11_type):
    """which cells a loiter circle is checked against

    Members:

      DISK : every cell centre within R (the paper's)

      RING : the cells the circle passes over and their neighbours (default)
    """
    DISK: ClassVar[LoiterTest]
    RING: ClassVar[LoiterTest]
    __members__: ClassVar[Dict[str, LoiterTest]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class MapEdge(metaclass=_pybind11_type):
    """what off-map and nodata ground means for the layers

    Members:

      FORBID : unknown is unsafe (default)

      IGNORE : the paper's: only known in-map samples count
    """
    FORBID: ClassVar[MapEdge]
    IGNORE: ClassVar[MapEdge]
    __members__: ClassVar[Dict[str, MapEdge]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class MediumAltitudeMode(metaclass=_pybind11_type):
    """the medium-altitude construction: optimal, or the paper's extra turn

    Members:

      OPTIMAL

      SUB_OPTIMAL
    """
    OPTIMAL: ClassVar[MediumAltitudeMode]
    SUB_OPTIMAL: ClassVar[MediumAltitudeMode]
    __members__: ClassVar[Dict[str, MediumAltitudeMode]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class MissionDescription(metaclass=_pybind11_type):
    """a planned mission as the exports describe it (m, rad; DEM CRS and datum)"""
    def __init__(self) -> None:
        ...
    @property
    def path(self) -> FlightPath:
        ...
    @path.setter
    def path(self, value: FlightPath) -> None: ...
    @property
    def start(self) -> Loiter:
        ...
    @start.setter
    def start(self, value: Loiter) -> None: ...
    @property
    def goal(self) -> Loiter:
        """in the direction the path joins it"""
        ...
    @goal.setter
    def goal(self, value: Loiter) -> None: ...
    @property
    def limits(self) -> DubinsAirplaneLimits:
        ...
    @limits.setter
    def limits(self, value: DubinsAirplaneLimits) -> None: ...
    @property
    def min_clearance(self) -> float:
        """[m]"""
        ...
    @min_clearance.setter
    def min_clearance(self, value: float) -> None: ...
    @property
    def max_clearance(self) -> float:
        """[m]"""
        ...
    @max_clearance.setter
    def max_clearance(self, value: float) -> None: ...
    @property
    def home_height(self) -> float:
        """terrain height below the start centre [m]"""
        ...
    @home_height.setter
    def home_height(self, value: float) -> None: ...
    @property
    def cruise_speed(self) -> float:
        """[m/s]"""
        ...
    @cruise_speed.setter
    def cruise_speed(self, value: float) -> None: ...
    @property
    def source(self) -> str:
        """the DEM's file name, for labels"""
        ...
    @source.setter
    def source(self, value: str) -> None: ...
    @property
    def waypoints(self) -> List[PathSample]:
        """list of PathSample"""
        ...
    @waypoints.setter
    def waypoints(self, value: List[PathSample]) -> None: ...
    @property
    def waypoint_tolerance(self) -> float:
        """[m], a label"""
        ...
    @waypoint_tolerance.setter
    def waypoint_tolerance(self, value: float) -> None: ...

class MissionWaypoints(metaclass=_pybind11_type):
    """waypoints whose straight chords are certified in the band"""
    @property
    def waypoints(self) -> List[PathSample]:
        ...
    @property
    def max_deviation(self) -> float:
        """largest path-to-chord distance [m]"""
        ...
    @property
    def min_lower_margin(self) -> float:
        """certified bound of z - D- [m]"""
        ...
    @property
    def min_upper_margin(self) -> float:
        """certified bound of D+ - z [m]"""
        ...

class PathGuidance(metaclass=_pybind11_type):
    """Guidance that flies PathTracker's reference: NPFG's lateral law (Stastny & Siegwart 2019) and a
    vertical loop (stp::PathGuidance). Stateless.
    """
    def __init__(self, aircraft: AircraftParameters, options: PathGuidanceOptions = ...) -> None:
        ...
    @property
    def aircraft(self) -> AircraftParameters:
        ...
    @property
    def options(self) -> PathGuidanceOptions:
        ...
    def compute(self, state: AircraftState, update: TrackingUpdate, wind: numpy.typing.ArrayLike, ground_velocity: Optional[numpy.typing.ArrayLike] = ...) -> GuidanceOutput:
        """the command for `state` given the tracker's `update`, the steady wind (east, north, up)
        [m/s] and, when given, the measured ground velocity [m/s] (GNSS), map frame
        """
        ...

class PathGuidanceOptions(metaclass=_pybind11_type):
    """tuning of PathGuidance (NPFG lateral law, proportional altitude loop)"""
    def __init__(self, *, period: float = ..., damping: float = ..., altitude_gain: float = ...) -> None:
        ...
    @property
    def period(self) -> float:
        """P [s] > 0 of the linearised cross-track response"""
        ...
    @period.setter
    def period(self, value: float) -> None: ...
    @property
    def damping(self) -> float:
        """zeta > 0 of the cross-track response"""
        ...
    @damping.setter
    def damping(self, value: float) -> None: ...
    @property
    def altitude_gain(self) -> float:
        """k_h [1/s] > 0: climb-rate command per metre of altitude error"""
        ...
    @altitude_gain.setter
    def altitude_gain(self, value: float) -> None: ...

class PathSample(metaclass=_pybind11_type):
    """one state of a path at arc length s [m]: x, y, z [m, DEM CRS and datum], heading
    [rad from east, ccw], curvature [1/m, + left], flight_path_angle [rad], segment index
    """
    @property
    def s(self) -> float:
        ...
    @property
    def x(self) -> float:
        ...
    @property
    def y(self) -> float:
        ...
    @property
    def z(self) -> float:
        ...
    @property
    def heading(self) -> float:
        ...
    @property
    def curvature(self) -> float:
        ...
    @property
    def flight_path_angle(self) -> float:
        ...
    @property
    def segment(self) -> int:
        ...

class PathSamples(metaclass=_pybind11_type):
    """A path sampled to numpy float64 arrays of equal length: s (3D arc length [m]), x, y,
    z [m, DEM CRS and datum], heading [rad from east, ccw, in [-pi, pi)], curvature
    [1/m, + left], flight_path_angle [rad, + climbing]; segment (int64 index of the
    FlightPath segment, or None for states_at of a DubinsPath).
    """
    @property
    def s(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def y(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def z(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def heading(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def curvature(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def flight_path_angle(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def segment(self) -> Optional[numpy.typing.NDArray[numpy.int64]]:
        ...
    def __len__(self) -> int: ...

class PathTracker(metaclass=_pybind11_type):
    """The tracking reference for following a FlightPath (and then circling the goal loiter).
    update() is stateful (the progress); the other queries are not.
    """
    def __init__(self, path: FlightPath, goal: Optional[Loiter] = ..., options: PathTrackerOptions = ...) -> None:
        ...
    @property
    def path(self) -> FlightPath:
        ...
    @property
    def options(self) -> PathTrackerOptions:
        ...
    @property
    def has_goal_loiter(self) -> bool:
        ...
    @property
    def goal_loiter(self) -> Loiter:
        ...
    @property
    def min_turn_radius(self) -> Optional[float]:
        """[m] or None"""
        ...
    def closest_arc_length(self, x: float, y: float, z: float, hint: float) -> float:
        """arc length [m] of the reference point for a vehicle at (x, y, z) [m]"""
        ...
    def reference_at(self, s: float) -> TrackingReference:
        ...
    def blended_curvature_at(self, s: float) -> float:
        ...
    def track(self, x: float, y: float, z: float, hint: float) -> TrackingUpdate:
        ...
    def update(self, x: float, y: float, z: float) -> TrackingUpdate:
        """track() from the stored progress, which it then advances"""
        ...
    @property
    def progress(self) -> float:
        """[m]"""
        ...
    def set_progress(self, s: float) -> None:
        ...

class PathTrackerOptions(metaclass=_pybind11_type):
    """lengths [m] along the path (3D arc length)"""
    def __init__(self, *, airspeed: float = ..., blend_length: float = ..., forward_window: float = ..., backward_window: float = ...) -> None:
        ...
    @property
    def airspeed(self) -> float:
        """[m/s]"""
        ...
    @airspeed.setter
    def airspeed(self, value: float) -> None: ...
    @property
    def blend_length(self) -> float:
        """l_bar [m]"""
        ...
    @blend_length.setter
    def blend_length(self, value: float) -> None: ...
    @property
    def forward_window(self) -> float:
        """[m]"""
        ...
    @forward_window.setter
    def forward_window(self, value: float) -> None: ...
    @property
    def backward_window(self) -> float:
        """[m]"""
        ...
    @backward_window.setter
    def backward_window(self, value: float) -> None: ...

class PlanBudget(metaclass=_pybind11_type):
    """what a query may spend"""
    def __init__(self, seconds: float = ..., max_iterations: int = ..., stop_at_first_solution: bool = ...) -> None:
        ...
    @property
    def seconds(self) -> float:
        """wall-clock limit [s] > 0"""
        ...
    @seconds.setter
    def seconds(self, value: float) -> None: ...
    @property
    def max_iterations(self) -> int:
        """0 = no iteration limit"""
        ...
    @max_iterations.setter
    def max_iterations(self, value: int) -> None: ...
    @property
    def stop_at_first_solution(self) -> bool:
        ...
    @stop_at_first_solution.setter
    def stop_at_first_solution(self, value: bool) -> None: ...

class PlanDiagnostics(metaclass=_pybind11_type):
    """why a query went the way it did"""
    @property
    def message(self) -> str:
        ...
    @property
    def tree_states(self) -> int:
        ...
    @property
    def closest_approach(self) -> Optional[float]:
        """[m] or None"""
        ...
    @property
    def horizontal_distance(self) -> float:
        """between the centres [m]"""
        ...
    @property
    def altitude_change(self) -> float:
        """goal - start altitude [m]"""
        ...
    @property
    def direct_climb_within_limit(self) -> bool:
        ...

class PlanResult(metaclass=_pybind11_type):
    """the outcome of SafePlanner.plan"""
    @property
    def status(self) -> PlanStatus:
        ...
    @property
    def solved(self) -> bool:
        ...
    @property
    def path(self) -> FlightPath:
        """from leaving the start circle to joining the goal circle"""
        ...
    @property
    def start(self) -> Union[Loiter, DubinsState]:
        """the query's start Loiter or DubinsState"""
        ...
    @property
    def goal(self) -> Loiter:
        """the goal loiter, in the direction the path joins it"""
        ...
    @property
    def length(self) -> float:
        """[m]"""
        ...
    @property
    def time_to_first_solution(self) -> Optional[float]:
        """[s] or None"""
        ...
    @property
    def planning_time(self) -> float:
        """[s]"""
        ...
    @property
    def iterations(self) -> Optional[int]:
        """planner iterations, None when refused"""
        ...
    @property
    def improvements(self) -> int:
        ...
    @property
    def planner(self) -> str:
        ...
    @property
    def audit(self) -> AuditReport:
        ...
    @property
    def diagnostics(self) -> PlanDiagnostics:
        ...

class PlanStatus(metaclass=_pybind11_type):
    """how a planning query ended (never an exception)

    Members:

      SOLVED

      NO_SOLUTION_WITHIN_BUDGET

      INVALID_START

      INVALID_GOAL

      CANCELLED

      REJECTED_BY_AUDIT
    """
    SOLVED: ClassVar[PlanStatus]
    NO_SOLUTION_WITHIN_BUDGET: ClassVar[PlanStatus]
    INVALID_START: ClassVar[PlanStatus]
    INVALID_GOAL: ClassVar[PlanStatus]
    CANCELLED: ClassVar[PlanStatus]
    REJECTED_BY_AUDIT: ClassVar[PlanStatus]
    __members__: ClassVar[Dict[str, PlanStatus]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class PlanarWordSearch(metaclass=_pybind11_type):
    """how the planar Dubins word is chosen (same lengths)

    Members:

      CLASSIFIED

      EXHAUSTIVE
    """
    CLASSIFIED: ClassVar[PlanarWordSearch]
    EXHAUSTIVE: ClassVar[PlanarWordSearch]
    __members__: ClassVar[Dict[str, PlanarWordSearch]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class PlannedDem(metaclass=_pybind11_type):
    """the DEM a path was planned on: its name and grid"""
    def __init__(self) -> None:
        ...
    @staticmethod
    def of(file: str, geometry: GridGeometry, crs_name: str) -> PlannedDem:
        ...
    @property
    def file(self) -> str:
        ...
    @file.setter
    def file(self, value: str) -> None: ...
    @property
    def cols(self) -> int:
        ...
    @cols.setter
    def cols(self, value: int) -> None: ...
    @property
    def rows(self) -> int:
        ...
    @rows.setter
    def rows(self, value: int) -> None: ...
    @property
    def origin_x(self) -> float:
        ...
    @origin_x.setter
    def origin_x(self, value: float) -> None: ...
    @property
    def origin_y(self) -> float:
        ...
    @origin_y.setter
    def origin_y(self, value: float) -> None: ...
    @property
    def cell_size(self) -> float:
        ...
    @cell_size.setter
    def cell_size(self, value: float) -> None: ...
    @property
    def crs_name(self) -> str:
        ...
    @crs_name.setter
    def crs_name(self, value: str) -> None: ...
    def same_grid(self, geometry: GridGeometry) -> bool:
        ...

class PlannedPathRecord(metaclass=_pybind11_type):
    """everything path.json holds"""
    def __init__(self) -> None:
        ...
    @property
    def path(self) -> FlightPath:
        ...
    @path.setter
    def path(self, value: FlightPath) -> None: ...
    @property
    def start(self) -> Loiter:
        ...
    @start.setter
    def start(self, value: Loiter) -> None: ...
    @property
    def goal(self) -> Loiter:
        ...
    @goal.setter
    def goal(self, value: Loiter) -> None: ...
    @property
    def limits(self) -> DubinsAirplaneLimits:
        ...
    @limits.setter
    def limits(self, value: DubinsAirplaneLimits) -> None: ...
    @property
    def band(self) -> SurfaceParameters:
        """the SurfaceParameters the path was planned in"""
        ...
    @band.setter
    def band(self, value: SurfaceParameters) -> None: ...
    @property
    def dem(self) -> PlannedDem:
        ...
    @dem.setter
    def dem(self, value: PlannedDem) -> None: ...
    @property
    def tracking_margin(self) -> float:
        """M [m] >= 0 the path was planned with; band is the unshrunk band"""
        ...
    @tracking_margin.setter
    def tracking_margin(self, value: float) -> None: ...
    @property
    def wind_envelope(self) -> Optional[WindEnvelope]:
        """the WindEnvelope the limits were derived from, or None (of the aircraft, the time
        constants are not recorded)
        """
        ...
    @wind_envelope.setter
    def wind_envelope(self, value: Optional[WindEnvelope]) -> None: ...

class PlannerOptions(metaclass=_pybind11_type):
    """tuning of the sampling-based planner (lengths in m)"""
    def __init__(self, *, planner: str = ..., seed: int = ..., goal_bias: float = ..., range: float = ..., circle_states: int = ..., medium_altitude: MediumAltitudeMode = ..., tracking_margin: float = ..., wind_envelope: Optional[WindEnvelope] = ...) -> None:
        ...
    @property
    def planner(self) -> str:
        """"rrtstar" (default), "rrtstar-unseeded", "rrtconnect" or "rrt"
        """
        ...
    @planner.setter
    def planner(self, value: str) -> None: ...
    @property
    def seed(self) -> int:
        """same seed, map, query and iteration budget: same path"""
        ...
    @seed.setter
    def seed(self, value: int) -> None: ...
    @property
    def goal_bias(self) -> float:
        """in [0, 1]"""
        ...
    @goal_bias.setter
    def goal_bias(self, value: float) -> None: ...
    @property
    def range(self) -> float:
        """longest tree edge [m]"""
        ...
    @range.setter
    def range(self, value: float) -> None: ...
    @property
    def circle_states(self) -> int:
        """states per loiter circle, >= 1"""
        ...
    @circle_states.setter
    def circle_states(self, value: int) -> None: ...
    @property
    def medium_altitude(self) -> MediumAltitudeMode:
        """the Dubins construction for medium altitude changes that RRT* measures edges with"""
        ...
    @medium_altitude.setter
    def medium_altitude(self, value: MediumAltitudeMode) -> None: ...
    @property
    def tracking_margin(self) -> float:
        """M [m] >= 0: paths are planned and certified in the band shrunk by M (D- + M < z < D+ - M)
        and the loiters must be valid in it; the audit still measures the unshrunk band
        """
        ...
    @tracking_margin.setter
    def tracking_margin(self, value: float) -> None: ...
    @property
    def wind_envelope(self) -> Optional[WindEnvelope]:
        """a WindEnvelope, or None: with one, SafePlanner refuses Dubins limits or a map loiter radius
        less conservative than derive_wind_aware_limits(wind_envelope) (take both from it)
        """
        ...
    @wind_envelope.setter
    def wind_envelope(self, value: Optional[WindEnvelope]) -> None: ...

class RasterDescription(metaclass=_pybind11_type):
    """a raster as read_elevation_grid would read it, without its pixels"""
    @property
    def geometry(self) -> GridGeometry:
        """the whole raster, north-up"""
        ...
    @property
    def driver(self) -> str:
        """'GTiff' or 'VRT'"""
        ...
    @property
    def files(self) -> List[str]:
        """the files it reads: the file itself and, for a VRT, every VRT and raster it references"""
        ...
    @property
    def source_cell_count(self) -> int:
        """cells of the file itself, which a whole read reads (for a reprojection, the source's)"""
        ...

class SafePlanner(metaclass=_pybind11_type):
    """Plans safe paths over one SafetyMap from a start loiter (or a state on an earlier path) to a goal
    loiter. plan() releases the GIL, so other Python threads run meanwhile.
    """
    def __init__(self, map: SafetyMap, limits: DubinsAirplaneLimits = ..., options: PlannerOptions = ...) -> None:
        """Raises InvalidArgumentError for bad limits or options (a negative tracking margin, a wind envelope
        derive_wind_aware_limits refuses), a turn radius above the map's loiter radius, or, with a wind
        envelope, limits or a loiter radius less conservative than the derived ones.
        """
        ...
    @property
    def limits(self) -> DubinsAirplaneLimits:
        ...
    @property
    def options(self) -> PlannerOptions:
        ...
    @property
    def map(self) -> SafetyMap:
        """the map as given: the band the audit measures against"""
        ...
    @property
    def planning_map(self) -> SafetyMap:
        """the band paths are planned in: map shrunk by the tracking margin (map itself at 0)"""
        ...
    @property
    def wind_aware_limits(self) -> Optional[WindAwareLimits]:
        """the WindAwareLimits derived from options.wind_envelope, or None without one"""
        ...
    def make_loiter(self, x: float, y: float, direction: LoiterDirection = ...) -> Loiter:
        """the safe loiter about the cell centre containing (x, y) [m] at the loiter altitude;
        raises LoiterPlacementError (with reason and nearest_valid)
        """
        ...
    @overload
    def plan(self, start: Loiter, goal: Loiter, budget: PlanBudget = ..., *, on_improved_solution: Optional[Callable[[FlightPath, float], object]] = ..., cancellation: Optional[CancellationToken] = ...) -> PlanResult:
        """Plans from a start loiter to a goal loiter (either direction may be joined).
        on_improved_solution(path: FlightPath, length: float) is called (on the planning thread, with the
        GIL) for every shorter audited path; an exception it raises cancels the query and is raised from
        plan(). Ctrl-C (KeyboardInterrupt) cancels the query too. The GIL is released while planning.
        """
        ...
    @overload
    def plan(self, start: DubinsState, goal: Loiter, budget: PlanBudget = ..., *, on_improved_solution: Optional[Callable[[FlightPath, float], object]] = ..., cancellation: Optional[CancellationToken] = ...) -> PlanResult:
        """Replans from a state part-way along a flown path (inside the band) to a goal loiter."""
        ...
    @staticmethod
    def available_planners() -> List[str]:
        ...

class SafetyMap(metaclass=_pybind11_type):
    """The terrain safety layers of one DEM: D- / D+ (minimum / maximum clearance surfaces), the loiter
    floor H- and ceiling H+ for the loiter radius, the valid loiter mask (H+ > H-) and the loiter
    altitude (H+ + H-) / 2. Heights [m] in the DEM's datum, on the DEM's grid; NaN = unknown. Immutable;
    building it releases the GIL.
    """
    @overload
    def __init__(self, dem: ElevationGrid, parameters: SurfaceParameters = ...) -> None:
        ...
    @overload
    def __init__(self, terrain: TerrainEnvelope, parameters: SurfaceParameters = ...) -> None:
        """The layers of a terrain known between two bounds (read_reprojected_elevation): D- and H- from
        terrain.upper, D+ and H+ from terrain.lower, so that the band never reaches below the floor or
        above the ceiling of any ground between them.
        """
        ...
    @property
    def parameters(self) -> SurfaceParameters:
        ...
    @property
    def geometry(self) -> GridGeometry:
        ...
    @property
    def min_surface_layer(self) -> numpy.typing.NDArray[numpy.float32]:
        """D- [m], read-only float32 (rows, cols), NaN where unknown"""
        ...
    @property
    def max_surface_layer(self) -> numpy.typing.NDArray[numpy.float32]:
        """D+ [m], read-only float32 (rows, cols)"""
        ...
    @property
    def loiter_floor_layer(self) -> numpy.typing.NDArray[numpy.float32]:
        """H- [m]: the lowest altitude of a safe loiter circle about each cell centre"""
        ...
    @property
    def loiter_ceiling_layer(self) -> numpy.typing.NDArray[numpy.float32]:
        """H+ [m]: the highest altitude of a safe loiter circle about each cell centre"""
        ...
    @property
    def loiter_altitude_layer(self) -> numpy.typing.NDArray[numpy.float32]:
        """(H+ + H-) / 2 [m] at valid loiter centres, NaN elsewhere"""
        ...
    @property
    def valid_loiter_mask(self) -> numpy.typing.NDArray[numpy.uint8]:
        """uint8 (rows, cols): 1 at valid loiter centres, else 0"""
        ...
    @property
    def valid_loiter_count(self) -> int:
        ...
    @property
    def valid_loiter_share(self) -> float:
        """in [0, 1]"""
        ...
    def is_valid_loiter_centre(self, x: float, y: float) -> bool:
        """whether a loiter circle about the centre of the cell containing (x, y) [m] is safe"""
        ...
    def valid_loiter_cell_at(self, x: float, y: float) -> Optional[Tuple[int, int]]:
        """(col, row) of the cell containing (x, y) if it is a valid centre, else None"""
        ...
    def loiter_altitude(self, x: float, y: float) -> float:
        """loiter altitude [m] about the cell containing (x, y); raises OffMapError or InvalidArgumentError"""
        ...
    def nearest_valid_loiter_cell(self, x: float, y: float) -> Optional[Tuple[int, int]]:
        """(col, row) of the valid centre nearest to (x, y) [m], None if none"""
        ...
    def min_surface(self, x: float, y: float) -> float:
        """bilinear D- at (x, y) [m]; raises OffMapError or NodataError"""
        ...
    def max_surface(self, x: float, y: float) -> float:
        """bilinear D+ at (x, y) [m]; raises OffMapError or NodataError"""
        ...
    def min_surface_at(self, x: numpy.typing.ArrayLike, y: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """D- [m] at every (x[i], y[i]) [m] of two arrays, NaN where unknown or off the map"""
        ...
    def max_surface_at(self, x: numpy.typing.ArrayLike, y: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """D+ [m] at every (x[i], y[i]) [m] of two arrays, NaN where unknown or off the map"""
        ...
    def shrunk_by(self, margin: float) -> SafetyMap:
        """the map with its band shrunk by margin [m] >= 0 (D- + M, D+ - M, H- + M, H+ - M, rounded towards
        the inside), the mask and loiter altitudes following; raises InvalidArgumentError for a bad margin
        """
        ...
    def try_min_surface(self, x: float, y: float) -> Optional[float]:
        """D- [m] or None"""
        ...
    def try_max_surface(self, x: float, y: float) -> Optional[float]:
        """D+ [m] or None"""
        ...

class SurfaceParameters(metaclass=_pybind11_type):
    """parameters of the terrain safety layers (lengths in m)"""
    def __init__(self, *, min_clearance: float = ..., max_clearance: float = ..., loiter_radius: float = ..., map_edge: MapEdge = ..., terrain: TerrainModel = ..., loiter_test: LoiterTest = ..., threads: int = ...) -> None:
        ...
    @property
    def min_clearance(self) -> float:
        """d_min [m] > 0"""
        ...
    @min_clearance.setter
    def min_clearance(self, value: float) -> None: ...
    @property
    def max_clearance(self) -> float:
        """d_max [m] > d_min"""
        ...
    @max_clearance.setter
    def max_clearance(self, value: float) -> None: ...
    @property
    def loiter_radius(self) -> float:
        """R [m] > 0"""
        ...
    @loiter_radius.setter
    def loiter_radius(self, value: float) -> None: ...
    @property
    def map_edge(self) -> MapEdge:
        ...
    @map_edge.setter
    def map_edge(self, value: MapEdge) -> None: ...
    @property
    def terrain(self) -> TerrainModel:
        ...
    @terrain.setter
    def terrain(self, value: TerrainModel) -> None: ...
    @property
    def loiter_test(self) -> LoiterTest:
        ...
    @loiter_test.setter
    def loiter_test(self, value: LoiterTest) -> None: ...
    @property
    def threads(self) -> int:
        """worker threads for the layers, in [1, 256]"""
        ...
    @threads.setter
    def threads(self, value: int) -> None: ...
    def validate(self) -> None:
        """raises InvalidArgumentError out of the domain"""
        ...

class TerrainEnvelope(metaclass=_pybind11_type):
    """Two terrains on one grid that enclose the ground: the bilinear terrain through
    `upper` lies at or above it everywhere, the one through `lower` at or below it
    (what a conservative reprojection gives; SafetyMap(terrain) uses both).
    """
    def __init__(self, upper: ElevationGrid, lower: ElevationGrid) -> None:
        """Raises InvalidArgumentError when the two grids differ in origin, cell size, size or CRS"""
        ...
    @property
    def upper(self) -> ElevationGrid:
        """heights [m] at or above the ground about each cell centre"""
        ...
    @property
    def lower(self) -> ElevationGrid:
        """heights [m] at or below it, on the same grid"""
        ...
    @property
    def geometry(self) -> GridGeometry:
        ...

class TerrainModel(metaclass=_pybind11_type):
    """which terrain the clearances are measured against

    Members:

      SAMPLES : the cell-centre samples (the paper's)

      BILINEAR : the interpolated ground between samples (default)
    """
    SAMPLES: ClassVar[TerrainModel]
    BILINEAR: ClassVar[TerrainModel]
    __members__: ClassVar[Dict[str, TerrainModel]]
    def __init__(self, value: int) -> None: ...
    @property
    def value(self) -> int: ...
    @property
    def name(self) -> str: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...

class TrackingReference(metaclass=_pybind11_type):
    """r = [p, v, kappa] (paper Sec. VII-B) in the map frame: position p [m], unit tangent,
    velocity v = airspeed * tangent [m/s], blended curvature kappa [1/m, + left]
    """
    @property
    def arc_length(self) -> float:
        """[m]"""
        ...
    @property
    def segment(self) -> int:
        ...
    @property
    def on_goal_loiter(self) -> bool:
        ...
    @property
    def at_path_end(self) -> bool:
        ...
    @property
    def position(self) -> List[float]:
        ...
    @property
    def tangent(self) -> List[float]:
        ...
    @property
    def velocity(self) -> List[float]:
        ...
    @property
    def heading(self) -> float:
        """[rad]"""
        ...
    @property
    def flight_path_angle(self) -> float:
        """[rad]"""
        ...
    @property
    def curvature(self) -> float:
        """blended, the feed-forward to send [1/m]"""
        ...
    @property
    def segment_curvature(self) -> float:
        """unblended [1/m]"""
        ...

class TrackingUpdate(metaclass=_pybind11_type):
    """the reference and the vehicle's offsets from it [m]"""
    @property
    def reference(self) -> TrackingReference:
        ...
    @property
    def cross_track_error(self) -> float:
        """+ left of the tangent"""
        ...
    @property
    def along_track_error(self) -> float:
        """+ ahead"""
        ...
    @property
    def altitude_error(self) -> float:
        """+ above the path"""
        ...

class VValley(metaclass=_pybind11_type):
    """h = floor_height + tan(side_slope) * distance to the axis [m; rad]"""
    def __init__(self, floor_height: float = ..., side_slope: float = ..., axis_heading: float = ...) -> None:
        ...
    @property
    def floor_height(self) -> float:
        ...
    @floor_height.setter
    def floor_height(self, value: float) -> None: ...
    @property
    def side_slope(self) -> float:
        ...
    @side_slope.setter
    def side_slope(self, value: float) -> None: ...
    @property
    def axis_heading(self) -> float:
        ...
    @axis_heading.setter
    def axis_heading(self, value: float) -> None: ...

class VerticalStep(metaclass=_pybind11_type):
    """low_height west of dx = step_offset, high_height from it east [m]"""
    def __init__(self, low_height: float = ..., high_height: float = ..., step_offset: float = ...) -> None:
        ...
    @property
    def low_height(self) -> float:
        ...
    @low_height.setter
    def low_height(self, value: float) -> None: ...
    @property
    def high_height(self) -> float:
        ...
    @high_height.setter
    def high_height(self, value: float) -> None: ...
    @property
    def step_offset(self) -> float:
        ...
    @step_offset.setter
    def step_offset(self, value: float) -> None: ...

class WindAwareLimits(metaclass=_pybind11_type):
    """Ground-frame limits an aircraft at airspeed V holds in every steady wind up to W from any direction
    (stp::deriveWindAwareLimits): turn radius (V + W)^2 / (g tan(bank)), ground climb / descent angles
    atan(V sin(gamma_a) / (V cos(gamma_a) + W)), for the aircraft less its control reserve.
    """
    @property
    def envelope(self) -> WindEnvelope:
        """the inputs"""
        ...
    @property
    def limits(self) -> DubinsAirplaneLimits:
        """Dubins limits: turn_radius [m], max_climb_angle and max_descent_angle [rad], ground frame"""
        ...
    @property
    def loiter_radius(self) -> float:
        """[m] the safety layers' loiter radius (SurfaceParameters.loiter_radius)"""
        ...
    @property
    def max_ground_speed(self) -> float:
        """V + W [m/s]"""
        ...

class WindEnvelope(metaclass=_pybind11_type):
    """What wind-aware limits are derived from: the aircraft (its airspeed, bank limit and air-relative
    climb and descent angles; not its time constants), the strongest steady horizontal wind
    max_wind_speed W [m/s] from any direction every path must be flyable in, and control_reserve r in
    [0, 1), the share of tan(bank limit) and of the climb and sink rates left to guidance.
    """
    def __init__(self, *, aircraft: AircraftParameters = ..., max_wind_speed: float = ..., control_reserve: float = ...) -> None:
        ...
    @property
    def aircraft(self) -> AircraftParameters:
        ...
    @aircraft.setter
    def aircraft(self, value: AircraftParameters) -> None: ...
    @property
    def max_wind_speed(self) -> float:
        """W [m/s], 0 <= W < V cos(steeper air-relative angle)"""
        ...
    @max_wind_speed.setter
    def max_wind_speed(self, value: float) -> None: ...
    @property
    def control_reserve(self) -> float:
        """r in [0, 1)"""
        ...
    @control_reserve.setter
    def control_reserve(self, value: float) -> None: ...
    def planned_aircraft(self) -> AircraftParameters:
        """the aircraft the limits are derived for: (1 - r) of the tan(bank limit) and of the climb and
        sink rates (sin of the angles); this one at r = 0
        """
        ...

class WindModel(metaclass=_pybind11_type):
    """the wind over time, deterministic for its seed: velocity() now, advance(dt) to move on"""
    def __init__(self, parameters: WindParameters) -> None:
        ...
    @property
    def parameters(self) -> WindParameters:
        ...
    @property
    def time(self) -> float:
        """[s] advanced so far"""
        ...
    def steady(self) -> numpy.typing.NDArray[numpy.float64]:
        """the steady part (east, north, up) [m/s]"""
        ...
    def gust(self) -> numpy.typing.NDArray[numpy.float64]:
        """the gusts now [m/s], per axis"""
        ...
    def velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """the air's velocity over the ground now [m/s]: steady() + gust()"""
        ...
    def advance(self, dt: float) -> None:
        """moves the wind on by dt [s] > 0"""
        ...

class WindParameters(metaclass=_pybind11_type):
    """the air's velocity over the ground [m/s], map frame, pointing where it blows TOWARDS:
    a steady horizontal wind (2 values), a steady vertical one, seeded gusts
    """
    def __init__(self) -> None:
        ...
    @property
    def horizontal(self) -> numpy.typing.NDArray[numpy.float64]:
        """(east, north) [m/s]"""
        ...
    @horizontal.setter
    def horizontal(self, value: numpy.typing.NDArray[numpy.float64]) -> None: ...
    @property
    def vertical(self) -> float:
        """[m/s], + up"""
        ...
    @vertical.setter
    def vertical(self, value: float) -> None: ...
    @property
    def horizontal_gusts(self) -> GustParameters:
        ...
    @horizontal_gusts.setter
    def horizontal_gusts(self, value: GustParameters) -> None: ...
    @property
    def vertical_gusts(self) -> GustParameters:
        ...
    @vertical_gusts.setter
    def vertical_gusts(self, value: GustParameters) -> None: ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, value: int) -> None: ...
    def validate(self) -> None:
        ...

def audit_flight_in_band(band: SafetyMap, log: FlightLog) -> FlightBandReport:
    """checks every logged position against the band (z strictly between D- and D+)"""
    ...

def band_safe_waypoints(path: FlightPath, map: SafetyMap, tolerance: float = ...) -> MissionWaypoints:
    """waypoints within `tolerance` m (3D) of the path whose chords are certified inside the band"""
    ...

def chord_waypoints(path: FlightPath, tolerance: float) -> List[PathSample]:
    """waypoints within `tolerance` m (3D) of the path's own segments (no band check)"""
    ...

def crs_wkt_from_definition(definition: str) -> str:
    """WKT of e.g. "EPSG:2056"
    """
    ...

def derive_wind_aware_limits(envelope: WindEnvelope) -> WindAwareLimits:
    """The wind-aware limits of an envelope; raises InvalidArgumentError for an invalid aircraft, a
    negative or non-finite wind bound, a wind bound at or above the airspeed (or above V cos(gamma_a)),
    or a control reserve outside [0, 1).
    """
    ...

def describe_elevation_raster(path: str, *, allow_missing_crs: bool = ..., max_raster_cells: int = ..., allowed_drivers: List[str] = ..., allow_vrt: bool = ...) -> RasterDescription:
    """Opens `path` under read_elevation_grid's rules and describes it without reading a pixel
    (stp::describeElevationRaster): the size and georeference of a mosaic too large to read whole.
    Raises as read_elevation_grid does.
    """
    ...

def flight_csv(log: FlightLog, band: SafetyMap) -> str:
    """the flight as stp simulate's flight.csv, with the margins to `band`"""
    ...

def heading_from_yaw(yaw: float) -> float:
    """compass yaw [rad] to heading [rad]"""
    ...

def make_terrain(geometry: GridGeometry, shape: Union[FlatTerrain, InclinedPlane, Cone, VValley, VerticalStep, AlpineTerrain]) -> ElevationGrid:
    """samples a shape at every cell centre of `geometry` (float32)"""
    ...

def mavlink_waypoint_list(mission: MissionDescription, transform: GeodeticTransform) -> str:
    """the mission as a QGC WPL 110 list"""
    ...

def nearest_valid_loiter(map: SafetyMap, x: float, y: float, direction: LoiterDirection = ...) -> Optional[Loiter]:
    """the valid loiter whose centre is nearest to (x, y) [m], or None when the map has none"""
    ...

def normalize_heading(angle: float) -> float:
    """any finite angle [rad] into [-pi, pi)"""
    ...

def parse_path_json(text: str, source: str = ...) -> PlannedPathRecord:
    """reads path.json text; raises UnsupportedFormatError naming the field"""
    ...

def path_csv(path: FlightPath, step: float = ...) -> str:
    """CSV s,x,y,z,heading,curvature,flight_path_angle,segment every `step` m (DEM CRS and heights)"""
    ...

def path_geojson(mission: MissionDescription, transform: GeodeticTransform, step: float = ...) -> str:
    """RFC 7946 GeoJSON (WGS 84)"""
    ...

def path_json(record: PlannedPathRecord) -> str:
    """the record as path.json text (doubles read back exactly)"""
    ...

def path_kml(mission: MissionDescription, transform: GeodeticTransform, step: float = ...) -> str:
    """KML 2.2, altitudeMode absolute"""
    ...

def place_loiter(map: SafetyMap, x: float, y: float, direction: LoiterDirection = ...) -> Loiter:
    """the safe loiter about the cell centre containing (x, y) [m]; raises LoiterPlacementError"""
    ...

def qgc_plan(mission: MissionDescription, transform: GeodeticTransform) -> str:
    """QGroundControl plan (JSON) of the mission's waypoints"""
    ...

def raster_window(raster: GridGeometry, box: Tuple[float, float, float, float]) -> GridGeometry:
    """The cells of `raster` that box=(min_x, min_y, max_x, max_y) [m] touches, snapped outward to whole
    cells and clipped (stp::rasterWindow): the grid read_elevation_grid(window=box) returns.
    Raises InvalidArgumentError for a degenerate box, OffMapError when it misses the raster.
    """
    ...

def read_elevation_grid(path: str, *, allow_missing_crs: bool = ..., max_cells: int = ..., max_raster_cells: int = ..., min_plausible_height: float = ..., max_plausible_height: float = ..., allowed_drivers: List[str] = ..., allow_vrt: bool = ..., window: Optional[Tuple[float, float, float, float]] = ..., accept_all_unknown: bool = ...) -> ElevationGrid:
    """Reads a one-band elevation GeoTIFF [m] in a projected or local metric CRS (stp::readElevationGrid).
    window=(min_x, min_y, max_x, max_y) [m, the raster's CRS] reads only the cells it touches (the
    same cells and values as a whole read); allow_vrt=True also opens a VRT mosaic of local tiles
    (its sources are checked first); accept_all_unknown=True returns a read without any known
    height as unknown cells instead of raising NodataError. max_cells caps the cells read (the
    window's), max_raster_cells the raster's declared size.
    Raises IoError, UnsupportedFormatError, GeoreferenceError, ResourceLimitError, NodataError,
    InvalidArgumentError (a degenerate window) or OffMapError (a window off the raster).
    """
    ...

def read_path_file(file: str) -> PlannedPathRecord:
    """reads path.json; raises IoError, ResourceLimitError or UnsupportedFormatError"""
    ...

def read_reprojected_elevation(path: str, *, target_crs: str = ..., resolution: float, max_cells: int = ..., max_raster_cells: int = ..., allow_vrt: bool = ..., window: Optional[Tuple[float, float, float, float]] = ..., accept_all_unknown: bool = ...) -> TerrainEnvelope:
    """Reads a DEM in any CRS (a geographic one such as SRTM or Copernicus GLO-30 included) onto a grid of
    square cells of `resolution` m in target_crs ('auto': the UTM zone of the raster's centre, or any
    metric CRS), conservatively (stp::readReprojectedElevation): `upper` holds the max, `lower` the min
    of the source samples of every source patch the square of two cells about a centre meets. A window
    is in the target CRS. Raises as read_elevation_grid does, InvalidArgumentError for a resolution
    that is not > 0 and GeoreferenceError for a target CRS that is unknown or not metric.
    """
    ...

def simulate_flight(path: FlightPath, goal: Loiter, aircraft: AircraftParameters = ..., wind: WindParameters = ..., options: FlightSimulationOptions = ...) -> FlightLog:
    """Flies `path` and then the goal loiter in closed loop (NPFG guidance, a point-mass fixed-wing model)
    in the wind; deterministic for the wind's seed. Releases the GIL.
    """
    ...

def steady_wind_with_gusts(steady: numpy.typing.ArrayLike, gust_sigma: float, seed: int) -> WindParameters:
    """a steady wind (east, north) [m/s] with Dryden-like gusts of horizontal sigma [m/s] (what stp simulate flies)"""
    ...

def terrain_height(shape: Union[FlatTerrain, InclinedPlane, Cone, VValley, VerticalStep, AlpineTerrain], dx: float, dy: float) -> float:
    """height [m] of a shape at offset (dx east, dy north) [m] from the grid centre"""
    ...

def utm_zone_crs(longitude: float, latitude: float) -> str:
    """The UTM zone CRS ('EPSG:326zz' north, 'EPSG:327zz' south) of a WGS 84 point [deg]: what
    target_crs='auto' picks for a raster's centre. Raises InvalidArgumentError off the globe.
    """
    ...

def wind_blowing_towards(speed: float, heading: float) -> numpy.typing.NDArray[numpy.float64]:
    """(east, north) [m/s] of a wind blowing towards `heading` [rad from east, ccw]"""
    ...

def wind_coming_from(speed: float, heading: float) -> numpy.typing.NDArray[numpy.float64]:
    """(east, north) [m/s] of a wind coming from `heading` [rad from east, ccw]; for a compass bearing
    use heading_from_yaw(bearing)
    """
    ...

def write_geotiff(dem: ElevationGrid, path: str, options: GeoTiffWriteOptions = ...) -> None:
    """writes the heights as a float32 GeoTIFF with the grid's georeference and CRS (NaN tagged nodata);
    read_elevation_grid reads it back bit for bit. Raises InvalidArgumentError or IoError
    """
    ...

def write_path_file(file: str, record: PlannedPathRecord) -> None:
    """writes path_json(record) to `file`; raises IoError"""
    ...

def write_safety_layers(map: SafetyMap, folder: str, threads: int = ..., file: GeoTiffWriteOptions = ...) -> List[str]:
    """Writes the layers into `folder` as the GeoTIFFs of `stp surfaces` (min_surface.tif, max_surface.tif,
    loiter_floor.tif, loiter_ceiling.tif, loiter_altitude.tif, valid_loiter.tif; by default ZSTD level 1,
    horizontal predictor: GeoTiffWriteOptions() for DEFLATE) with `threads` files at once, and returns
    their paths. The pixels read back bit for bit. Raises InvalidArgumentError or IoError
    """
    ...

def write_text_file(path: str, text: str) -> None:
    """writes text to a file (replacing it); raises IoError"""
    ...

def yaw_from_heading(heading: float) -> float:
    """heading [rad from east, ccw] to compass yaw [rad from north, clockwise] in [0, 2 pi)"""
    ...
