"""SafetyMap: every layer bit for bit against the GeoTIFFs `stp surfaces` writes, and the point queries."""

import math

import numpy as np
import pytest

import safe_terrain_planner as stp

LAYERS = [
    ("min_surface.tif", "min_surface_layer"),
    ("max_surface.tif", "max_surface_layer"),
    ("loiter_floor.tif", "loiter_floor_layer"),
    ("loiter_ceiling.tif", "loiter_ceiling_layer"),
    ("loiter_altitude.tif", "loiter_altitude_layer"),
]


def same_bits(a, b):
    """Equal float32 arrays bit for bit (NaN in the same places)."""
    return a.shape == b.shape and np.array_equal(np.asarray(a).view(np.uint32), np.asarray(b).view(np.uint32))


def read_layer(path):
    # The files carry the DEM's CRS; the mask holds 0 and 1, which the elevation reader takes as heights.
    return stp.read_elevation_grid(str(path), min_plausible_height=-1.0).heights


@pytest.mark.parametrize(
    "cli_args, parameters",
    [
        ([], stp.SurfaceParameters()),
        (
            ["--min-clearance", 40, "--max-clearance", 150, "--loiter-radius", 80, "--map-edge", "ignore",
             "--terrain", "samples", "--loiter-test", "disk"],
            stp.SurfaceParameters(min_clearance=40.0, max_clearance=150.0, loiter_radius=80.0,
                                  map_edge=stp.MapEdge.IGNORE, terrain=stp.TerrainModel.SAMPLES,
                                  loiter_test=stp.LoiterTest.DISK, threads=2),
        ),
    ],
    ids=["defaults", "paper-mode"],
)
def test_layers_equal_those_of_stp_surfaces_bit_for_bit(demo_dem_path, stp_cli, out_dir, cli_args, parameters):
    folder = out_dir / ("surfaces_" + ("defaults" if not cli_args else "paper"))
    stp_cli("surfaces", demo_dem_path, "--out", folder, *cli_args)
    band = stp.SafetyMap(stp.read_elevation_grid(demo_dem_path), parameters)
    for file, layer in LAYERS:
        mine = getattr(band, layer)
        assert mine.dtype == np.float32 and mine.shape == (500, 500) and not mine.flags.writeable
        assert same_bits(mine, read_layer(folder / file)), layer
    mask = band.valid_loiter_mask
    assert mask.dtype == np.uint8
    assert np.array_equal(mask.astype(np.float32), read_layer(folder / "valid_loiter.tif"))
    assert band.valid_loiter_count == int(mask.sum()) > 0
    assert band.valid_loiter_share == pytest.approx(mask.mean(), abs=1e-15)
    # The loiter altitude is (H+ + H-) / 2 where valid, NaN elsewhere.
    valid = mask == 1
    assert np.all(np.isnan(band.loiter_altitude_layer[~valid]))
    assert np.all(band.loiter_ceiling_layer[valid] > band.loiter_floor_layer[valid])


@pytest.fixture(scope="module")
def demo_band(demo_dem_path):
    return stp.SafetyMap(stp.read_elevation_grid(demo_dem_path))


def test_point_queries_agree_with_the_layers(demo_band):
    band = demo_band
    g = band.geometry
    assert band.parameters.min_clearance == 50.0 and band.parameters.loiter_test == stp.LoiterTest.RING
    assert band.parameters.map_edge == stp.MapEdge.FORBID and band.parameters.terrain == stp.TerrainModel.BILINEAR
    d_minus, d_plus = band.min_surface_layer, band.max_surface_layer
    mask, altitude = band.valid_loiter_mask, band.loiter_altitude_layer
    rng = np.random.default_rng(5)
    for col, row in rng.integers(0, 500, size=(300, 2)):
        x, y = g.cell_centre(int(col), int(row))
        assert band.is_valid_loiter_centre(x, y) == bool(mask[row, col])
        if not math.isnan(d_minus[row, col]):
            assert band.min_surface(x, y) == float(d_minus[row, col])
            assert band.try_min_surface(x, y) == float(d_minus[row, col])
        if not math.isnan(d_plus[row, col]):
            assert band.max_surface(x, y) == float(d_plus[row, col])
        if mask[row, col]:
            assert band.valid_loiter_cell_at(x + 4.0, y - 4.0) == (col, row)
            assert band.loiter_altitude(x, y) == float(altitude[row, col])
        else:
            assert band.valid_loiter_cell_at(x, y) is None
            with pytest.raises(stp.InvalidArgumentError):
                band.loiter_altitude(x, y)
    with pytest.raises(stp.OffMapError):
        band.min_surface(0.0, 0.0)
    assert band.try_max_surface(0.0, 0.0) is None
    assert not band.is_valid_loiter_centre(float("nan"), 0.0)


