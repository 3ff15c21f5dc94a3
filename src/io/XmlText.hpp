#pragma once

// Private to src/io: text for the XML the writers produce by hand (KML, GDAL VRT).

#include <string>

namespace stp::detail {

/// `text` as XML character data or a quoted attribute value: & < > " escaped.
inline std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace stp::detail
