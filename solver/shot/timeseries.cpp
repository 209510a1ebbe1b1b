#include "timeseries.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "annsph/common/atomic_file.hpp"

namespace annsph::shot {
namespace fs = std::filesystem;
namespace {
constexpr const char* kTimeFormat = "%.9e";  // the time column of row()
double as_written(double t) {
  char b[64];
  std::snprintf(b, sizeof b, kTimeFormat, t);
  return std::strtod(b, nullptr);
}
// The rows from before t (compared as written, so that rounding cannot keep or drop one wrongly):
// the resumed run writes the row at t itself if its cadence has one there (output_schedule.cpp).
void drop_rows_from(const std::string& path, double t) {
  const double limit = as_written(t);
  std::ifstream in(path);
  std::string line, kept;
  while (std::getline(in, line)) {
    const bool header = !line.empty() && !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-');
    if (header || std::strtod(line.c_str(), nullptr) < limit) kept += line + "\n";
  }
  write_text_atomically(path, [&](std::ostream& o) { o << kept; });
}
}  // namespace

Timeseries::Timeseries(const std::string& dir, bool writer, bool resumed, double resumed_at) : writer_(writer) {
  if (!writer_) return;
  const std::string path = (fs::path(dir) / "timeseries.csv").string();
  std::error_code ec;
  if (resumed && fs::exists(path, ec)) drop_rows_from(path, resumed_at);
  out_ = open_output_stream(path, resumed);
  if (!resumed)
    *out_ << "time_s,kinetic_energy_J,internal_energy_J,length_m,face_diameter_m,max_von_mises_Pa,max_temperature_K\n";
}

void Timeseries::row(run::Simulation& sim) {
  const run::Diagnostics d = sim.diagnostics();  // collective
  const double L = sim.rod_length(), D = sim.face_diameter();
  if (!writer_) return;
  char b[256];
  std::snprintf(b, sizeof b, "%.9e,%.9e,%.9e,%.9e,%.9e,%.6e,%.6e\n", sim.time(), d.kinetic, d.internal, L, D,
                d.max_von_mises, d.max_temperature);
  *out_ << b << std::flush;  // a killed run keeps its history up to the last row
}

void Timeseries::close() {
  if (writer_) out_.reset();
}

}  // namespace annsph::shot
