"""ElevationGrid, GridGeometry, read_elevation_grid and the synthetic terrains."""

import gc
import math
from typing import List, Union

import numpy as np
import pytest

import safe_terrain_planner as stp


def demo_geometry(crs_wkt=""):
    return stp.GridGeometry(2600000.0, 1200000.0, 10.0, 500, 500, crs_wkt)


def test_geometry_conventions():
    g = stp.GridGeometry(100.0, 500.0, 10.0, 4, 3)
    assert (g.origin_x, g.origin_y, g.cell_size, g.cols, g.rows) == (100.0, 500.0, 10.0, 4, 3)
    assert g.shape == (3, 4)
    assert g.bounds == (100.0, 470.0, 140.0, 500.0)
    assert (g.centre_x, g.centre_y) == (120.0, 485.0)
    assert g.cell_centre(0, 0) == (105.0, 495.0)  # the north-west cell
    assert g.cell_centre(3, 2) == (135.0, 475.0)
    assert g.cell_at(105.0, 495.0) == (0, 0)
    assert g.cell_at(139.0, 471.0) == (3, 2)
    assert g.cell_at(99.0, 495.0) is None
    assert g.contains(140.0, 470.0) and not g.contains(140.1, 470.0)
    assert g == stp.GridGeometry(100.0, 500.0, 10.0, 4, 3)
    assert g != stp.GridGeometry(100.0, 500.0, 10.0, 4, 4)
    with pytest.raises(stp.InvalidArgumentError):
        stp.GridGeometry(0.0, 0.0, -1.0, 4, 3)


def test_demo_dem_reads_as_the_terrain_it_was_generated_from(demo_dem_path):
    # data/README.md: stp synth alpine --seed 7 on this grid wrote the file; the reader (GDAL) and the
    # generator (in memory) are separate code paths and must agree bit for bit.
    dem = stp.read_elevation_grid(demo_dem_path)
    g = dem.geometry
    assert (g.origin_x, g.origin_y, g.cell_size, g.cols, g.rows) == (2600000.0, 1200000.0, 10.0, 500, 500)
    assert "LV95" in g.crs_wkt
    synthetic = stp.make_terrain(demo_geometry(g.crs_wkt), stp.AlpineTerrain(seed=7))
    assert dem.heights.dtype == np.float32 and dem.heights.shape == (500, 500)
    assert np.array_equal(dem.heights.view(np.uint32), synthetic.heights.view(np.uint32))
    assert dem.stats.valid_cells == 250000 and dem.stats.nodata_cells == 0
    assert dem.stats.min_height == float(dem.heights.min())
    assert dem.stats.max_height == float(dem.heights.max())
    assert 1445.0 < dem.stats.min_height < dem.stats.max_height < 2616.0


def test_heights_are_a_read_only_view_that_keeps_the_grid_alive():
    dem = stp.make_terrain(stp.GridGeometry(0.0, 100.0, 10.0, 10, 10), stp.Cone())
    a = dem.heights
    b = dem.heights
    assert a.ctypes.data == b.ctypes.data  # the same memory each time: no copy
    assert not a.flags.writeable and a.flags.c_contiguous
    with pytest.raises(ValueError):
        a[0, 0] = 0.0
    expected = a.copy()
    del dem, b
    gc.collect()
    assert np.array_equal(a, expected)  # the array holds the grid


def test_bilinear_height_and_cell_queries():
    g = stp.GridGeometry(0.0, 30.0, 10.0, 3, 3)
    heights = np.array([[1, 2, 3], [4, 5, 6], [7, 8, np.nan]], dtype=np.float32)
    dem = stp.ElevationGrid(heights, g)
    assert dem.stats.valid_cells == 8 and dem.stats.nodata_cells == 1
    assert isinstance(dem.stats, stp.ElevationStats) and dem.stats.nodata_share == 1.0 / 9.0
    assert dem.height_at(1, 0) == 2.0
    assert dem.height(5.0, 25.0) == 1.0  # a cell centre
    # Half way between the centres of (0, 0) and (1, 1): the mean of the four samples.
    assert dem.height(10.0, 20.0) == pytest.approx((1 + 2 + 4 + 5) / 4.0, abs=1e-12)
    assert dem.has_data(1, 1) and not dem.has_data(2, 2)
    assert dem.try_height(29.0, 1.0) is None  # next to the unknown cell
    assert dem.try_height(-1.0, 1.0) is None
    with pytest.raises(stp.NodataError):
        dem.height(29.0, 1.0)
    at_points = dem.height_at_points([5.0, 10.0, 29.0, -1.0], [25.0, 20.0, 1.0, 1.0])
    assert np.array_equal(at_points, [1.0, dem.height(10.0, 20.0), np.nan, np.nan], equal_nan=True)
    with pytest.raises(stp.NodataError):
        dem.height_at(2, 2)
    with pytest.raises(stp.OffMapError):
        dem.height(-1.0, 1.0)
    with pytest.raises(stp.OffMapError):
        dem.height_at(3, 0)


def test_grid_from_an_array_checks_its_shape_and_values():
    g = stp.GridGeometry(0.0, 30.0, 10.0, 3, 2)
    with pytest.raises(stp.InvalidArgumentError, match="do not match"):
        stp.ElevationGrid(np.zeros((3, 2)), g)
    with pytest.raises(stp.InvalidArgumentError, match="infinite height"):
        stp.ElevationGrid(np.array([[1, 2, np.inf], [1, 2, 3]]), g)
    dem = stp.ElevationGrid(np.arange(6.0).reshape(2, 3), g)  # float64 is converted to float32
    assert dem.heights.dtype == np.float32 and dem.heights[1, 2] == 5.0


