"""The exports (CSV, GeoJSON, KML, QGroundControl plan, MAVLink list, path.json) byte for byte
against the files `stp plan --out` writes for the same plan, and path.json read back."""

import os
import pathlib

import numpy as np
import pytest

import safe_terrain_planner as stp
from conftest import plan_like_the_cli


@pytest.fixture(scope="module")
def plan(demo_dem_path):
    dem = stp.read_elevation_grid(demo_dem_path)
    band = stp.SafetyMap(dem)
    planner, start, result = plan_like_the_cli(band)
    assert result.solved
    return dem, band, start, result


def mission_like_the_cli(demo_dem_path, plan):
    dem, band, start, result = plan
    mission = stp.MissionDescription()
    mission.path = result.path
    mission.start = start
    mission.goal = result.goal
    mission.limits = stp.DubinsAirplaneLimits()
    mission.min_clearance, mission.max_clearance = 50.0, 120.0
    mission.home_height = dem.height(start.centre_x, start.centre_y)
    mission.cruise_speed = 15.0
    mission.source = os.path.basename(demo_dem_path)
    waypoints = stp.band_safe_waypoints(result.path, band, 2.0)
    assert isinstance(waypoints, stp.MissionWaypoints)
    assert waypoints.max_deviation <= 2.0 and waypoints.min_lower_margin > 0.0 and waypoints.min_upper_margin > 0.0
    mission.waypoints = waypoints.waypoints
    mission.waypoint_tolerance = 2.0
    return mission


def test_every_export_is_the_file_stp_plan_writes(demo_dem_path, plan, cli_plan_dir):
    dem, band, start, result = plan
    mission = mission_like_the_cli(demo_dem_path, plan)
    transform = stp.GeodeticTransform(dem.geometry, stp.HeightReference.DEM)
    assert "LV95" in transform.dem_crs_name and "DEM heights" in transform.height_label
    lon, lat, h = transform.to_wgs84(start.centre_x, start.centre_y, 2000.0)
    assert 7.0 < lon < 8.0 and 46.0 < lat < 47.5 and h == 2000.0
    files = {
        "path.csv": stp.path_csv(result.path, 10.0),
        "path.geojson": stp.path_geojson(mission, transform, 10.0),
        "path.kml": stp.path_kml(mission, transform, 10.0),
        "mission.plan": stp.qgc_plan(mission, transform),
        "mission.waypoints": stp.mavlink_waypoint_list(mission, transform),
    }
    for name, text in files.items():
        assert text == (cli_plan_dir / name).read_text(), name

    record = stp.PlannedPathRecord()
    record.path, record.start, record.goal = result.path, start, result.goal
    record.limits, record.band = stp.DubinsAirplaneLimits(), stp.SurfaceParameters()
    record.dem = stp.PlannedDem.of(demo_dem_path, dem.geometry, transform.dem_crs_name)
    assert record.dem.crs_name == transform.dem_crs_name
    assert stp.path_json(record) == (cli_plan_dir / "path.json").read_text()


def test_heights_in_other_references_need_a_declared_datum(plan):
    dem, band, start, result = plan
    undeclared = stp.GeodeticTransform(dem.geometry)
    assert undeclared.dem_vertical_datum == "" and undeclared.target == stp.HeightReference.DEM
    for target in (stp.HeightReference.EGM96, stp.HeightReference.ELLIPSOID):
        with pytest.raises(stp.GeoreferenceError, match="declare"):
            stp.GeodeticTransform(dem.geometry, target)
    # EGM96 heights (declared) to the ellipsoid: the geoid is about 49 m above it here.
    ellipsoid = stp.GeodeticTransform(dem.geometry, stp.HeightReference.ELLIPSOID, "EPSG:5773")
    lon, lat, h = ellipsoid.to_wgs84(start.centre_x, start.centre_y, 2000.0)
    assert 45.0 < h - 2000.0 < 53.0, h


