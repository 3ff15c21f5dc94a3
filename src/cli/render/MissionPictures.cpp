#include "MissionPictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "BitmapFont.hpp"
#include "MapView.hpp"

namespace stp::render {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kValidGreen{40, 170, 60};
constexpr Rgb kStartColour{30, 110, 255};
constexpr Rgb kGoalColour{230, 40, 40};
constexpr Rgb kTerrainColour{150, 110, 70};
constexpr Rgb kMinSurfaceColour{240, 140, 0};
constexpr Rgb kMaxSurfaceColour{200, 0, 60};
constexpr Rgb kPathColour{20, 60, 230};
constexpr Rgb kFlownColour{230, 0, 200};

std::string formatNumber(double value, int decimals = 0) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

/// Position of the terrain colour over the band: 0 at d_min, 1 at d_max.
double bandFraction(double aboveTerrain, const SurfaceParameters& p) {
  return (aboveTerrain - p.minClearance) / (p.maxClearance - p.minClearance);
}

/// Pixels the legend should not hide, marked while the map is drawn.
class KeepMask {
 public:
  KeepMask(int width, int height)
      : width_(width),
        height_(height),
        marks_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {}

  /// Every pixel whose centre lies within `radius` of (x, y) [px].
  void markDisk(double x, double y, double radius) {
    const int x0 = std::max(0, static_cast<int>(std::floor(x - radius)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(x + radius)));
    const int y0 = std::max(0, static_cast<int>(std::floor(y - radius)));
    const int y1 = std::min(height_ - 1, static_cast<int>(std::ceil(y + radius)));
    for (int py = y0; py <= y1; ++py) {
      for (int px = x0; px <= x1; ++px) {
        if (std::hypot(px + 0.5 - x, py + 0.5 - y) <= radius) mark(px, py);
      }
    }
  }

  void markBox(const PixelBox& box) {
    for (int py = std::max(0, box.y0); py < std::min(height_, box.y1); ++py) {
      for (int px = std::max(0, box.x0); px < std::min(width_, box.x1); ++px) mark(px, py);
    }
  }

  const std::vector<std::uint8_t>& marks() const { return marks_; }

 private:
  void mark(int px, int py) {
    marks_[static_cast<std::size_t>(py) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(px)] =
        1;
  }

