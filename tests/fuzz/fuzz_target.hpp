#pragma once
// One parser per fuzz target. Each target defines fuzz_one(), which feeds the bytes to a parser;
// fuzz_entry.cpp accepts exactly two outcomes: a result, or an InputError (the user-facing
// message). Any other exception, a crash or a sanitizer report is a finding. The same target is
// linked into a replay executable that runs the kept corpus in the normal test suite.
#include <string>

namespace annsph::fuzz {
void fuzz_one(const std::string& input);
}
