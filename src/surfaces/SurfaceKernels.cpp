#include "SurfaceKernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>

#include "detail/Check.hpp"
#include "stp/Error.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define STP_HAVE_AVX2_DISPATCH 1
#endif

namespace stp::detail {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Output columns are computed in blocks of this many floats: 8 AVX2 registers of accumulators
// (or twice 8 SSE registers on CPUs without AVX2).
constexpr std::ptrdiff_t kBlock = 64;

std::ptrdiff_t roundUp(std::ptrdiff_t n, std::ptrdiff_t to) { return (n + to - 1) / to * to; }

/// A layer copied into a frame of `px` columns and `py` rows of `fill` on every side (and to the
/// right up to a whole number of blocks), with NaN replaced by `fill`.
struct PaddedLayer {
  std::vector<float>& values;
  std::ptrdiff_t px = 0;
  std::ptrdiff_t py = 0;
  std::ptrdiff_t width = 0;

  /// With `negate`, holds -src (and `fill` is taken as given, in the negated domain).
  PaddedLayer(const FloatGrid& src, std::ptrdiff_t padX, std::ptrdiff_t padY, float fill,
              std::vector<float>& storage, bool negate = false)
      : values(storage), px(padX), py(padY), width(padX + roundUp(src.cols(), kBlock) + padX) {
    const std::ptrdiff_t rows = src.rows() + 2 * py;
    values.assign(static_cast<std::size_t>(rows * width), fill);
    const float sign = negate ? -1.0f : 1.0f;
    for (std::ptrdiff_t r = 0; r < src.rows(); ++r) {
      const float* in = src.row(r);
      float* out = values.data() + (r + py) * width + px;
      for (std::ptrdiff_t c = 0; c < src.cols(); ++c) out[c] = std::isnan(in[c]) ? fill : sign * in[c];
    }
  }
  /// Pointer to the sample of column 0 in source row r (r may be off the grid by up to py).
  const float* row(std::ptrdiff_t r) const { return values.data() + (r + py) * width + px; }
};

template <typename Spans>
void extents(const Spans& spans, std::ptrdiff_t& px, std::ptrdiff_t& py) {
  px = 0;
  py = 0;
  for (const auto& s : spans) {
    px = std::max<std::ptrdiff_t>(px, std::max(std::abs(s.dxLo), std::abs(s.dxHi)));
    py = std::max<std::ptrdiff_t>(py, std::abs(s.dy));
  }
}

/// Runs fn(rowBegin, rowEnd) on `threads` contiguous row blocks.
template <typename Fn>
void parallelRows(std::ptrdiff_t rows, int threads, const Fn& fn) {
  const auto count = static_cast<std::ptrdiff_t>(std::max(1, std::min<int>(threads, static_cast<int>(rows))));
  if (count <= 1) {
    fn(std::ptrdiff_t{0}, rows);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(count - 1));
  const std::ptrdiff_t chunk = (rows + count - 1) / count;
  for (std::ptrdiff_t t = 1; t < count; ++t) {
    const std::ptrdiff_t begin = std::min(rows, t * chunk);
    const std::ptrdiff_t end = std::min(rows, begin + chunk);
    workers.emplace_back([&fn, begin, end] { fn(begin, end); });
  }
  fn(std::ptrdiff_t{0}, std::min(rows, chunk));
  for (auto& w : workers) w.join();
}

/// STP_BASELINE_KERNELS=1 in the environment disables the AVX2 path (for tests and benchmarks).
bool forceBaselineKernels() {
  static const bool force = [] {
    const char* v = std::getenv("STP_BASELINE_KERNELS");
    return v != nullptr && v[0] == '1';
  }();
  return force;
}

float roundedWeight(double value, bool roundUp) {
  auto f = static_cast<float>(value);
  if (roundUp && static_cast<double>(f) < value) f = std::nextafter(f, kInf);
  if (!roundUp && static_cast<double>(f) > value) f = std::nextafter(f, -kInf);
  return f;
}

/// Converts a set of offsets per row (a boolean image of half-size n) into spans.
Stencil spansFromMask(const std::vector<char>& mask, int n) {
  Stencil out;
  const int side = 2 * n + 1;
  for (int dy = -n; dy <= n; ++dy) {
    int dx = -n;
    while (dx <= n) {
      if (mask[static_cast<std::size_t>((dy + n) * side + (dx + n))] == 0) {
        ++dx;
        continue;
      }
      const int lo = dx;
      while (dx <= n && mask[static_cast<std::size_t>((dy + n) * side + (dx + n))] != 0) ++dx;
      out.push_back({dy, lo, dx - 1});
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// max-plus: brute force over precomputed offset rows, 32 output columns held in registers while
// every weighted offset of the stencil is applied. Measured faster than a concave-envelope
// sweep at the radii of the shared DEMs (see benchmarks/surfaces_benchmark.cpp).

void maxPlusBlock32(const PaddedLayer& pad, const std::vector<WeightedSpan>& spans, std::ptrdiff_t r,
                    std::ptrdiff_t cb, float* acc) {
#if defined(__SSE2__)
  __m128 a0 = _mm_set1_ps(-kInf), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
  for (const auto& span : spans) {
    const float* s = pad.row(r + span.dy) + cb + span.dxLo;
    const std::size_t n = span.weights.size();
    for (std::size_t k = 0; k < n; ++k) {
      const __m128 w = _mm_set1_ps(span.weights[k]);
      const float* p = s + k;
      a0 = _mm_max_ps(a0, _mm_add_ps(_mm_loadu_ps(p), w));
      a1 = _mm_max_ps(a1, _mm_add_ps(_mm_loadu_ps(p + 4), w));
      a2 = _mm_max_ps(a2, _mm_add_ps(_mm_loadu_ps(p + 8), w));
      a3 = _mm_max_ps(a3, _mm_add_ps(_mm_loadu_ps(p + 12), w));
      a4 = _mm_max_ps(a4, _mm_add_ps(_mm_loadu_ps(p + 16), w));
      a5 = _mm_max_ps(a5, _mm_add_ps(_mm_loadu_ps(p + 20), w));
      a6 = _mm_max_ps(a6, _mm_add_ps(_mm_loadu_ps(p + 24), w));
      a7 = _mm_max_ps(a7, _mm_add_ps(_mm_loadu_ps(p + 28), w));
    }
  }
  _mm_storeu_ps(acc, a0);
  _mm_storeu_ps(acc + 4, a1);
  _mm_storeu_ps(acc + 8, a2);
  _mm_storeu_ps(acc + 12, a3);
  _mm_storeu_ps(acc + 16, a4);
  _mm_storeu_ps(acc + 20, a5);
  _mm_storeu_ps(acc + 24, a6);
  _mm_storeu_ps(acc + 28, a7);
#else
  constexpr std::ptrdiff_t kHalf = 32;
  float a[kHalf];
  std::fill(a, a + kHalf, -kInf);
  for (const auto& span : spans) {
    const float* s = pad.row(r + span.dy) + cb + span.dxLo;
    for (std::size_t k = 0; k < span.weights.size(); ++k) {
      const float w = span.weights[k];
      for (std::ptrdiff_t i = 0; i < kHalf; ++i) {
        const float v = s[static_cast<std::ptrdiff_t>(k) + i] + w;
        a[i] = a[i] > v ? a[i] : v;
      }
    }
  }
  std::copy(a, a + kHalf, acc);
#endif
}

#if defined(STP_HAVE_AVX2_DISPATCH)
// The same operations (IEEE add and max, in the same order per column) on 8 lanes: results are
// bit-identical to the SSE path. Chosen at run time, so the library still runs on baseline x86-64.
__attribute__((target("avx2"))) void maxPlusBlock64Avx2(const PaddedLayer& pad,
                                                        const std::vector<WeightedSpan>& spans,
                                                        std::ptrdiff_t r, std::ptrdiff_t cb, float* acc) {
  __m256 a0 = _mm256_set1_ps(-kInf), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
  for (const auto& span : spans) {
    const float* s = pad.row(r + span.dy) + cb + span.dxLo;
    const std::size_t n = span.weights.size();
    for (std::size_t k = 0; k < n; ++k) {
      const __m256 w = _mm256_set1_ps(span.weights[k]);
      const float* p = s + k;
      a0 = _mm256_max_ps(a0, _mm256_add_ps(_mm256_loadu_ps(p), w));
      a1 = _mm256_max_ps(a1, _mm256_add_ps(_mm256_loadu_ps(p + 8), w));
      a2 = _mm256_max_ps(a2, _mm256_add_ps(_mm256_loadu_ps(p + 16), w));
      a3 = _mm256_max_ps(a3, _mm256_add_ps(_mm256_loadu_ps(p + 24), w));
      a4 = _mm256_max_ps(a4, _mm256_add_ps(_mm256_loadu_ps(p + 32), w));
      a5 = _mm256_max_ps(a5, _mm256_add_ps(_mm256_loadu_ps(p + 40), w));
      a6 = _mm256_max_ps(a6, _mm256_add_ps(_mm256_loadu_ps(p + 48), w));
      a7 = _mm256_max_ps(a7, _mm256_add_ps(_mm256_loadu_ps(p + 56), w));
    }
  }
  _mm256_storeu_ps(acc, a0);
  _mm256_storeu_ps(acc + 8, a1);
  _mm256_storeu_ps(acc + 16, a2);
  _mm256_storeu_ps(acc + 24, a3);
  _mm256_storeu_ps(acc + 32, a4);
  _mm256_storeu_ps(acc + 40, a5);
  _mm256_storeu_ps(acc + 48, a6);
  _mm256_storeu_ps(acc + 56, a7);
}

bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2") != 0;
  return has;
}
#endif

void maxPlusBlock(const PaddedLayer& pad, const std::vector<WeightedSpan>& spans, std::ptrdiff_t r,
                  std::ptrdiff_t cb, float* acc) {
#if defined(STP_HAVE_AVX2_DISPATCH)
  if (cpuHasAvx2() && !forceBaselineKernels()) {
    maxPlusBlock64Avx2(pad, spans, r, cb, acc);
    return;
  }
#endif
  maxPlusBlock32(pad, spans, r, cb, acc);
  maxPlusBlock32(pad, spans, r, cb + 32, acc + 32);
}

// ---------------------------------------------------------------------------------------------
// Running extrema (van Herk / Gil-Werman): a window of width k over a row costs three passes
// whatever k is.

// Extrema with exactly the semantics of maxps/minps (a > b ? a : b), so that the scalar scans and
// the 4-lane combines agree bit for bit.
struct MaxOp {
  static float apply(float a, float b) { return a > b ? a : b; }
#if defined(__SSE2__)
  static __m128 apply4(__m128 a, __m128 b) { return _mm_max_ps(a, b); }
#endif
  static constexpr float identity() { return -kInf; }
};
struct MinOp {
  static float apply(float a, float b) { return a < b ? a : b; }
#if defined(__SSE2__)
  static __m128 apply4(__m128 a, __m128 b) { return _mm_min_ps(a, b); }
#endif
  static constexpr float identity() { return kInf; }
};

/// acc[c] = op(acc[c], x[c]) for c in [0, n).
template <typename Op>
void combineInto(float* acc, const float* x, std::ptrdiff_t n) {
  std::ptrdiff_t c = 0;
#if defined(__SSE2__)
  for (; c + 4 <= n; c += 4) _mm_storeu_ps(acc + c, Op::apply4(_mm_loadu_ps(acc + c), _mm_loadu_ps(x + c)));
#endif
  for (; c < n; ++c) acc[c] = Op::apply(acc[c], x[c]);
}

/// out[c] = op(a[c], b[c]) for c in [0, n).
template <typename Op>
void combine(float* out, const float* a, const float* b, std::ptrdiff_t n) {
  std::ptrdiff_t c = 0;
#if defined(__SSE2__)
  for (; c + 4 <= n; c += 4) _mm_storeu_ps(out + c, Op::apply4(_mm_loadu_ps(a + c), _mm_loadu_ps(b + c)));
#endif
  for (; c < n; ++c) out[c] = Op::apply(a[c], b[c]);
}

struct ReduceBuffers {
  std::vector<float> prefix;
  std::vector<float> suffix;
  std::vector<float> window;
};

/// window[i] = op over x[i .. i + k - 1] for i in [0, n).
template <typename Op>
void runningExtremum(const float* x, std::ptrdiff_t n, std::ptrdiff_t k, ReduceBuffers& buf) {
  const std::ptrdiff_t length = n + k - 1;
  float* g = buf.prefix.data();
  float* h = buf.suffix.data();
  float* w = buf.window.data();
  for (std::ptrdiff_t start = 0; start < length; start += k) {
    const std::ptrdiff_t end = std::min(length, start + k);
    float run = x[start];
    g[start] = run;
    for (std::ptrdiff_t i = start + 1; i < end; ++i) g[i] = run = Op::apply(run, x[i]);
    run = x[end - 1];
    h[end - 1] = run;
    for (std::ptrdiff_t i = end - 2; i >= start; --i) h[i] = run = Op::apply(run, x[i]);
  }
  combine<Op>(w, h, g + (k - 1), n);
}

template <typename Op>
void reduceRows(const PaddedLayer& pad, const Stencil& stencil, std::ptrdiff_t cols, std::ptrdiff_t r0,
                std::ptrdiff_t r1, FloatGrid& out) {
  ReduceBuffers buf;
  const std::size_t bufSize = static_cast<std::size_t>(pad.width + 1);
  buf.prefix.resize(bufSize);
  buf.suffix.resize(bufSize);
  buf.window.resize(bufSize);
  std::vector<float> acc(static_cast<std::size_t>(cols));
  for (std::ptrdiff_t r = r0; r < r1; ++r) {
    std::fill(acc.begin(), acc.end(), Op::identity());
    std::size_t i = 0;
    while (i < stencil.size()) {
      // One stencil row: its spans share the source row; spans of equal width share one pass.
      std::size_t j = i;
      while (j < stencil.size() && stencil[j].dy == stencil[i].dy) ++j;
      const float* s = pad.row(r + stencil[i].dy);
      for (std::size_t a = i; a < j; ++a) {
        const std::ptrdiff_t k = stencil[a].dxHi - stencil[a].dxLo + 1;
        bool done = false;
        for (std::size_t b = i; b < a; ++b) done = done || (stencil[b].dxHi - stencil[b].dxLo + 1 == k);
        if (done) continue;
        if (k <= 4) {
          for (std::size_t b = a; b < j; ++b) {
            if (stencil[b].dxHi - stencil[b].dxLo + 1 != k) continue;
            for (int dx = stencil[b].dxLo; dx <= stencil[b].dxHi; ++dx)
              combineInto<Op>(acc.data(), s + dx, cols);
          }
          continue;
        }
        int minLo = stencil[a].dxLo;
        int maxLo = stencil[a].dxLo;
        for (std::size_t b = a; b < j; ++b) {
          if (stencil[b].dxHi - stencil[b].dxLo + 1 != k) continue;
          minLo = std::min(minLo, stencil[b].dxLo);
          maxLo = std::max(maxLo, stencil[b].dxLo);
        }
        runningExtremum<Op>(s + minLo, cols + maxLo - minLo, k, buf);
        for (std::size_t b = a; b < j; ++b) {
          if (stencil[b].dxHi - stencil[b].dxLo + 1 != k) continue;
          combineInto<Op>(acc.data(), buf.window.data() + (stencil[b].dxLo - minLo), cols);
        }
      }
      i = j;
    }
    std::copy(acc.begin(), acc.end(), out.row(r));
  }
}

}  // namespace

void requireStencilBudget(double radius, double cellSize, const char* what) {
  if (radius / cellSize > kMaxRadiusCells) {
    throw ResourceLimitError(std::string(what) + " of " + std::to_string(radius) + " m spans " +
                             std::to_string(radius / cellSize) + " cells of " + std::to_string(cellSize) +
                             " m; at most " + std::to_string(static_cast<int>(kMaxRadiusCells)) +
                             " are supported");
  }
}

Stencil diskStencil(double radius, double cellSize) {
  const int n = static_cast<int>(std::floor(radius / cellSize)) + 1;
  const int side = 2 * n + 1;
  std::vector<char> mask(static_cast<std::size_t>(side * side), 0);
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      mask[static_cast<std::size_t>((dy + n) * side + (dx + n))] =
          withinRadius(dx, dy, cellSize, radius) ? 1 : 0;
    }
  }
  return spansFromMask(mask, n);
}