  int width_;
  int height_;
  std::vector<std::uint8_t> marks_;
};

/// Draws a loiter circle with its direction and label; marks what it drew in `keep`.
void drawLoiter(MapView& view, const Loiter& loiter, Rgb colour, const std::string& label, KeepMask& keep) {
  view.drawCircle(loiter.centreX, loiter.centreY, loiter.radius, kBlack, 4.5);
  view.drawCircle(loiter.centreX, loiter.centreY, loiter.radius, colour, 2.5);
  // An arrow head on the circle shows the loiter direction.
  const DubinsState tip = loiter.stateAt(kPi / 2.0);
  const double size = std::min(10.0 * view.metresPerPixel(), 0.9 * loiter.radius);
  for (const double side : {-1.0, 1.0}) {
    const double a = tip.heading + kPi + side * 0.5;
    view.drawLine(tip.x, tip.y, tip.x + size * std::cos(a), tip.y + size * std::sin(a), colour, 2.5);
  }
  Image& image = view.image();
  const int x = std::min(static_cast<int>(view.pixelX(loiter.centreX + loiter.radius)) + 6,
                         image.width() - BitmapFont::textWidth(label, 2) - 3);
  const int y = static_cast<int>(view.pixelY(loiter.centreY)) - BitmapFont::textHeight(2) / 2;
  BitmapFont::drawBoxed(image, x, y, label, colour, kWhite, 2);

  const double radius = loiter.radius / view.metresPerPixel();
  const int samples = std::max(24, static_cast<int>(std::ceil(4.0 * kPi * radius)));  // every 0.5 px
  for (int i = 0; i < samples; ++i) {
    const double a = 2.0 * kPi * i / samples;
    keep.markDisk(view.pixelX(loiter.centreX) + radius * std::cos(a),
                  view.pixelY(loiter.centreY) + radius * std::sin(a), 3.0);
  }
  keep.markDisk(view.pixelX(tip.x), view.pixelY(tip.y), size / view.metresPerPixel() + 2.0);  // arrow head
  keep.markBox({x - 2, y - 2, x + BitmapFont::textWidth(label, 2) + 2, y + BitmapFont::textHeight(2) + 2});
}

/// Draws the scale bar in the bottom-left corner and returns its box.
PixelBox drawScaleBar(MapView& view) {
  Image& image = view.image();
  const double metres = niceTickStep(image.width() * view.metresPerPixel(), 4);
  const double pixels = metres / view.metresPerPixel();
  const int x0 = 12;
  const int y0 = image.height() - 14;
  const std::string label =
      metres >= 1000.0
          ? formatNumber(metres / 1000.0, metres < 2000.0 && std::fmod(metres, 1000.0) != 0.0 ? 1 : 0) + " km"
          : formatNumber(metres) + " m";
  const PixelBox box{x0 - 6, y0 - 22, x0 + static_cast<int>(pixels) + 8, y0 + 8};
  for (int py = box.y0; py < box.y1; ++py)
    for (int px = box.x0; px < box.x1; ++px) image.blend(px, py, kWhite, 0.8);
  image.line(x0, y0, x0 + pixels, y0, kBlack, 3.0);
  image.line(x0, y0 - 5, x0, y0 + 5, kBlack, 2.0);
  image.line(x0 + pixels, y0 - 5, x0 + pixels, y0 + 5, kBlack, 2.0);
  BitmapFont::draw(image, x0, y0 - 20, label, kBlack, 2);
  return box;
}

/// The legend's lines, and whether it has the colour bar of the path.
struct LegendContent {
  std::vector<std::string> lines;
  bool bar = false;
};

constexpr int kLegendScale = 2;
constexpr int kLegendLineHeight = BitmapFont::kGlyphHeight * kLegendScale + 8;
const char* const kBarTitle = "height above terrain";

LegendContent legendContent(const MapContent& content) {
  LegendContent legend;
  if (content.map != nullptr) legend.lines.push_back("valid loiter centre");
  if (content.start) legend.lines.push_back("start loiter");
  if (content.goal) legend.lines.push_back("goal loiter");
  if (content.flown != nullptr) legend.lines.push_back("flown track");
  legend.bar = content.path != nullptr && content.map != nullptr;
  return legend;
}

/// Width and height of the legend's text block [px]; 0 wide when there is nothing to explain.
std::pair<int, int> legendTextSize(const LegendContent& legend) {
  int width = 0;
  for (const auto& l : legend.lines) width = std::max(width, BitmapFont::textWidth(l, kLegendScale) + 28);
  if (legend.bar) width = std::max(width, BitmapFont::textWidth(kBarTitle, kLegendScale));
  const int height =
      static_cast<int>(legend.lines.size()) * kLegendLineHeight + (legend.bar ? 3 * kLegendLineHeight : 0);
  return {width, height};
}

// The legend's background reaches 6 px left of and above its text, 8 px right of it.
constexpr int kLegendPadLeft = 6;
constexpr int kLegendPadRight = 8;
constexpr int kLegendPadTop = 6;

/// The legend (the valid-loiter tint, the circles and the colour bar of the path) in `box`.
void drawLegend(Image& image, const MapContent& content, const LegendContent& legend, const PixelBox& box) {
  const int scale = kLegendScale;
  const int lineHeight = kLegendLineHeight;
  const int width = box.x1 - box.x0 - kLegendPadLeft - kLegendPadRight;
  const int x0 = box.x0 + kLegendPadLeft;
  const int y0 = box.y0 + kLegendPadTop;
  for (int py = box.y0; py < box.y1; ++py)
    for (int px = box.x0; px < box.x1; ++px) image.blend(px, py, kWhite, 0.85);
  const bool bar = legend.bar;
  const std::string barTitle = kBarTitle;
  const std::vector<std::string>& lines = legend.lines;
  int y = y0;
  for (const auto& l : lines) {
    const Rgb swatch = l == "valid loiter centre" ? kValidGreen
                       : l == "start loiter"      ? kStartColour
                       : l == "goal loiter"       ? kGoalColour
                                                  : kFlownColour;
    for (int py = y; py < y + BitmapFont::textHeight(scale); ++py)
      for (int px = x0; px < x0 + 20; ++px) image.set(px, py, swatch);
    BitmapFont::draw(image, x0 + 28, y, l, kBlack, scale);
    y += lineHeight;
  }
  if (bar) {
    const SurfaceParameters& p = content.map->parameters();
    BitmapFont::draw(image, x0, y, barTitle, kBlack, scale);
    y += lineHeight;
    const int barWidth = width - 10;
    for (int px = 0; px < barWidth; ++px) {
      const Rgb c = rampColour(static_cast<double>(px) / (barWidth - 1));
      for (int py = y; py < y + 12; ++py) image.set(x0 + px, py, c);
    }
    y += 16;
    const std::string lo = formatNumber(p.minClearance) + " m";
    const std::string hi = formatNumber(p.maxClearance) + " m";
    BitmapFont::draw(image, x0, y, lo, kBlack, scale);
    BitmapFont::draw(image, x0 + barWidth - BitmapFont::textWidth(hi, scale), y, hi, kBlack, scale);
  }
}

}  // namespace

