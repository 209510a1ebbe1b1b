#pragma once
// Context for a LAMMPS failure. Debian's LAMMPS 20220106 is built without C++ exceptions
// (lammps_config_has_exceptions() == 0): a failing command does not return an error through
// lammps_has_error() but ends the process, by MPI_Abort (errors of one rank) or exit (errors of
// all ranks), with the reason only in the run's log file. The session records which run and
// which command are in flight; report_lammps_failure() prints them with the log's ERROR line.
// It is called from an atexit handler and from the md tool's MPI_Abort wrapper.
#include <string>

namespace annsph::md {

void lammps_command_started(const std::string& log_file, const std::string& command);
void lammps_command_finished();

// Prints "TOOL: LAMMPS failed in run R, command 'C': MESSAGE (log: L)" to stderr when a command
// is in flight; returns whether it printed. Also used when lammps_has_error() does report.
bool report_lammps_failure(const char* tool, const std::string& message = "");
void install_lammps_exit_report(const char* tool);  // atexit(): for LAMMPS's exit(1) path

// The first "ERROR..." line of a LAMMPS log (without LAMMPS's "Last command:" tail), or "".
std::string lammps_log_error(const std::string& log_file);

}  // namespace annsph::md
