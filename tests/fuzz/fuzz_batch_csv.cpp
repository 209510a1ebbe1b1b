// eos-query's batch CSV input, through the real reader and writer (files under $TMPDIR).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../support/test_nets.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "batch.hpp"
#include "fuzz_target.hpp"

namespace {
struct Setup {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("annsph_fuzz_csv_" + std::to_string(::getpid()));
  annsph::eos::AnnEos eos;
  Setup() : eos(make()) {}
  annsph::eos::AnnEos make() {
    std::filesystem::create_directories(dir);
    return annsph::eos::AnnEos(annsph::test::KnownNet().net(), annsph::eos::RangePolicy::Error);
  }
  ~Setup() { std::filesystem::remove_all(dir); }
};
}  // namespace

void annsph::fuzz::fuzz_one(const std::string& input) {
  static Setup s;
  const auto in = s.dir / "in.csv", out = s.dir / "out.csv";
  std::ofstream(in, std::ios::binary) << input;
  (void)annsph::eos::query::batch_csv(s.eos, in.string(), out.string());
}