def test_path_json_reads_back_bit_for_bit(cli_plan_dir, out_dir, plan):
    dem, band, start, result = plan
    record = stp.read_path_file(str(cli_plan_dir / "path.json"))
    assert record.dem.same_grid(dem.geometry) and record.dem.cols == 500
    assert record.band.loiter_test == stp.LoiterTest.RING and record.limits.turn_radius == 66.67
    assert record.start.direction == stp.LoiterDirection.CCW
    s = np.linspace(0.0, result.path.length, 301)
    mine, theirs = result.path.states_at(s), record.path.states_at(s)
    for field in ("x", "y", "z", "heading", "curvature", "flight_path_angle"):
        assert np.array_equal(getattr(mine, field), getattr(theirs, field)), field
    copy = out_dir / "copy.json"
    stp.write_path_file(str(copy), record)
    assert copy.read_text() == (cli_plan_dir / "path.json").read_text()
    assert stp.path_json(stp.parse_path_json(copy.read_text())) == copy.read_text()
    with pytest.raises(stp.UnsupportedFormatError, match="format"):
        stp.parse_path_json('{"format": "other"}', "mine.json")
    with pytest.raises(stp.IoError):
        stp.read_path_file(str(out_dir / "missing.json"))
    with pytest.raises(stp.IoError):
        stp.write_text_file(str(out_dir / "no" / "such" / "folder.txt"), "x")
    with pytest.raises(stp.InvalidArgumentError):
        stp.path_csv(result.path, 0.0)


def test_safety_layers_written_read_back_bit_for_bit(plan, out_dir):
    dem, band, start, result = plan
    files = stp.write_safety_layers(band, str(out_dir / "layers"), threads=2)
    assert [os.path.basename(f) for f in files] == [
        "min_surface.tif", "max_surface.tif", "loiter_floor.tif", "loiter_ceiling.tif", "loiter_altitude.tif",
        "valid_loiter.tif"]
    back = stp.read_elevation_grid(files[0]).heights
    assert np.array_equal(back.view(np.uint32), band.min_surface_layer.view(np.uint32))
    wkt = stp.crs_wkt_from_definition("EPSG:2056")
    assert "LV95" in wkt
    with pytest.raises(stp.GeoreferenceError):
        stp.crs_wkt_from_definition("EPSG:999999")


def tiff_compression(path):
    """The Compression tag (259) of a little-endian classic TIFF's first image: 8 DEFLATE, 50000 ZSTD."""
    import struct

    data = path.read_bytes()
    assert data[:4] == b"II*\x00", "not a little-endian classic TIFF"
    (ifd,) = struct.unpack_from("<I", data, 4)
    (count,) = struct.unpack_from("<H", data, ifd)
    for i in range(count):
        tag, kind, _, value = struct.unpack_from("<HHIH", data, ifd + 2 + 12 * i)
        if tag == 259:
            assert kind == 3  # SHORT
            return value
    raise AssertionError("no Compression tag")


def test_geotiffs_with_their_compression_read_back_bit_for_bit(plan, out_dir):
    dem, band, start, result = plan
    default = stp.write_safety_layers(band, str(out_dir / "layers_zstd"))
    deflate = stp.write_safety_layers(band, str(out_dir / "layers_deflate"), threads=3,
                                      file=stp.GeoTiffWriteOptions())
    options = stp.GeoTiffWriteOptions()
    assert (options.compression, options.level, options.predictor) == (
        stp.GeoTiffCompression.DEFLATE, 6, stp.FloatPredictor.FLOATING_POINT)
    for zstd, portable in zip(default, deflate):
        assert tiff_compression(pathlib.Path(zstd)) == 50000 and tiff_compression(pathlib.Path(portable)) == 8
    for file, layer in zip(deflate[:5], ("min_surface_layer", "max_surface_layer", "loiter_floor_layer",
                                        "loiter_ceiling_layer", "loiter_altitude_layer")):
        back = stp.read_elevation_grid(file).heights
        assert np.array_equal(back.view(np.uint32), getattr(band, layer).view(np.uint32)), layer
    # A terrain made in Python, written and read back: the same heights and grid.
    wkt = stp.crs_wkt_from_definition("EPSG:2056")
    made = stp.make_terrain(stp.GridGeometry(2600000.0, 1200000.0, 5.0, 30, 20, wkt), stp.Cone())
    path = out_dir / "cone.tif"
    stp.write_geotiff(made, str(path), stp.GeoTiffWriteOptions(compression=stp.GeoTiffCompression.ZSTD, level=3,
                                                                predictor=stp.FloatPredictor.HORIZONTAL))
    assert tiff_compression(path) == 50000
    back_dem = stp.read_elevation_grid(str(path))
    assert back_dem.geometry == made.geometry and np.array_equal(back_dem.heights, made.heights)
    with pytest.raises(stp.InvalidArgumentError):
        stp.write_safety_layers(band, str(out_dir / "layers_bad"), threads=0)
    with pytest.raises(stp.IoError):
        stp.write_geotiff(made, str(out_dir / "no" / "such" / "cone.tif"))
