#pragma once
// What may reach a LAMMPS command line. LAMMPS splits its input on newlines and runs `shell`,
// `variable` and `$` substitution, so every string from a config is checked against what it can
// be (a chemical symbol, a known pair style, a file path) and quoted, never pasted.
#include <string>
#include <vector>

namespace annsph::md {

bool is_element_symbol(const std::string& s);  // one of the 118 symbols of the periodic table

// A path as one LAMMPS word: in double quotes (no `$` or `#` expansion there). Throws
// InputError for characters that quoting cannot make safe (control characters, quotes).
std::string lammps_quoted_path(const std::string& path);
std::string lammps_path_problem(const std::string& path);  // "" when acceptable, else why not

// Throws std::invalid_argument for a command a LAMMPS line cannot hold safely (several lines,
// control characters): the last guard before lammps_command().
void check_single_command(const std::string& cmd);

// Reads the header of a setfl file (eam/alloy, adp: line 4 is "N el1 ... elN") and throws
// InputError naming the file and line unless every element is listed there.
void check_setfl_elements(const std::string& path, const std::vector<std::string>& elements);

}  // namespace annsph::md
