#pragma once

// Private to src/: an 8-bit RGB raster to draw pictures into, and the few primitives the stp
// pictures need (lines, circles, filled markers), all in pixel coordinates with alpha blending.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace stp::render {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

class Image {
 public:
  Image(int width, int height, Rgb fill = {255, 255, 255})
      : width_(width),
        height_(height),
        pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<Rgb>& pixels() const { return pixels_; }

  Rgb at(int x, int y) const { return pixels_[index(x, y)]; }

  /// Blends `colour` over pixel (x, y) with opacity alpha in [0, 1]; off-image pixels are ignored.
  void blend(int x, int y, Rgb colour, double alpha) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0.0) return;
    Rgb& p = pixels_[index(x, y)];
    const double a = std::min(alpha, 1.0);
    auto mixChannel = [a](std::uint8_t under, std::uint8_t over) {
      return static_cast<std::uint8_t>(std::lround(under + a * (over - under)));
    };
    p = {mixChannel(p.r, colour.r), mixChannel(p.g, colour.g), mixChannel(p.b, colour.b)};
  }

  void set(int x, int y, Rgb colour) { blend(x, y, colour, 1.0); }

  /// An anti-aliased line of the given width [px] between two points [px].
  void line(double x0, double y0, double x1, double y1, Rgb colour, double width = 1.5) {
    const double half = 0.5 * width;
    const int minX = static_cast<int>(std::floor(std::min(x0, x1) - half - 1));
    const int maxX = static_cast<int>(std::ceil(std::max(x0, x1) + half + 1));
    const int minY = static_cast<int>(std::floor(std::min(y0, y1) - half - 1));
    const int maxY = static_cast<int>(std::ceil(std::max(y0, y1) + half + 1));
    const double dx = x1 - x0;
    const double dy = y1 - y0;
    const double lengthSquared = dx * dx + dy * dy;
    for (int y = std::max(minY, 0); y <= std::min(maxY, height_ - 1); ++y) {
      for (int x = std::max(minX, 0); x <= std::min(maxX, width_ - 1); ++x) {
        const double px = x + 0.5 - x0;
        const double py = y + 0.5 - y0;
        const double t =
            lengthSquared > 0.0 ? std::clamp((px * dx + py * dy) / lengthSquared, 0.0, 1.0) : 0.0;
        const double distance = std::hypot(px - t * dx, py - t * dy);
        blend(x, y, colour, std::clamp(half + 0.5 - distance, 0.0, 1.0));
      }
    }
  }

  /// A circle outline of radius r [px] about (cx, cy) [px].
  void circle(double cx, double cy, double r, Rgb colour, double width = 1.5) {
    const int segments = std::max(24, static_cast<int>(r));
    for (int i = 0; i < segments; ++i) {
      const double a0 = 2.0 * 3.14159265358979323846 * i / segments;
      const double a1 = 2.0 * 3.14159265358979323846 * (i + 1) / segments;
      line(cx + r * std::cos(a0), cy + r * std::sin(a0), cx + r * std::cos(a1), cy + r * std::sin(a1), colour,
           width);
    }
  }

  /// A filled disk of radius r [px].
  void disk(double cx, double cy, double r, Rgb colour) {
    for (int y = static_cast<int>(cy - r - 1); y <= static_cast<int>(cy + r + 1); ++y) {
      for (int x = static_cast<int>(cx - r - 1); x <= static_cast<int>(cx + r + 1); ++x) {
        const double distance = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
        blend(x, y, colour, std::clamp(r + 0.5 - distance, 0.0, 1.0));
      }
    }
  }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }

  int width_;
  int height_;
  std::vector<Rgb> pixels_;
};

/// A perceptually ordered colour ramp (dark blue - teal - yellow) for t in [0, 1].
inline Rgb rampColour(double t) {
  static constexpr Rgb kStops[] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double clamped = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(static_cast<int>(clamped), 3);
  const double f = clamped - i;
  auto lerp = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  return {lerp(kStops[i].r, kStops[i + 1].r), lerp(kStops[i].g, kStops[i + 1].g),
          lerp(kStops[i].b, kStops[i + 1].b)};
}

}  // namespace stp::render
