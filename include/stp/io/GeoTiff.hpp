#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/Grid.hpp"
#include "stp/grid/TerrainEnvelope.hpp"

/// Raster I/O. GDAL does the work inside src/io; nothing of it leaks into this header.
namespace stp {

/// How strictly an elevation file is read. The defaults fail closed.
struct RasterReadOptions {
  /// GDAL drivers the file may be opened with. Only GeoTIFF by default, so that a VRT renamed
  /// to .tif, which may point at any other file, is refused rather than followed.
  std::vector<std::string> allowedDrivers{"GTiff"};
  /// Also open a GDAL VRT mosaic (an XML file placing other rasters), for reading windows of maps
  /// made of many tiles. Off by default: a VRT may point at any file or URL. When on, the VRT
  /// and every VRT it references are inspected before GDAL opens them, and refused when a source
  /// is not a local file (a /vsi path such as /vsicurl/, a URL, a connection string, inline XML),
  /// is missing, is the VRT itself (directly or through a chain), is a raster of a driver outside
  /// allowedDrivers, or when the VRT is not a plain mosaic (warped, derived, raw or pansharpened;
  /// a filtered, averaged or resampled source, which can lower the terrain's peaks) or declares
  /// more cells than the caps. "VRT" itself is never named in allowedDrivers.
  bool allowVrt = false;
  /// Refuse to read more cells than this before allocating anything (2^28 cells = 1 GiB of
  /// float32): the whole raster, or the window when one is given.
  std::size_t maxCells = std::size_t{1} << 28;
  /// Refuse rasters that declare more cells than this, windowed or not (2^40 cells: 4 TiB of
  /// float32, about 0.5 m cells over 270 000 km^2).
  std::size_t maxRasterCells = std::size_t{1} << 40;
  /// Read only this box [m, in the raster's CRS] instead of the whole raster: it is snapped
  /// outward to whole source cells and clipped to the raster, and the grid read has the same
  /// cell centres (and values) as the same cells of a whole read. See rasterWindow.
  std::optional<Bounds> window;
  /// Return a read in which no cell has a known height as a grid of unknown cells instead of
  /// refusing it with NodataError: what a tile of a larger map over a gap or the sea is. Off by
  /// default, where such a file is almost always the wrong one.
  bool acceptAllUnknown = false;
  /// Heights outside this range [m] are refused as an undeclared nodata value (-32768, -9999,
  /// FLT_MAX, ...): terrain on Earth lies between about -430 m and 8849 m.
  double minPlausibleHeight = -1000.0;
  double maxPlausibleHeight = 9000.0;
  /// Accept a raster without any CRS as a local metric grid (x, y in metres). Off by default:
  /// a raster without CRS may as well be in degrees.
  bool allowMissingCrs = false;
};

/// Reads a one-band elevation raster [m].
///
/// Accepted: any real or integer band type, a nodata value (stored as NaN), a GDAL mask band,
/// scale/offset metadata (applied), north-up or south-up rows (south-up is flipped), a
/// projected or local CRS in metres. Refused, with the file and the problem in the message:
/// a missing or unreadable file, a directory, a FIFO or a device (IoError); a driver outside the
/// allow-list, several bands or a complex band (UnsupportedFormatError); a missing, rotated,
/// sheared or non-square geotransform, a geographic CRS in degrees, a non-metre unit or a
/// missing CRS (GeoreferenceError; read a geographic DEM with readReprojectedElevation, or
/// reproject it with `gdalwarp -t_srs EPSG:<metric code> -tr g g`);
/// more cells than allowed (ResourceLimitError); a height outside the plausible range, or no
/// known height at all, every cell nodata, NaN or masked (NodataError); a truncated file (IoError
/// with GDAL's message). A grid built in memory may be all unknown (a tile not yet filled): the
/// SafetyMap over it has no valid loiter, and the planner refuses every loiter on it.
/// Paths under /vsimem/ (GDAL in-memory files) are accepted; other /vsi prefixes are not.
/// With options.window, only the cells of the window (rasterWindow of the raster's geometry):
/// the caps on cells read apply to the window, so a window of a raster too large to read whole
/// can be read. With options.allowVrt, a VRT mosaic under the rules of RasterReadOptions::allowVrt.
ElevationGrid readElevationGrid(const std::string& path, const RasterReadOptions& options = {});

/// How readReprojectedElevation resamples a DEM onto a metric grid.
struct ReprojectOptions {
  /// The target CRS: "auto" for the UTM zone (WGS 84, EPSG:326zz north, EPSG:327zz south of the
  /// equator) of the raster's centre, or any projected CRS in metres GDAL resolves ("EPSG:32632",
  /// PROJ or WKT text).
  std::string targetCrs = "auto";
  /// Edge of the target's square cells [m], > 0.
  double resolution = 0.0;
};

/// The UTM zone CRS of a point [deg, WGS 84 longitude and latitude]: "EPSG:326zz" at or north of
/// the equator, "EPSG:327zz" south of it, zz = floor((lon + 180) / 6) + 1 (longitude wrapped into
/// [-180, 180): 180 is -180, zone 1). The standard 6-degree zones: the Norway (32V) and Svalbard (31X -
/// 37X) exceptions are not applied (a zone next door only means larger scale distortion, which the
/// reprojection accounts for anyway). Throws InvalidArgumentError for a non-finite point or a
/// latitude outside [-90, 90].
std::string utmZoneCrs(double longitude, double latitude);

/// Reads a one-band elevation raster in any CRS (a geographic DEM such as SRTM or Copernicus
/// GLO-30 in EPSG:4326, whose cells may differ in longitude and latitude) onto a north-up grid of
/// square cells of `reproject.resolution` m in the target CRS, conservatively for the safety layers.
///
/// The source terrain is the bilinear interpolation of its samples in the source's coordinates.
/// At each target cell centre c, `upper` holds the maximum and `lower` the minimum of every source
/// sample of every source patch (four neighbouring samples) that meets the square of half-width
/// one target cell about c (the four target patches about c). So the bilinear terrain through
/// `upper` lies at or above the source terrain everywhere and the one through `lower` at or below
/// it: D- and H- from `upper` never fall below their true values, D+ and H+ from `lower` never
/// rise above them (SafetyMap(upper, lower, ...)). The price: on a slope the band narrows by up to
/// slope x (2 target cells + 1 source cell) on each side. A target cell any unknown sample (nodata,
/// NaN, masked, or off the raster) would enter is unknown (NaN) in both. Heights keep the source's
/// vertical datum.
///
/// How: the target cell centres, with a ring beyond the grid, are transformed back to the source
/// (PROJ through OGR, longitude as x); the square about c is bounded by its 9 lattice points (corners
/// and edge midpoints are neighbouring centres), widened by the largest second difference of those
/// points (8 times the bend of the map over a half edge) plus 1e-3 source cell for rounding. GDAL's
/// warper (-r max / -r min) is not used: it takes the source pixels under a target pixel's footprint,
/// not those of every patch the four target patches about a centre meet, and its set cannot be
/// shown to bound the interpolated terrain.
///
/// The target grid covers the raster's footprint (its outline, densified, transformed), its edges on
/// multiples of the resolution. options.window is a box [m] in the target CRS: the cells of that
/// grid the box touches (rasterWindow), from a source window read alone (the image of the
/// lattice's outline, two samples wider, clipped to the raster); its values equal the same cells of
/// the whole read. The caps: maxRasterCells on the raster and the target grid, maxCells on the
/// target grid (or window) and on the source window read. Opening follows readElevationGrid
/// (drivers, allowVrt, files, plausible heights, acceptAllUnknown); a raster without a CRS is
/// refused. Throws InvalidArgumentError for a resolution not finite and > 0, GeoreferenceError for a
/// target CRS that is unknown or not projected in metres, or a transformation PROJ has only a
/// ballpark for; OffMapError for a window off the raster's footprint, and as readElevationGrid does.
TerrainEnvelope readReprojectedElevation(const std::string& path, const ReprojectOptions& reproject,
                                         const RasterReadOptions& options = {});

/// A raster as readElevationGrid would read it, without its pixels.
struct RasterDescription {
  GridGeometry geometry;  ///< the whole raster, north-up
  std::string driver;     ///< "GTiff" or "VRT"
  /// The files it reads: the file itself and, for a VRT, every VRT and raster it references.
  std::vector<std::string> files;
  /// Cells of the file itself: geometry.cellCount(), or for a reprojection the source raster's,
  /// which a whole read reads.
  std::size_t sourceCellCount = 0;
};

/// Opens `path` under the same rules as readElevationGrid (file, driver, VRT sources, bands,
/// georeference, maxRasterCells) and describes it without reading a pixel; maxCells and
/// options.window are not applied. Throws as readElevationGrid does.
RasterDescription describeElevationRaster(const std::string& path, const RasterReadOptions& options = {});

/// The grid readReprojectedElevation reads `path` onto, the raster's whole footprint (options.window
/// is not applied; maxCells neither), with the raster's driver and files, without reading a pixel.
/// Throws as readReprojectedElevation does.
RasterDescription describeReprojectedElevation(const std::string& path, const ReprojectOptions& reproject,
                                               const RasterReadOptions& options = {});

/// The cells of `raster` that `box` [m] touches: the box snapped outward to whole cells (a box
/// edge on a cell edge takes no cell beyond it) and clipped to the raster. Its origin is the
/// corner of the first cell, `raster.originX() + col0 * cellSize` (and likewise in y), so its
/// cell centres are those of `raster`. Throws InvalidArgumentError for a non-finite or degenerate
/// box (min >= max) and OffMapError when the box and the raster share no cell.
GridGeometry rasterWindow(const GridGeometry& raster, const Bounds& box);

/// Lossless codecs for written rasters, in 256 x 256 tiles. Both are read by GDAL, hence QGIS.
enum class GeoTiffCompression {
  kDeflate,  ///< read by every TIFF reader; the more portable choice
  kZstd,     ///< needs a GDAL (2.3 or later) built with libzstd, as Debian's is; at level 1 it
             ///< takes about 40 % less CPU time than DEFLATE level 1 for a file of about the same size
};

/// TIFF's predictor for float32 layers (uint8 masks always use horizontal differencing). Both are
/// lossless and part of TIFF (libtiff, hence GDAL, reads both).
enum class FloatPredictor {
  kFloatingPoint,  ///< predictor 3, made for floats: the smallest files
  kHorizontal,     ///< predictor 2 on the 32-bit words: a few per cent larger, much cheaper to compute
};

/// How a raster is compressed. The default is the portable, compact one (DEFLATE at libtiff's
/// default level, floating-point predictor).
struct GeoTiffWriteOptions {
  GeoTiffCompression compression = GeoTiffCompression::kDeflate;
  /// Codec level, 1 = fastest: DEFLATE 1-12, ZSTD 1-22.
  int level = 6;
  FloatPredictor predictor = FloatPredictor::kFloatingPoint;
};

/// Writes a float32 layer as a compressed GeoTIFF with the layer's georeference and CRS; NaN
/// cells are tagged nodata (NaN); the pixels read back bit for bit. Throws InvalidArgumentError on
/// a level outside the codec's range, GeoreferenceError when the layer's CRS WKT cannot be parsed
/// and IoError on any GDAL failure (GDAL's message included, e.g. when it lacks the codec).
void writeGeoTiff(const FloatGrid& layer, const std::string& path, const GeoTiffWriteOptions& options = {});

/// Writes a uint8 mask (0/1) as a compressed GeoTIFF with the mask's georeference and CRS.
void writeGeoTiff(const MaskGrid& mask, const std::string& path, const GeoTiffWriteOptions& options = {});

/// One raster of a mosaic: its file, relative to the mosaic's folder, and the cells of the mosaic
/// it fills (the raster has exactly that many columns and rows).
struct MosaicTile {
  std::string file;
  CellRect cells;
};

/// What a mosaic's band holds.
enum class MosaicBand {
  kFloat32,  ///< float32 values, NaN as nodata (heights, safety layers)
  kMask,     ///< uint8 values (masks)
};

/// Writes a GDAL VRT at `path` that places `tiles` into one raster of `map`'s size, georeference
/// and CRS: what GDAL and QGIS open as one raster, and readElevationGrid with
/// RasterReadOptions::allowVrt (its sources are plain local files). Cells no tile covers read as
/// nodata. The file is written to a temporary name and renamed, so that a reader sees the whole
/// file or none. Throws InvalidArgumentError for a tile outside the map or a file name that is
/// empty or absolute, and IoError when the file cannot be written.
void writeMosaicVrt(const std::string& path, const GridGeometry& map, const std::vector<MosaicTile>& tiles,
                    MosaicBand band);

/// WKT of a CRS given as "EPSG:2056", PROJ or WKT text; throws GeoreferenceError when GDAL
/// cannot resolve it.
std::string crsWktFromDefinition(const std::string& definition);

/// Facts about a CRS, for summaries.
struct CrsDescription {
  std::string name;       ///< e.g. "CH1903 / LV03"; "none" for an empty WKT
  std::string authority;  ///< e.g. "EPSG:21781", empty when it has none
  bool projected = false;
  bool metric = false;  ///< projected or local, with metre units: usable for planning
};

/// Describes a WKT CRS (empty WKT gives name "none"); throws GeoreferenceError on bad WKT.
CrsDescription describeCrs(const std::string& crsWkt);

}  // namespace stp
