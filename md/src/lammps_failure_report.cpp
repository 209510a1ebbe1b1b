#include "lammps_failure_report.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "annsph/common/error.hpp"

namespace annsph::md {

namespace {
// Process-wide by nature: the process is ending and no caller is left to pass the state to.
struct InFlight {
  bool active = false;
  std::string log, command;
};
InFlight& in_flight() {
  static InFlight s;
  return s;
}
const char* g_tool = "md";
void at_exit() { report_lammps_failure(g_tool); }
}  // namespace

void lammps_command_started(const std::string& log_file, const std::string& command) {
  auto& s = in_flight();
  s.active = true;
  s.log = log_file;
  s.command = command;
}

void lammps_command_finished() { in_flight().active = false; }

std::string lammps_log_error(const std::string& log_file) {
  std::ifstream in(log_file, std::ios::binary);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ERROR", 0) != 0) continue;
    if (const auto k = line.find("Last command:"); k != std::string::npos) line.erase(k);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    return line;
  }
  return "";
}

bool report_lammps_failure(const char* tool, const std::string& message) {
  auto& s = in_flight();
  if (!s.active) return false;
  s.active = false;  // once: MPI_Abort may be followed by exit handlers
  std::fflush(nullptr);  // LAMMPS's log buffers, before reading the log
  std::string why = message.empty() ? lammps_log_error(s.log) : message;
  if (why.empty()) why = "no ERROR line in the log";
  const std::string run = std::filesystem::path(s.log).stem().string();
  std::fprintf(stderr, "%s: error: LAMMPS failed in run %s, command '%s': %s (log: %s)\n", tool, run.c_str(),
               shorten(s.command, 300).c_str(), shorten(why, 500).c_str(), s.log.c_str());
  std::fflush(stderr);
  return true;
}

void install_lammps_exit_report(const char* tool) {
  g_tool = tool;
  std::atexit(at_exit);
}

}  // namespace annsph::md
