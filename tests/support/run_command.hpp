#pragma once
// Runs a shell command for CLI tests; returns exit code and combined output.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace annsph::test {

struct CommandResult {
  int code = -1;
  std::string output;
};

inline CommandResult run(const std::string& cmd) {
  CommandResult r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace annsph::test