double niceTickStep(double span, int count) {
  if (!(span > 0.0) || count < 1) return 1.0;
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

PixelBox placeLegend(int imageWidth, int imageHeight, int width, int height,
                     const std::vector<std::uint8_t>& keep) {
  constexpr int kMargin = 4;
  const int left = kMargin;
  const int right = imageWidth - kMargin - width;
  const int top = kMargin;
  const int bottom = imageHeight - kMargin - height;
  const PixelBox corners[] = {{left, top, left + width, top + height},
                              {right, top, right + width, top + height},
                              {right, bottom, right + width, bottom + height},
                              {left, bottom, left + width, bottom + height}};
  const auto covered = [&](const PixelBox& box) {
    std::size_t count = 0;
    for (int py = std::max(0, box.y0); py < std::min(imageHeight, box.y1); ++py) {
      for (int px = std::max(0, box.x0); px < std::min(imageWidth, box.x1); ++px) {
        count += keep[static_cast<std::size_t>(py) * static_cast<std::size_t>(imageWidth) +
                      static_cast<std::size_t>(px)] != 0;
      }
    }
    return count;
  };
  PixelBox best = corners[0];
  std::size_t bestCount = covered(best);
  for (const PixelBox& box : corners) {
    const std::size_t count = covered(box);
    if (count < bestCount) {
      best = box;
      bestCount = count;
    }
  }
  return best;
}

Image renderMissionMap(const MapContent& content, int maxPixels, int minPixels, MapLayout* layout) {
  MapView view(content.dem->geometry(), maxPixels, minPixels);
  view.drawHillshade(content.dem->heights());
  Image& image = view.image();
  KeepMask keep(image.width(), image.height());
  if (content.map != nullptr) {
    const MaskGrid& valid = content.map->validLoiterMask();
    const GridGeometry& g = valid.geometry();
    for (int py = 0; py < image.height(); ++py) {
      for (int px = 0; px < image.width(); ++px) {
        const auto cell = g.cellAt(view.worldX(px), view.worldY(py));
        if (cell && valid(cell->col, cell->row) != 0) image.blend(px, py, kValidGreen, 0.38);
      }
    }
  }
  if (content.start) drawLoiter(view, *content.start, kStartColour, "start", keep);
  if (content.goal) drawLoiter(view, *content.goal, kGoalColour, "goal", keep);
  if (content.path != nullptr && !content.path->empty()) {
    const FlightPath& path = *content.path;
    const double step = 0.5 * view.metresPerPixel();
    const auto n = static_cast<std::size_t>(std::ceil(path.length() / step));
    std::vector<DubinsState> states;
    for (std::size_t i = 0; i <= n; ++i)
      states.push_back(path.stateAt(std::min(path.length(), static_cast<double>(i) * step)));
    for (std::size_t i = 1; i < states.size(); ++i)
      view.drawLine(states[i - 1].x, states[i - 1].y, states[i].x, states[i].y, kBlack, 5.5);
    for (const DubinsState& state : states) keep.markDisk(view.pixelX(state.x), view.pixelY(state.y), 3.0);
    for (std::size_t i = 1; i < states.size(); ++i) {
      const DubinsState& a = states[i - 1];
      const DubinsState& b = states[i];
      Rgb colour = kPathColour;
      if (content.map != nullptr) {
        const auto ground = content.dem->tryHeight(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
        colour = ground ? rampColour(bandFraction(0.5 * (a.z + b.z) - *ground, content.map->parameters()))
                        : Rgb{200, 0, 200};
      }
      view.drawLine(a.x, a.y, b.x, b.y, colour, 3.0);
    }
  }
  if (content.flown != nullptr) {
    const std::vector<FlownSample>& flown = *content.flown;
    for (std::size_t i = 1; i < flown.size(); ++i) {
      view.drawLine(flown[i - 1].x, flown[i - 1].y, flown[i].x, flown[i].y, kFlownColour, 1.5);
      keep.markDisk(view.pixelX(flown[i].x), view.pixelY(flown[i].y), 2.0);
    }
  }
  const PixelBox scaleBar = drawScaleBar(view);
  keep.markBox(scaleBar);
  const LegendContent legend = legendContent(content);
  const auto [textWidth, textHeight] = legendTextSize(legend);
  PixelBox legendBox;
  if (textWidth > 0) {
    legendBox = placeLegend(image.width(), image.height(), textWidth + kLegendPadLeft + kLegendPadRight,
                            textHeight + kLegendPadTop, keep.marks());
    drawLegend(image, content, legend, legendBox);
  }
  if (layout != nullptr) {
    const double perCell = content.dem->geometry().cellSize() / view.metresPerPixel();
    *layout = {legendBox, scaleBar, perCell >= 1.0 ? static_cast<int>(std::lround(perCell)) : 0};
  }
  return image;
}

namespace {

/// One pixel column of a profile chart: the abscissa and the heights drawn over it (NaN where
/// there is none).
struct ProfileColumn {
  double abscissa, z, reference, ground, lower, upper;
};

/// A profile chart (paper Fig. 10b): the band between D- and D+ shaded, the terrain filled, the
/// curves of `columns` (one per pixel column of the plot, abscissa increasing), ticks, axis titles
/// and a legend. `zLabel` names the main curve; the reference curve is drawn when `referenceLabel`
/// is given.
Image drawProfileChart(const std::vector<ProfileColumn>& data, int width, int height,
                       const std::string& xTitle, const char* zLabel, const char* referenceLabel) {
  Image image(width, height);
  const int left = 90;
  const int right = 20;
  const int top = 46;
  const int bottom = 60;
  const int plotWidth = width - left - right;
  const int plotHeight = height - top - bottom;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const ProfileColumn& c : data) {
    for (const double v : {c.z, c.reference, c.ground, c.upper}) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!std::isfinite(lo)) lo = hi = 0.0;
  const double first = data.front().abscissa;
  const double span = std::max(data.back().abscissa - first, 1e-9);
  // Some room below the lowest value so that flat terrain still shows as a filled band.
  const double margin = 0.08 * std::max(hi - lo, 10.0);
  const double yStep = niceTickStep(hi - lo + margin, 6);
  lo = std::floor((lo - margin) / yStep) * yStep;
  hi = std::ceil(hi / yStep) * yStep;
  auto px = [&](double a) { return left + (a - first) / span * plotWidth; };
  auto py = [&](double z) { return top + (hi - z) / (hi - lo) * plotHeight; };

  // Band between D- and D+, terrain filled below the ground line.
  for (std::size_t i = 0; i + 1 < data.size(); ++i) {
    const int x = left + static_cast<int>(i);
    const ProfileColumn& c = data[i];
    if (std::isfinite(c.lower) && std::isfinite(c.upper))
      for (int y = static_cast<int>(py(c.upper)); y <= static_cast<int>(py(c.lower)); ++y)
        image.blend(x, y, {120, 200, 120}, 0.25);
    if (std::isfinite(c.ground))
      for (int y = static_cast<int>(py(c.ground)); y < top + plotHeight; ++y)
        image.blend(x, y, kTerrainColour, 0.55);
  }
  // Grid lines and ticks.
  const double xStep = niceTickStep(span, 8);
  for (double z = lo; z <= hi + 1e-9; z += yStep) {
    const double y = py(z);
    image.line(left, y, left + plotWidth, y, {215, 215, 215}, 1.0);
    image.line(left - 6, y, left, y, kBlack, 1.5);
    const std::string label = formatNumber(z);
    BitmapFont::draw(image, left - 10 - BitmapFont::textWidth(label, 2), static_cast<int>(y) - 7, label,
                     kBlack, 2);
  }
  for (double a = first; a <= first + span + 1e-9; a += xStep) {
    const double x = px(a);
    image.line(x, top, x, top + plotHeight, {215, 215, 215}, 1.0);
    image.line(x, top + plotHeight, x, top + plotHeight + 6, kBlack, 1.5);
    const std::string label = formatNumber(a - first);
    BitmapFont::draw(image, static_cast<int>(x) - BitmapFont::textWidth(label, 2) / 2, top + plotHeight + 10,
                     label, kBlack, 2);
  }
  // Curves.
  auto curve = [&](double ProfileColumn::*member, Rgb colour, double lineWidth, bool dashed) {
    for (std::size_t i = 1; i < data.size(); ++i) {
      const double a = data[i - 1].*member;
      const double b = data[i].*member;
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      if (dashed && (i / 6) % 2 == 1) continue;
      image.line(px(data[i - 1].abscissa), py(a), px(data[i].abscissa), py(b), colour, lineWidth);
    }
  };
  curve(&ProfileColumn::ground, {110, 75, 40}, 1.5, false);
  curve(&ProfileColumn::lower, kMinSurfaceColour, 2.0, true);
  curve(&ProfileColumn::upper, kMaxSurfaceColour, 2.0, true);
  if (referenceLabel != nullptr) curve(&ProfileColumn::reference, kPathColour, 2.0, false);
  curve(&ProfileColumn::z, referenceLabel != nullptr ? kFlownColour : kPathColour, 3.0, false);
  // Frame, axis titles, legend.
  image.line(left, top, left, top + plotHeight, kBlack, 1.5);
  image.line(left, top + plotHeight, left + plotWidth, top + plotHeight, kBlack, 1.5);
  image.line(left, top, left + plotWidth, top, kBlack, 1.0);
  image.line(left + plotWidth, top, left + plotWidth, top + plotHeight, kBlack, 1.0);
  BitmapFont::draw(image, left + (plotWidth - BitmapFont::textWidth(xTitle, 2)) / 2, height - 22, xTitle,
                   kBlack, 2);
  BitmapFont::draw(image, 8, 12, "altitude [m, DEM heights]", kBlack, 2);
  struct Entry {
    const char* label;
    Rgb colour;
  };
  std::vector<Entry> entries;
  if (referenceLabel != nullptr) {
    entries = {{zLabel, kFlownColour}, {referenceLabel, kPathColour}};
  } else {
    entries = {{zLabel, kPathColour}};
  }
  entries.insert(entries.end(),
                 {{"D+", kMaxSurfaceColour}, {"D-", kMinSurfaceColour}, {"terrain", kTerrainColour}});
  int x = left + plotWidth;
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    x -= BitmapFont::textWidth(it->label, 2) + 36;
    image.line(x, 19, x + 24, 19, it->colour, 4.0);
    BitmapFont::draw(image, x + 30, 12, it->label, kBlack, 2);
  }
  return image;
}

/// The heights over (x, y): terrain, D-, D+ (NaN where unknown).
void fillGround(ProfileColumn& column, const ElevationGrid& dem, const SafetyMap& map, double x, double y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  column.ground = dem.tryHeight(x, y).value_or(nan);
  column.lower = map.tryMinSurface(x, y).value_or(nan);
  column.upper = map.tryMaxSurface(x, y).value_or(nan);
}

/// Plot columns for a chart `width` pixels wide (its margins are 110 px).
std::size_t plotColumns(int width) { return static_cast<std::size_t>(std::max(width - 110, 2)); }

}  // namespace

