#pragma once

// Private to src/io: files that readers see whole or not at all (tile folders, mosaics, manifests).

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "stp/Error.hpp"

namespace stp::detail {

/// This machine's name, as temporary names carry it.
inline std::string hostName() {
  char name[HOST_NAME_MAX + 1] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown-host";
  return name;
}

/// A name no other writer uses at the same time, on this machine or another one sharing the
/// folder: "<host>-<pid>-<n>", this process and a counter.
inline std::string uniqueSuffix() {
  static std::atomic<unsigned long> counter{0};
  return hostName() + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

/// What the temporary files and folders of writeFileAtomically and of tile writers are named:
/// "<final name>.partial-<uniqueSuffix()>".
inline constexpr const char* kPartialSuffix = ".partial-";

/// Whether `name` is the temporary file or folder of a writer on this machine whose process is
/// gone (killed, or crashed): nobody will finish or remove it. A writer on another machine cannot
/// be asked, so its temporaries are never stale here; names of any other form are not either.
inline bool isStalePartial(const std::string& name) {
  const std::size_t at = name.rfind(kPartialSuffix);
  if (at == std::string::npos) return false;
  const std::string suffix = name.substr(at + std::char_traits<char>::length(kPartialSuffix));
  const std::size_t counterDash = suffix.rfind('-');
  if (counterDash == std::string::npos || counterDash == 0) return false;
  const std::size_t pidDash = suffix.rfind('-', counterDash - 1);
  if (pidDash == std::string::npos || suffix.substr(0, pidDash) != hostName()) return false;
  const std::string pidText = suffix.substr(pidDash + 1, counterDash - pidDash - 1);
  char* end = nullptr;
  const long pid = std::strtol(pidText.c_str(), &end, 10);
  if (pidText.empty() || *end != '\0' || pid <= 0 || pid > INT_MAX) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

/// Removes the stale temporaries (isStalePartial) directly in `folder` and returns how many.
/// Throws IoError when the folder cannot be listed.
inline std::size_t removeStalePartials(const std::filesystem::path& folder) {
  std::error_code error;
  std::size_t removed = 0;
  for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (!isStalePartial(it->path().filename().string())) continue;
    std::error_code ignored;
    if (std::filesystem::remove_all(it->path(), ignored) > 0) ++removed;
  }
  if (error) throw IoError("cannot list '" + folder.string() + "': " + error.message());
  return removed;
}

/// Writes `text` to `path` through a temporary file and a rename, so that a reader sees the old
/// file or the whole new one. Throws IoError when it cannot.
inline void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + kPartialSuffix + uniqueSuffix();
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw IoError("cannot write '" + temporary.string() + "'");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw IoError("cannot rename a temporary file to '" + path.string() + "'");
  }
}

}  // namespace stp::detail
