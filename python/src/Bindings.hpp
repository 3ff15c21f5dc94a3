#pragma once

#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <tuple>
#include <vector>

#include "stp/Error.hpp"
#include "stp/grid/Grid.hpp"

/// The pieces of the extension module safe_terrain_planner._core, one function per library module.
/// The bindings use the installed library's public headers only: they are a user of the library.
namespace stp::python {

namespace py = pybind11;

void bindErrors(py::module_& m);
void bindGrid(py::module_& m);
void bindSurfaces(py::module_& m);
void bindDubins(py::module_& m);
void bindPlanner(py::module_& m);
void bindIo(py::module_& m);
void bindTracking(py::module_& m);
void bindSim(py::module_& m);

/// A cell as the tuple (col, row), or None.
inline std::optional<std::tuple<std::ptrdiff_t, std::ptrdiff_t>> colRow(
    const std::optional<CellIndex>& cell) {
  if (!cell) return std::nullopt;
  return std::make_tuple(cell->col, cell->row);
}

/// A read-only numpy view (rows x cols, row-major, row 0 north) of a grid's values without a copy.
/// `owner` is the Python object that owns the grid: the array keeps it alive.
template <typename T>
py::array_t<T> readOnlyView(const Grid<T>& grid, py::handle owner) {
  const auto rows = static_cast<py::ssize_t>(grid.rows());
  const auto cols = static_cast<py::ssize_t>(grid.cols());
  const auto itemSize = static_cast<py::ssize_t>(sizeof(T));
  py::array_t<T> view({rows, cols}, {cols * itemSize, itemSize}, grid.data(), owner);
  view.attr("flags").attr("writeable") = false;
  return view;
}

/// f(x[i], y[i]) for arrays x and y of one shape [m], as a float64 array of that shape with NaN where f
/// gives nullopt; the loop runs without the GIL. Throws InvalidArgumentError when the shapes differ.
template <typename Query>
py::array_t<double> sampleAt(const py::array_t<double, py::array::c_style | py::array::forcecast>& x,
                             const py::array_t<double, py::array::c_style | py::array::forcecast>& y,
                             Query&& query) {
  if (x.ndim() != y.ndim() || !std::equal(x.shape(), x.shape() + x.ndim(), y.shape())) {
    throw InvalidArgumentError("x and y must have the same shape");
  }
  py::array_t<double> out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
  const double* xs = x.data();
  const double* ys = y.data();
  double* values = out.mutable_data();
  const auto n = static_cast<std::size_t>(x.size());
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const std::optional<double> v = query(xs[i], ys[i]);
      values[i] = v ? *v : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return out;
}

}  // namespace stp::python
