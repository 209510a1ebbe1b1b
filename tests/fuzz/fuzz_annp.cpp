// The EOS file format (Cu.EOS.ANNp).
#include <sstream>

#include "annsph/eos/annp_format.hpp"
#include "fuzz_target.hpp"

void annsph::fuzz::fuzz_one(const std::string& input) {
  std::istringstream in(input);
  const auto net = annsph::eos::read_annp(in, "fuzz.ANNp");
  (void)net;
}
