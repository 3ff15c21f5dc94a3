#pragma once

// Private to src/: draws georeferenced content (hillshade, masks, circles, paths) into an Image,
// mapping world coordinates [m] of a grid to pixels, scaled so the picture stays readable.

#include <algorithm>
#include <cmath>

#include "Image.hpp"
#include "stp/grid/Grid.hpp"

namespace stp::render {

/// Metres per pixel for a picture of `geometry`. A grid whose longer side has more than
/// `maxPixels` cells is shrunk to that many pixels. A smaller one gets a whole number of pixels
/// per cell (so every cell stays a square of equal pixels), the smallest that gives the shorter
/// side at least `minPixels` pixels, as far as the longer side stays within `maxPixels`: text,
/// lines and markers keep their size in pixels, so on a picture of one pixel per cell of a small
/// grid they would cover most of it.
inline double metresPerPixelFor(const GridGeometry& geometry, int maxPixels, int minPixels) {
  const auto longer = static_cast<double>(std::max(geometry.cols(), geometry.rows()));
  const auto shorter = static_cast<double>(std::min(geometry.cols(), geometry.rows()));
  if (longer > maxPixels) return longer * geometry.cellSize() / static_cast<double>(maxPixels);
  const double wanted = std::ceil(static_cast<double>(minPixels) / shorter);
  const double allowed = std::floor(static_cast<double>(maxPixels) / longer);
  return geometry.cellSize() / std::max(1.0, std::min(wanted, allowed));
}

class MapView {
 public:
  /// A picture of `geometry`'s extent, scaled by metresPerPixelFor.
  MapView(const GridGeometry& geometry, int maxPixels = 1400, int minPixels = 600)
      : bounds_(geometry.bounds()),
        metresPerPixel_(metresPerPixelFor(geometry, maxPixels, minPixels)),
        image_(std::max(1, static_cast<int>(std::lround(bounds_.width() / metresPerPixel_))),
               std::max(1, static_cast<int>(std::lround(bounds_.height() / metresPerPixel_)))) {}

  Image& image() { return image_; }
  const Image& image() const { return image_; }
  double metresPerPixel() const { return metresPerPixel_; }

  double pixelX(double x) const { return (x - bounds_.minX) / metresPerPixel_; }
  double pixelY(double y) const { return (bounds_.maxY - y) / metresPerPixel_; }
  /// World coordinates of a pixel centre.
  double worldX(int px) const { return bounds_.minX + (px + 0.5) * metresPerPixel_; }
  double worldY(int py) const { return bounds_.maxY - (py + 0.5) * metresPerPixel_; }

  /// Grey hillshade of a height layer (light from the north-west, 45 deg up); nodata is drawn
  /// in a flat magenta so that it is never mistaken for terrain.
  void drawHillshade(const FloatGrid& heights) {
    const GridGeometry& g = heights.geometry();
    const double g2 = 2.0 * g.cellSize();
    const double azimuth = 315.0 * 3.14159265358979323846 / 180.0;  // compass, from north clockwise
    const double altitude = 45.0 * 3.14159265358979323846 / 180.0;
    // Light direction in (east, north, up).
    const double lx = std::sin(azimuth) * std::cos(altitude);
    const double ly = std::cos(azimuth) * std::cos(altitude);
    const double lz = std::sin(altitude);
    for (int py = 0; py < image_.height(); ++py) {
      for (int px = 0; px < image_.width(); ++px) {
        const auto cell = g.cellAt(worldX(px), worldY(py));
        if (!cell) continue;
        auto h = [&](std::ptrdiff_t c, std::ptrdiff_t r) {
          c = std::clamp<std::ptrdiff_t>(c, 0, g.cols() - 1);
          r = std::clamp<std::ptrdiff_t>(r, 0, g.rows() - 1);
          return static_cast<double>(heights(c, r));
        };
        const double centre = h(cell->col, cell->row);
        if (std::isnan(centre)) {
          image_.set(px, py, {200, 0, 200});
          continue;
        }
        double dzdx = (h(cell->col + 1, cell->row) - h(cell->col - 1, cell->row)) / g2;
        double dzdy = (h(cell->col, cell->row - 1) - h(cell->col, cell->row + 1)) / g2;  // row 0 is north
        if (!std::isfinite(dzdx)) dzdx = 0.0;
        if (!std::isfinite(dzdy)) dzdy = 0.0;
        const double norm = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
        const double shade = std::clamp((-dzdx * lx - dzdy * ly + lz) / norm, 0.0, 1.0);
        const auto grey = static_cast<std::uint8_t>(std::lround(40.0 + 215.0 * shade));
        image_.set(px, py, {grey, grey, grey});
      }
    }
  }

  /// Tints the cells where `mask` is non-zero with `colour`, and the others with `otherColour`.
  void drawMask(const MaskGrid& mask, Rgb colour, Rgb otherColour, double alpha) {
    const GridGeometry& g = mask.geometry();
    for (int py = 0; py < image_.height(); ++py) {
      for (int px = 0; px < image_.width(); ++px) {
        const auto cell = g.cellAt(worldX(px), worldY(py));
        if (!cell) continue;
        image_.blend(px, py, mask(cell->col, cell->row) != 0 ? colour : otherColour, alpha);
      }
    }
  }

  /// A circle of radius r [m] about (x, y) [m].
  void drawCircle(double x, double y, double r, Rgb colour, double width = 2.0) {
    image_.circle(pixelX(x), pixelY(y), r / metresPerPixel_, colour, width);
  }

  /// A line between two world points [m].
  void drawLine(double x0, double y0, double x1, double y1, Rgb colour, double width = 2.0) {
    image_.line(pixelX(x0), pixelY(y0), pixelX(x1), pixelY(y1), colour, width);
  }

 private:
  Bounds bounds_;
  double metresPerPixel_;
  Image image_;
};

}  // namespace stp::render
