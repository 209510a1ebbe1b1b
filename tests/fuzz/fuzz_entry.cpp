#include <cstddef>
#include <cstdint>

#include "annsph/common/error.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    annsph::fuzz::fuzz_one(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const annsph::InputError&) {
  }
  return 0;
}
