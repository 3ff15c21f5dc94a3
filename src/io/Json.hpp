#pragma once

// Private to src/io and the tool: how the project writes JSON (nlohmann::json). Keys keep the order they were
// added in, the order a person reads a summary or a plan in.

#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

namespace stp::util {

using Json = nlohmann::ordered_json;

/// Pretty-printed with two spaces per level and a final newline. NaN and infinities are written
/// as null (JSON has no NaN); bytes that are not UTF-8 (a file name, a CRS label) become U+FFFD
/// instead of failing the whole file.
inline std::string jsonText(const Json& json) {
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

/// `value` rounded to `digits` significant decimal digits, as printf's %.*g rounds it: the JSON
/// text then carries the digits the value is good for and no more (JSON numbers are written
/// with the fewest digits that read back as the same double). Non-finite values are unchanged.
inline double significantDigits(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return std::strtod(text, nullptr);
}

}  // namespace stp::util
