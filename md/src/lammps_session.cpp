#include "lammps_session.hpp"

#include "annsph/common/atomic_file.hpp"
#include "lammps_failure_report.hpp"
#include "lammps_input.hpp"

#define LAMMPS_LIB_MPI 1  // before library.h: declares lammps_open() with a communicator
#include <library.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace annsph::md {

LammpsSession::LammpsSession(MPI_Comm comm, const std::string& log_file) : log_(log_file) {
  std::vector<std::string> args{"annsph-md", "-screen", "none", "-log", log_file, "-nocite"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  prepare_output_file(log_file);  // LAMMPS fopen()s it: a symlink planted there is refused first
  lammps_command_started(log_file, "(starting LAMMPS)");
  lmp_ = lammps_open(static_cast<int>(argv.size()), argv.data(), comm, nullptr);
  lammps_command_finished();
  if (!lmp_) throw std::runtime_error("LAMMPS could not be started (log: " + log_file + ")");
}

LammpsSession::~LammpsSession() {
  if (lmp_) lammps_close(lmp_);
}

void LammpsSession::check(const std::string& what) {
  if (lammps_has_error(lmp_)) {
    char buf[2048] = {0};
    lammps_get_last_error_message(lmp_, buf, sizeof buf);
    lammps_command_started(log_, what);
    lammps_command_finished();
    throw std::runtime_error("LAMMPS failed in run " + std::filesystem::path(log_).stem().string() + ", command '" +
                             what + "': " + buf + " (log: " + log_ + ")");
  }
}

void LammpsSession::command(const std::string& cmd) {
  check_single_command(cmd);
  lammps_command_started(log_, cmd);
  lammps_command(lmp_, cmd.c_str());
  lammps_command_finished();
  check(cmd);
}

void LammpsSession::commands(const std::string& block) {
  std::istringstream in(block);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t") != std::string::npos) command(line);
}

double LammpsSession::thermo(const char* keyword) { return lammps_get_thermo(lmp_, keyword); }

double LammpsSession::fix_scalar(const char* id) {
  auto* p = static_cast<double*>(lammps_extract_fix(lmp_, id, 0 /*global*/, 0 /*scalar*/, 0, 0));
  check(std::string("extract fix ") + id);
  if (!p) throw std::runtime_error(std::string("LAMMPS fix ") + id + " has no global scalar");
  const double v = *p;
  lammps_free(p);
  return v;
}

double LammpsSession::fix_vector(const char* id, int i) {
  auto* p = static_cast<double*>(lammps_extract_fix(lmp_, id, 0 /*global*/, 1 /*vector*/, i, 0));
  check(std::string("extract fix ") + id);
  if (!p) throw std::runtime_error(std::string("LAMMPS fix ") + id + " has no global vector entry");
  const double v = *p;
  lammps_free(p);
  return v;
}

double LammpsSession::natoms() { return lammps_get_natoms(lmp_); }
int LammpsSession::version() { return lammps_version(lmp_); }

}  // namespace annsph::md
