#pragma once
// RAII over one LAMMPS instance through its C library interface, on a given communicator.
// The screen goes to a per-run log file, never the terminal. Debian's LAMMPS 20220106 is built
// without C++ exceptions (lammps_config_has_exceptions() == 0), so a failing command ends the
// process with LAMMPS's message in that log; our config validation runs first so that this
// does not happen for user mistakes, and lammps_failure_report.hpp names the run, the command
// and the log's message when it does. Commands are single lines without control characters.
#include <mpi.h>

#include <string>

namespace annsph::md {

class LammpsSession {
 public:
  LammpsSession(MPI_Comm comm, const std::string& log_file);
  ~LammpsSession();
  LammpsSession(const LammpsSession&) = delete;
  LammpsSession& operator=(const LammpsSession&) = delete;

  void command(const std::string& cmd);
  void commands(const std::string& block);  // several lines
  double thermo(const char* keyword);
  double fix_scalar(const char* fix_id);
  double fix_vector(const char* fix_id, int i);
  double natoms();
  int version();

 private:
  void check(const std::string& what);
  std::string log_;
  void* lmp_ = nullptr;
};

}  // namespace annsph::md
