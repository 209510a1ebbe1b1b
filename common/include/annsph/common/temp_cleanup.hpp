#pragma once
// Temporary files in flight are removed when the process is stopped by SIGINT or SIGTERM,
// then the signal takes its default course (the exit status still says which signal). Only
// installs the handler where the signal still has its default disposition, so it does not
// displace a handler the program (or MPI) set.
#include <string>

namespace annsph {

// Returns a slot to pass to forget_temp_file, or -1 when all slots are taken (the file is
// then simply not cleaned up on a signal).
int remember_temp_file(const std::string& path);
void forget_temp_file(int slot);

}  // namespace annsph
