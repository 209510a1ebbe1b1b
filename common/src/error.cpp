#include "annsph/common/error.hpp"

namespace annsph {

std::string located(const std::string& file, long line, const std::string& msg) {
  return file + ":" + std::to_string(line) + ": " + msg;
}

}  // namespace annsph
