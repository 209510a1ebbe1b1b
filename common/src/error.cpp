#include "annsph/common/error.hpp"

#include <cstdio>

namespace annsph {

std::string shorten(const std::string& value, std::size_t max) {
  std::string o;
  for (std::size_t i = 0; i < value.size() && i < max; ++i) {
    const unsigned char ch = static_cast<unsigned char>(value[i]);
    if (ch < 0x20 || ch == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", ch);
      o += b;
    } else {
      o += static_cast<char>(ch);
    }
  }
  if (value.size() > max) o += "... (" + std::to_string(value.size()) + " bytes)";
  return o;
}

std::string located(const std::string& file, long line, const std::string& msg) {
  return file + ":" + std::to_string(line) + ": " + msg;
}

}  // namespace annsph
