"""One Python exception class per stp::ErrorCode, under stp.Error, with the library's message."""

import pytest

import safe_terrain_planner as stp

FAMILIES = {
    "io": stp.IoError,
    "unsupported-format": stp.UnsupportedFormatError,
    "georeference": stp.GeoreferenceError,
    "invalid-argument": stp.InvalidArgumentError,
    "off-map": stp.OffMapError,
    "nodata": stp.NodataError,
    "resource-limit": stp.ResourceLimitError,
    "unsafe-loiter": stp.LoiterPlacementError,
}


def test_the_hierarchy():
    assert issubclass(stp.Error, RuntimeError)
    for cls in FAMILIES.values():
        assert issubclass(cls, stp.Error) and cls is not stp.Error
        assert cls.__module__ == "safe_terrain_planner"
    assert issubclass(stp.InvalidArgumentError, ValueError)
    assert issubclass(stp.IoError, OSError)
    assert len(set(FAMILIES.values())) == len(FAMILIES)


def raised(call):
    with pytest.raises(stp.Error) as info:
        call()
    return info.value


def test_every_family_is_raised_with_its_code_and_the_library_message(demo_dem_path, out_dir):
    flat = stp.make_terrain(stp.GridGeometry(0.0, 1000.0, 10.0, 100, 100), stp.FlatTerrain())
    band = stp.SafetyMap(flat)
    planner = stp.SafePlanner(band)
    no_crs = out_dir / "no_crs.tif"
    cases = {
        "io": lambda: stp.read_elevation_grid(str(out_dir / "missing.tif")),
        "unsupported-format": lambda: stp.read_elevation_grid(demo_dem_path, allowed_drivers=["PNG"]),
        "georeference": lambda: stp.read_elevation_grid(str(no_crs)),
        "invalid-argument": lambda: stp.DubinsAirplane(stp.DubinsAirplaneLimits(turn_radius=-1.0)),
        "off-map": lambda: flat.height(-5.0, 0.0),
        "nodata": lambda: stp.ElevationGrid([[float("nan")]], stp.GridGeometry(0.0, 1.0, 1.0, 1, 1)).height(0.5, 0.5),
        "resource-limit": lambda: stp.read_elevation_grid(demo_dem_path, max_cells=10),
        "unsafe-loiter": lambda: planner.make_loiter(5.0, 995.0),  # at the map's corner
    }
    write_geotiff_without_crs(no_crs)
    for code, call in cases.items():
        error = raised(call)
        assert type(error) is FAMILIES[code], code
        assert error.code == code
        # The library's message: "<code>: <what and where>".
        assert str(error).startswith(code + ": "), str(error)
    assert "missing.tif" in str(raised(cases["io"]))


def write_geotiff_without_crs(path):
    """A tiny valid GeoTIFF with a geotransform and no CRS, written by hand (no GDAL in Python)."""
    import struct

    width = height = 2
    pixels = struct.pack("<4f", 1.0, 2.0, 3.0, 4.0)
    entries = [
        (256, 3, 1, width), (257, 3, 1, height), (258, 3, 1, 32), (259, 3, 1, 1), (262, 3, 1, 1),
        (273, 4, 1, None), (277, 3, 1, 1), (278, 3, 1, height), (279, 4, 1, len(pixels)), (284, 3, 1, 1),
        (339, 3, 1, 3), (33550, 12, 3, None), (33922, 12, 6, None),
    ]
    header = 8
    ifd_size = 2 + 12 * len(entries) + 4
    scale_at = header + ifd_size
    tie_at = scale_at + 24
    data_at = tie_at + 48
    body = bytearray(b"II*\x00" + struct.pack("<I", header))
    body += struct.pack("<H", len(entries))
    for tag, kind, count, value in entries:
        if tag == 273:
            value = data_at
        elif tag == 33550:
            value = scale_at
        elif tag == 33922:
            value = tie_at
        if kind == 3:
            body += struct.pack("<HHIHH", tag, kind, count, value, 0)
        else:
            body += struct.pack("<HHII", tag, kind, count, value)
    body += struct.pack("<I", 0)
    body += struct.pack("<3d", 10.0, 10.0, 0.0)
    body += struct.pack("<6d", 0.0, 0.0, 0.0, 1000.0, 2000.0, 0.0)
    body += pixels
    path.write_bytes(bytes(body))


def test_a_georeference_error_is_lifted_by_allow_missing_crs(out_dir):
    path = out_dir / "no_crs_allowed.tif"
    write_geotiff_without_crs(path)
    with pytest.raises(stp.GeoreferenceError, match="CRS"):
        stp.read_elevation_grid(str(path))
    dem = stp.read_elevation_grid(str(path), allow_missing_crs=True)
    assert dem.geometry.cell_size == 10.0 and dem.geometry.origin_x == 1000.0
    assert dem.heights.tolist() == [[1.0, 2.0], [3.0, 4.0]]


def test_a_loiter_placement_error_says_why_and_where_the_nearest_valid_centre_is(demo_dem_path):
    band = stp.SafetyMap(stp.read_elevation_grid(demo_dem_path))
    planner = stp.SafePlanner(band)
    with pytest.raises(stp.LoiterPlacementError) as info:
        planner.make_loiter(2604255.0, 1197495.0, stp.LoiterDirection.CW)
    error = info.value
    assert error.reason in ("unknown-terrain", "band-too-narrow")
    nearest = error.nearest_valid
    assert isinstance(nearest, stp.Loiter) and nearest.direction == stp.LoiterDirection.CW
    assert band.is_valid_loiter_centre(nearest.centre_x, nearest.centre_y)
    assert "nearest valid centre" in str(error)
    with pytest.raises(stp.LoiterPlacementError) as info:
        planner.make_loiter(0.0, 0.0)
    assert info.value.reason == "off-map"