Image renderAltitudeProfile(const ElevationGrid& dem, const SafetyMap& map, const FlightPath& path, int width,
                            int height) {
  const std::size_t columns = plotColumns(width);
  std::vector<ProfileColumn> data(columns + 1);
  for (std::size_t i = 0; i <= columns; ++i) {
    const double s = path.length() * static_cast<double>(i) / static_cast<double>(columns);
    const DubinsState p = path.stateAt(s);
    data[i].abscissa = s;
    data[i].z = p.z;
    data[i].reference = std::numeric_limits<double>::quiet_NaN();
    fillGround(data[i], dem, map, p.x, p.y);
  }
  return drawProfileChart(data, width, height, "distance along path [m]", "path", nullptr);
}

Image renderFlightProfile(const ElevationGrid& dem, const SafetyMap& map,
                          const std::vector<FlownSample>& flight, int width, int height) {
  if (flight.size() < 2) return drawProfileChart({{}, {}}, width, height, "time [s]", "flown", "planned");
  const std::size_t columns = plotColumns(width);
  std::vector<ProfileColumn> data(columns + 1);
  const double t0 = flight.front().time;
  const double duration = flight.back().time - t0;
  std::size_t k = 0;
  for (std::size_t i = 0; i <= columns; ++i) {
    // The sample at or just before this column's time: every column shows a flown state.
    const double t = t0 + duration * static_cast<double>(i) / static_cast<double>(columns);
    while (k + 1 < flight.size() && flight[k + 1].time <= t) ++k;
    const FlownSample& f = flight[k];
    data[i].abscissa = t;
    data[i].z = f.z;
    data[i].reference = f.referenceZ;
    fillGround(data[i], dem, map, f.x, f.y);
  }
  return drawProfileChart(data, width, height, "time [s]", "flown", "planned");
}

}  // namespace stp::render
