#pragma once

// Private to src/: a minimal streaming JSON writer for summaries and exports. Numbers are
// written with round-trip precision; non-finite numbers become null (JSON has no NaN).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace stp::util {

class JsonWriter {
 public:
  /// `indent` > 0 pretty-prints with that many spaces per level.
  explicit JsonWriter(int indent = 2) : indent_(indent) {}

  JsonWriter& beginObject() { return open('{'); }
  JsonWriter& endObject() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }

  /// Starts a member inside an object; follow it with exactly one value or container.
  JsonWriter& key(const std::string& name) {
    separate();
    writeString(name);
    out_ += indent_ > 0 ? ": " : ":";
    pendingKey_ = true;
    return *this;
  }

  JsonWriter& value(const std::string& text) {
    separate();
    writeString(text);
    return *this;
  }
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& value(bool flag) {
    separate();
    out_ += flag ? "true" : "false";
    return *this;
  }
  JsonWriter& value(double number, int significantDigits = 17) {
    separate();
    if (!std::isfinite(number)) {
      out_ += "null";
      return *this;
    }
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, number);
    out_ += buffer;
    return *this;
  }
  JsonWriter& value(long long number) {
    separate();
    out_ += std::to_string(number);
    return *this;
  }
  JsonWriter& value(int number) { return value(static_cast<long long>(number)); }
  JsonWriter& value(std::size_t number) { return value(static_cast<long long>(number)); }
  JsonWriter& value(long number) { return value(static_cast<long long>(number)); }

  const std::string& str() const { return out_; }

 private:
  JsonWriter& open(char bracket) {
    separate();
    out_ += bracket;
    firstInLevel_.push_back(true);
    return *this;
  }
  JsonWriter& close(char bracket) {
    const bool empty = firstInLevel_.back();
    firstInLevel_.pop_back();
    if (!empty) newline();
    out_ += bracket;
    return *this;
  }
  void separate() {
    if (pendingKey_) {
      pendingKey_ = false;
      return;
    }
    if (firstInLevel_.empty()) return;
    if (!firstInLevel_.back()) out_ += ',';
    firstInLevel_.back() = false;
    newline();
  }
  void newline() {
    if (indent_ <= 0) return;
    out_ += '\n';
    out_.append(firstInLevel_.size() * static_cast<std::size_t>(indent_), ' ');
  }
  void writeString(const std::string& text) {
    out_ += '"';
    for (const char c : text) {
      switch (c) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\r':
          out_ += "\\r";
          break;
        case '\t':
          out_ += "\\t";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x",
                          static_cast<unsigned>(static_cast<unsigned char>(c)));
            out_ += buffer;
          } else {
            out_ += c;
          }
      }
    }
    out_ += '"';
  }

  int indent_;
  std::string out_;
  std::vector<bool> firstInLevel_;
  bool pendingKey_ = false;
};

}  // namespace stp::util
