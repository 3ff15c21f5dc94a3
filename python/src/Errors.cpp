#include <Python.h>

#include <array>
#include <exception>

#include "Bindings.hpp"
#include "stp/Error.hpp"
#include "stp/safety/LoiterPlacement.hpp"

namespace stp::python {
namespace {

// One Python class per ErrorCode, in the enum's order; created once and kept for the process.
constexpr std::size_t kCodeCount = 8;
std::array<PyObject*, kCodeCount> errorClasses{};

// Raises `error` as the class of its code, with the library's message and the code as `code`;
// a LoiterPlacementError also carries why (`reason`) and the nearest valid loiter.
void raise(const Error& error, const LoiterPlacementError* placement) {
  PyObject* type = errorClasses.at(static_cast<std::size_t>(error.code()));
  try {
    py::object instance = py::reinterpret_borrow<py::object>(type)(error.what());
    instance.attr("code") = toString(error.code());
    if (placement != nullptr) {
      instance.attr("reason") = toString(placement->reason());
      instance.attr("nearest_valid") =
          placement->nearestValid() ? py::cast(*placement->nearestValid()) : py::none();
    }
    PyErr_SetObject(type, instance.ptr());
  } catch (py::error_already_set& failure) {
    failure.restore();
  }
}

PyObject* newClass(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("safe_terrain_planner.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(type));
  return type;
}

}  // namespace

void bindErrors(py::module_& m) {
  PyObject* base =
      newClass(m, "Error",
               "Base of every error the library raises on misuse or bad input (stp::Error).\n"
               "str(e) is the library's message, which starts with the code; e.code is the\n"
               "code's name (\"io\", \"invalid-argument\", ...). Planning outcomes are statuses.",
               PyExc_RuntimeError);
  auto withBase = [&](PyObject* other) {
    return other == nullptr ? py::reinterpret_borrow<py::object>(base)
                            : py::object(py::make_tuple(py::handle(base), py::handle(other)));
  };
  struct Family {
    ErrorCode code;
    const char* name;
    const char* doc;
    PyObject* extraBase;
  };
  const Family families[] = {
      {ErrorCode::kIo, "IoError", "A file could not be opened, read or written (stp::IoError).",
       PyExc_OSError},
      {ErrorCode::kUnsupportedFormat, "UnsupportedFormatError",
       "A readable file that is not a raster or path file the library accepts.", nullptr},
      {ErrorCode::kGeoreference, "GeoreferenceError",
       "A missing, rotated, sheared, non-square or non-metric georeference, or an unusable CRS.", nullptr},
      {ErrorCode::kInvalidArgument, "InvalidArgumentError",
       "A parameter outside its documented domain (NaN, a negative radius, ...).", PyExc_ValueError},
      {ErrorCode::kOffMap, "OffMapError", "A coordinate or cell outside the grid.", nullptr},
      {ErrorCode::kNodata, "NodataError", "A query that needs a cell without data.", nullptr},
      {ErrorCode::kResourceLimit, "ResourceLimitError",
       "An input that would exceed a configured budget (cells, memory, samples).", nullptr},
      {ErrorCode::kUnsafeLoiter, "LoiterPlacementError",
       "A loiter centre without a safe circle. e.reason is \"off-map\", \"unknown-terrain\" or\n"
       "\"band-too-narrow\"; e.nearest_valid is the nearest valid Loiter (same direction) or None.",
       nullptr},
  };
  for (const Family& family : families) {
    py::object bases = withBase(family.extraBase);
    errorClasses.at(static_cast<std::size_t>(family.code)) =
        newClass(m, family.name, family.doc, bases.ptr());
  }
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const LoiterPlacementError& error) {
      raise(error, &error);
    } catch (const Error& error) {
      raise(error, nullptr);
    }
  });
}

}  // namespace stp::python