Stencil ringStencil(double radius, double cellSize) {
  // A patch [a, a+1] x [b, b+1] (in cells) meets the circle iff its nearest point is within the
  // radius and its farthest corner is not inside it.
  const int n = static_cast<int>(std::floor(radius / cellSize)) + 2;
  const int side = 2 * n + 1;
  std::vector<char> mask(static_cast<std::size_t>(side * side), 0);
  for (int b = -n; b < n; ++b) {
    for (int a = -n; a < n; ++a) {
      const long nearX = a > 0 ? a : (a + 1 < 0 ? -(a + 1) : 0);
      const long nearY = b > 0 ? b : (b + 1 < 0 ? -(b + 1) : 0);
      const long farX = std::max(std::abs(a), std::abs(a + 1));
      const long farY = std::max(std::abs(b), std::abs(b + 1));
      if (!withinRadius(nearX, nearY, cellSize, radius)) continue;
      const double fx = static_cast<double>(farX) * cellSize;
      const double fy = static_cast<double>(farY) * cellSize;
      if (fx * fx + fy * fy < radius * radius) continue;
      for (int cy = b; cy <= b + 1; ++cy) {
        for (int cx = a; cx <= a + 1; ++cx) mask[static_cast<std::size_t>((cy + n) * side + (cx + n))] = 1;
      }
    }
  }
  return spansFromMask(mask, n);
}