def test_synthetic_terrains_are_their_height_functions():
    g = stp.GridGeometry(0.0, 400.0, 10.0, 40, 40)
    shapes: List[Union[stp.FlatTerrain, stp.InclinedPlane, stp.Cone, stp.VValley, stp.VerticalStep,
                       stp.AlpineTerrain]] = [
        stp.FlatTerrain(height=750.0),
        stp.InclinedPlane(height_at_centre=900.0, slope=math.radians(25.0), uphill_heading=0.3),
        stp.Cone(base_height=1000.0, peak_height=1300.0, slope=math.radians(35.0)),
        stp.VValley(floor_height=500.0, side_slope=math.radians(30.0), axis_heading=1.0),
        stp.VerticalStep(low_height=100.0, high_height=300.0, step_offset=25.0),
        stp.AlpineTerrain(seed=3, valley_floor_height=1200.0, relief=800.0),
    ]
    cols = np.arange(40)
    xs = (cols + 0.5) * 10.0 - g.centre_x
    ys = 400.0 - (cols + 0.5) * 10.0 - g.centre_y
    for shape in shapes:
        dem = stp.make_terrain(g, shape)
        expected = np.array([[stp.terrain_height(shape, dx, dy) for dx in xs] for dy in ys], dtype=np.float32)
        assert np.array_equal(dem.heights, expected), type(shape).__name__
    # The analytic plane: h = h0 + tan(slope) * (offset along the uphill heading).
    plane = shapes[1]
    dx, dy = 120.0, -45.0
    along = dx * math.cos(0.3) + dy * math.sin(0.3)
    assert stp.terrain_height(plane, dx, dy) == pytest.approx(900.0 + math.tan(math.radians(25.0)) * along, abs=1e-9)
    assert stp.terrain_height(stp.FlatTerrain(), 1.0, 2.0) == 1000.0
    with pytest.raises(stp.InvalidArgumentError):
        stp.terrain_height(stp.InclinedPlane(slope=2.0), 0.0, 0.0)


def test_read_options_are_passed_on(demo_dem_path):
    with pytest.raises(stp.ResourceLimitError):
        stp.read_elevation_grid(demo_dem_path, max_cells=1000)
    with pytest.raises(stp.NodataError):
        stp.read_elevation_grid(demo_dem_path, max_plausible_height=2000.0)
    with pytest.raises(stp.UnsupportedFormatError):
        stp.read_elevation_grid(demo_dem_path, allowed_drivers=["PNG"])


def test_a_window_reads_the_same_cells_as_a_whole_read(demo_dem_path):
    whole = stp.read_elevation_grid(demo_dem_path)
    g = whole.geometry
    # A box whose edges fall inside cells: widened outward to whole cells.
    box = (g.origin_x + 1234.5, g.origin_y - 2345.5, g.origin_x + 2001.0, g.origin_y - 1500.2)
    window = stp.read_elevation_grid(demo_dem_path, window=box)
    expected = stp.raster_window(g, box)
    assert window.geometry == expected
    col0 = round((expected.origin_x - g.origin_x) / g.cell_size)
    row0 = round((g.origin_y - expected.origin_y) / g.cell_size)
    c = g.cell_size
    assert (col0, row0) == (math.floor(1234.5 / c), math.floor(1500.2 / c))
    assert (col0 + expected.cols, row0 + expected.rows) == (math.ceil(2001.0 / c), math.ceil(2345.5 / c))
    crop = whole.heights[row0:row0 + expected.rows, col0:col0 + expected.cols]
    assert np.array_equal(window.heights, crop)
    with pytest.raises(stp.OffMapError):
        stp.read_elevation_grid(demo_dem_path, window=(0.0, 0.0, 10.0, 10.0))
    with pytest.raises(stp.InvalidArgumentError):
        stp.read_elevation_grid(demo_dem_path, window=(g.origin_x + 10.0, g.origin_y - 10.0,
                                                       g.origin_x + 10.0, g.origin_y - 5.0))


def test_a_vrt_mosaic_is_read_only_when_allowed(stp_cli, out_dir):
    vrt = out_dir / "mosaic" / "alps.vrt"
    vrt.parent.mkdir(exist_ok=True)
    stp_cli("synth", "alpine", "--cols", 90, "--rows", 70, "--tile-size", 32, "--out", vrt)
    whole = out_dir / "mosaic" / "alps.tif"
    stp_cli("synth", "alpine", "--cols", 90, "--rows", 70, "--out", whole)
    with pytest.raises(stp.UnsupportedFormatError):
        stp.read_elevation_grid(str(vrt))
    described = stp.describe_elevation_raster(str(vrt), allow_vrt=True)
    assert isinstance(described, stp.RasterDescription)
    assert described.driver == "VRT"
    assert (described.geometry.cols, described.geometry.rows) == (90, 70)
    assert described.source_cell_count == 90 * 70
    assert len(described.files) == 1 + 9  # the VRT and its 3 x 3 tiles
    mosaic = stp.read_elevation_grid(str(vrt), allow_vrt=True)
    assert mosaic.geometry == described.geometry
    assert np.array_equal(mosaic.heights, stp.read_elevation_grid(str(whole)).heights)
    with pytest.raises(stp.ResourceLimitError):
        stp.describe_elevation_raster(str(vrt), allow_vrt=True, max_raster_cells=1000)