def test_array_queries_equal_the_point_queries(demo_band):
    band = demo_band
    west, south, east, north = band.geometry.bounds
    rng = np.random.default_rng(3)
    x = rng.uniform(west - 100.0, east + 100.0, size=(40, 50))  # some off the map
    y = rng.uniform(south - 100.0, north + 100.0, size=(40, 50))
    for at, one in ((band.min_surface_at, band.try_min_surface), (band.max_surface_at, band.try_max_surface)):
        values = at(x, y)
        assert values.shape == x.shape and values.dtype == np.float64
        expected = np.array([[one(a, b) if one(a, b) is not None else np.nan for a, b in zip(r, s)]
                             for r, s in zip(x, y)])
        assert np.array_equal(values, expected, equal_nan=True)
        assert np.isnan(values).any() and not np.isnan(values).all()
    with pytest.raises(stp.InvalidArgumentError, match="same shape"):
        band.min_surface_at(x, y[:3])


def test_nearest_valid_loiter_cell_is_the_brute_force_nearest(demo_band):
    band = demo_band
    g = band.geometry
    rows, cols = np.nonzero(band.valid_loiter_mask)
    cx = g.origin_x + (cols + 0.5) * g.cell_size
    cy = g.origin_y - (rows + 0.5) * g.cell_size
    for x, y in [(2604255.0, 1197495.0), (2599000.0, 1201000.0), (2602501.0, 1197503.0)]:
        col, row = band.nearest_valid_loiter_cell(x, y)
        best = np.min(np.hypot(cx - x, cy - y))
        assert math.hypot(g.cell_centre(col, row)[0] - x, g.cell_centre(col, row)[1] - y) == pytest.approx(best, abs=1e-9)
        assert band.valid_loiter_mask[row, col] == 1


def test_a_map_without_valid_centres_answers_none():
    g = stp.GridGeometry(0.0, 100.0, 10.0, 10, 10)
    band = stp.SafetyMap(stp.make_terrain(g, stp.FlatTerrain()))  # too small for a 66.67 m circle
    assert band.valid_loiter_count == 0
    assert band.nearest_valid_loiter_cell(50.0, 50.0) is None
    assert stp.nearest_valid_loiter(band, 50.0, 50.0) is None


def test_bad_parameters_raise():
    dem = stp.make_terrain(stp.GridGeometry(0.0, 100.0, 10.0, 10, 10), stp.FlatTerrain())
    with pytest.raises(stp.InvalidArgumentError, match="must be below the maximum clearance"):
        stp.SafetyMap(dem, stp.SurfaceParameters(min_clearance=150.0))
    with pytest.raises(stp.InvalidArgumentError):
        stp.SurfaceParameters(loiter_radius=-1.0).validate()
    with pytest.raises(stp.ResourceLimitError):
        stp.SafetyMap(dem, stp.SurfaceParameters(max_clearance=20000.0))


def test_a_geographic_dem_reprojected_gives_the_layers_of_stp_surfaces_and_encloses_the_ground(stp_cli, out_dir):
    # A steep cone on 1" cells in WGS 84 longitude / latitude, north of Zermatt.
    rows, cols = 120, 150
    geometry = stp.GridGeometry(7.70, 46.05, 1.0 / 3600.0, cols, rows, stp.crs_wkt_from_definition("EPSG:4326"))
    r, c = np.mgrid[0:rows, 0:cols]
    metres = np.hypot((c - cols / 2) * 21.5, (r - rows / 2) * 30.9)
    heights = (2600.0 - 0.25 * metres).astype(np.float32)
    source = out_dir / "geographic_cone.tif"
    stp.write_geotiff(stp.ElevationGrid(heights, geometry), str(source))

    with pytest.raises(stp.GeoreferenceError):
        stp.read_elevation_grid(str(source))
    terrain = stp.read_reprojected_elevation(str(source), resolution=25.0)
    assert isinstance(terrain, stp.TerrainEnvelope)
    assert stp.utm_zone_crs(7.70 + cols / 7200.0, 46.05 - rows / 7200.0) == "EPSG:32632"
    assert "UTM zone 32N" in terrain.geometry.crs_wkt
    assert terrain.geometry.cell_size == 25.0
    assert terrain.upper.geometry == terrain.lower.geometry == terrain.geometry
    upper, lower = terrain.upper.heights, terrain.lower.heights
    known = ~np.isnan(upper)
    assert known.sum() > 0.5 * upper.size
    assert np.array_equal(known, ~np.isnan(lower))
    assert (upper[known] >= lower[known]).all() and (upper[known] > lower[known]).any()
    with pytest.raises(stp.InvalidArgumentError):
        stp.TerrainEnvelope(terrain.upper, stp.read_reprojected_elevation(str(source), resolution=30.0).lower)

    band = stp.SafetyMap(terrain)
    assert band.valid_loiter_count > 0
    folder = out_dir / "reprojected_layers"
    stp_cli("surfaces", source, "--reproject", "auto", "--resolution", 25, "--out", folder)
    for file, layer in LAYERS:
        assert same_bits(read_layer(folder / file), getattr(band, layer)), file
    # Floor from the upper terrain, ceiling from the lower one.
    assert same_bits(band.min_surface_layer, stp.SafetyMap(terrain.upper).min_surface_layer)
    assert same_bits(band.max_surface_layer, stp.SafetyMap(terrain.lower).max_surface_layer)