Stencil squareStencil(int halfWidth) {
  Stencil out;
  for (int dy = -halfWidth; dy <= halfWidth; ++dy) out.push_back({dy, -halfWidth, halfWidth});
  return out;
}

std::vector<WeightedSpan> offsetArcs(double clearance, double cellSize, bool shrunk, bool roundUp) {
  std::vector<WeightedSpan> out;
  const int n = static_cast<int>(std::floor(clearance / cellSize)) + 1;
  const double d2 = clearance * clearance;
  for (int dy = -n; dy <= n; ++dy) {
    WeightedSpan span;
    span.dy = dy;
    bool any = false;
    for (int dx = -n; dx <= n; ++dx) {
      const long ex = shrunk ? std::abs(dx) + 1 : dx;
      const long ey = shrunk ? std::abs(dy) + 1 : dy;
      if (!withinRadius(ex, ey, cellSize, clearance)) {
        STP_CHECK(!any || dx > 0);  // the offsets within d form one chord per row
        continue;
      }
      if (!any) span.dxLo = dx;
      any = true;
      span.dxHi = dx;
      const double x = static_cast<double>(ex) * cellSize;
      const double y = static_cast<double>(ey) * cellSize;
      span.weights.push_back(roundedWeight(std::sqrt(std::max(0.0, d2 - x * x - y * y)), roundUp));
    }
    if (any) out.push_back(std::move(span));
  }
  return out;
}

