#pragma once
// One exception type for everything a user can get wrong (files, JSON, CLI values), so front
// ends can print it and exit 2 instead of crashing; programming errors stay assertions.
#include <stdexcept>
#include <string>

namespace annsph {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE:LINE: what was expected" -- the format compilers use, so editors can jump to it.
[[nodiscard]] std::string located(const std::string& file, long line, const std::string& msg);

// A value quoted in an error message: at most `max` bytes, control characters escaped, and the
// full length said when cut, so a hostile 200 kB token does not flood the terminal.
[[nodiscard]] std::string shorten(const std::string& value, std::size_t max = 120);

}  // namespace annsph
