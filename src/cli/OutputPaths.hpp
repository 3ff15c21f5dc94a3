#pragma once

// Private to the stp CLI: refusing an output path that cannot be written before any work is
// spent on what would go there (loading, computing layers, planning). Nothing is created here.

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "stp/Error.hpp"

namespace stp::cli {

namespace detail {

/// Whether `path` exists; a component that is not a folder ("/dev/null/x") means it does not.
inline bool exists(const std::filesystem::path& path) {
  std::error_code ignored;
  return std::filesystem::exists(path, ignored);
}

/// IoError naming `what` when the existing folder `folder` does not let us create files in it.
inline void requireWritableFolder(const std::filesystem::path& folder, const std::string& what) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw IoError("cannot write " + what + ": '" + folder.string() + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw IoError("cannot write " + what + ": '" + folder.string() + "': " + std::strerror(errno));
}

}  // namespace detail

/// Throws IoError naming `dir` when the output folder `dir` can neither be used nor created:
/// it exists and is not a writable folder, or its nearest existing ancestor is not one.
inline void checkOutputFolder(const std::string& dir) {
  const std::string what = "the output folder '" + dir + "'";
  std::filesystem::path existing(dir);
  while (!existing.empty() && !detail::exists(existing)) existing = existing.parent_path();
  detail::requireWritableFolder(existing.empty() ? std::filesystem::path(".") : existing, what);
}

/// Throws IoError naming `file` when the output file `file` cannot be written: it is a folder
/// or a file we may not write, or the folder it would go into does not exist or is not writable.
inline void checkOutputFile(const std::string& file) {
  const std::string what = "'" + file + "'";
  const std::filesystem::path path(file);
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw IoError("cannot write " + what + ": it is a folder");
  if (detail::exists(path)) {
    if (::access(path.c_str(), W_OK) != 0)
      throw IoError("cannot write " + what + ": " + std::strerror(errno));
    return;
  }
  const std::filesystem::path folder =
      path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!detail::exists(folder))
    throw IoError("cannot write " + what + ": the folder '" + folder.string() + "' does not exist");
  detail::requireWritableFolder(folder, what);
}

}  // namespace stp::cli