void maxPlusPadded(const PaddedLayer& pad, const std::vector<WeightedSpan>& spans, FloatGrid& out,
                   int threads, bool negateOutput) {
  const std::ptrdiff_t cols = out.cols();
  const std::ptrdiff_t blocks = roundUp(cols, kBlock);
  parallelRows(out.rows(), threads, [&](std::ptrdiff_t r0, std::ptrdiff_t r1) {
    std::vector<float> acc(static_cast<std::size_t>(blocks));
    for (std::ptrdiff_t r = r0; r < r1; ++r) {
      for (std::ptrdiff_t cb = 0; cb < blocks; cb += kBlock) maxPlusBlock(pad, spans, r, cb, acc.data() + cb);
      float* o = out.row(r);
      if (negateOutput) {
        for (std::ptrdiff_t c = 0; c < cols; ++c) o[c] = -acc[static_cast<std::size_t>(c)];
      } else {
        std::copy(acc.begin(), acc.begin() + cols, o);
      }
    }
  });
}

void maxPlus(const FloatGrid& src, float fill, const std::vector<WeightedSpan>& spans, FloatGrid& out,
             int threads, Workspace& workspace) {
  STP_CHECK(out.geometry() == src.geometry());
  std::ptrdiff_t px = 0;
  std::ptrdiff_t py = 0;
  extents(spans, px, py);
  const PaddedLayer pad(src, px, py, fill, workspace.padded);
  maxPlusPadded(pad, spans, out, threads, false);
}

void stencilReduce(const FloatGrid& src, float fill, const Stencil& stencil, Reduction reduction,
                   FloatGrid& out, int threads, Workspace& workspace) {
  STP_CHECK(out.geometry() == src.geometry());
  std::ptrdiff_t px = 0;
  std::ptrdiff_t py = 0;
  extents(stencil, px, py);
  // Small stencils: the register-blocked brute force with zero weights (a min as the max of the
  // negated layer; negation and adding 0 are exact). Large ones: van Herk per chord, whose cost
  // grows with the number of chords, not of taps. The crossover (taps = 27 chords, about 17 cells
  // of disk radius) is measured on the shared DEMs and the 2 m grid.
  std::size_t taps = 0;
  std::size_t chords = 0;
  for (std::size_t i = 0; i < stencil.size(); ++i) {
    taps += static_cast<std::size_t>(stencil[i].dxHi - stencil[i].dxLo + 1);
    if (i == 0 || stencil[i].dy != stencil[i - 1].dy) ++chords;
  }
  if (taps < 27 * chords) {
    std::vector<WeightedSpan> spans;
    spans.reserve(stencil.size());
    for (const Span& span : stencil) {
      spans.push_back({span.dy, span.dxLo, span.dxHi,
                       std::vector<float>(static_cast<std::size_t>(span.dxHi - span.dxLo + 1), 0.0f)});
    }
    const bool negate = reduction == Reduction::kMin;
    const PaddedLayer pad(src, px, py, negate ? -fill : fill, workspace.padded, negate);
    maxPlusPadded(pad, spans, out, threads, negate);
    return;
  }
  const PaddedLayer pad(src, px, py, fill, workspace.padded);
  parallelRows(src.rows(), threads, [&](std::ptrdiff_t r0, std::ptrdiff_t r1) {
    if (reduction == Reduction::kMax) {
      reduceRows<MaxOp>(pad, stencil, src.cols(), r0, r1, out);
    } else {
      reduceRows<MinOp>(pad, stencil, src.cols(), r0, r1, out);
    }
  });
}

std::vector<WeightedSpan> clearanceArcs(double clearance, double cellSize, bool ceiling,
                                        TerrainModel terrain) {
  // Ceiling: the far-corner kernel under the bilinear model, weights rounded down; floor: the
  // plain disk (the bilinear floor takes its 3 x 3 maxima around it), weights rounded up.
  if (ceiling) return offsetArcs(clearance, cellSize, terrain == TerrainModel::kBilinear, false);
  return offsetArcs(clearance, cellSize, false, true);
}

Stencil loiterStencil(double radius, double cellSize, LoiterTest test) {
  return test == LoiterTest::kDisk ? diskStencil(radius, cellSize) : ringStencil(radius, cellSize);
}

std::ptrdiff_t reach(const Stencil& stencil) {
  std::ptrdiff_t px = 0;
  std::ptrdiff_t py = 0;
  extents(stencil, px, py);
  return std::max(px, py);
}

std::ptrdiff_t reach(const std::vector<WeightedSpan>& spans) {
  std::ptrdiff_t px = 0;
  std::ptrdiff_t py = 0;
  extents(spans, px, py);
  return std::max(px, py);
}

std::size_t markLoiterCentres(const FloatGrid& floor, const FloatGrid& ceiling, FloatGrid& altitude,
                              MaskGrid& valid) {
  STP_CHECK(floor.geometry() == ceiling.geometry() && altitude.geometry() == floor.geometry() &&
            valid.geometry() == floor.geometry());
  std::fill(altitude.data(), altitude.data() + altitude.size(), std::numeric_limits<float>::quiet_NaN());
  const float* lo = floor.data();
  const float* hi = ceiling.data();
  float* alt = altitude.data();
  std::uint8_t* ok = valid.data();
  std::size_t count = 0;
  for (std::size_t i = 0; i < valid.size(); ++i) {
    ok[i] = 0;
    // Eq. valid_position; NaN compares false, so unknown layers are never valid.
    if (hi[i] > lo[i]) {
      ok[i] = 1;
      ++count;
      // Eq. safe_goal_position_surface, in double so that the midpoint stays inside the band.
      alt[i] = static_cast<float>(0.5 * (static_cast<double>(lo[i]) + static_cast<double>(hi[i])));
    }
  }
  return count;
}

void infinitiesToNan(FloatGrid& layer) {
  float* v = layer.data();
  for (std::size_t i = 0; i < layer.size(); ++i) {
    if (std::isinf(v[i])) v[i] = std::numeric_limits<float>::quiet_NaN();
  }
}

}  // namespace stp::detail
