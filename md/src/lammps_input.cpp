#include "lammps_input.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "annsph/common/error.hpp"

namespace annsph::md {

namespace {
constexpr std::array<const char*, 118> kSymbols{
    "H",  "He", "Li", "Be", "B",  "C",  "N",  "O",  "F",  "Ne", "Na", "Mg", "Al", "Si", "P",  "S",  "Cl", "Ar",
    "K",  "Ca", "Sc", "Ti", "V",  "Cr", "Mn", "Fe", "Co", "Ni", "Cu", "Zn", "Ga", "Ge", "As", "Se", "Br", "Kr",
    "Rb", "Sr", "Y",  "Zr", "Nb", "Mo", "Tc", "Ru", "Rh", "Pd", "Ag", "Cd", "In", "Sn", "Sb", "Te", "I",  "Xe",
    "Cs", "Ba", "La", "Ce", "Pr", "Nd", "Pm", "Sm", "Eu", "Gd", "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf",
    "Ta", "W",  "Re", "Os", "Ir", "Pt", "Au", "Hg", "Tl", "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac", "Th",
    "Pa", "U",  "Np", "Pu", "Am", "Cm", "Bk", "Cf", "Es", "Fm", "Md", "No", "Lr", "Rf", "Db", "Sg", "Bh", "Hs",
    "Mt", "Ds", "Rg", "Cn", "Nh", "Fl", "Mc", "Lv", "Ts", "Og"};

}  // namespace

bool is_element_symbol(const std::string& s) {
  return std::any_of(kSymbols.begin(), kSymbols.end(), [&](const char* e) { return s == e; });
}

std::string lammps_path_problem(const std::string& path) {
  if (path.empty()) return "an empty path";
  for (unsigned char ch : path) {
    if (ch < 0x20 || ch == 0x7f) return "a control character (newline, tab, ...) in the path";
    if (ch == '"' || ch == '\'') return "a quote character in the path";
  }
  return "";
}

std::string lammps_quoted_path(const std::string& path) {
  const std::string why = lammps_path_problem(path);
  if (!why.empty()) throw InputError("path \"" + shorten(path) + "\" cannot be passed to LAMMPS: " + why);
  return "\"" + path + "\"";
}

void check_single_command(const std::string& cmd) {
  for (unsigned char ch : cmd)
    if ((ch < 0x20 && ch != '\t') || ch == 0x7f)
      throw std::invalid_argument("refusing LAMMPS command with a control character: \"" + shorten(cmd) + "\"");
}

void check_setfl_elements(const std::string& path, const std::vector<std::string>& elements) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the potential file");
  std::string line;
  for (int i = 1; i <= 4; ++i) {
    if (!std::getline(in, line) || line.size() > 4096)
      throw InputError(located(path, i, "expected a setfl (eam/alloy, adp) potential file: 3 comment lines, then "
                                        "\"N element1 ... elementN\" on line 4"));
  }
  std::istringstream s(line);
  long n = 0;
  std::vector<std::string> listed;
  if (!(s >> n) || n < 1 || n > 118)
    throw InputError(located(path, 4, "expected \"N element1 ... elementN\" (setfl header), got \"" + shorten(line) + "\""));
  for (std::string e; s >> e;) listed.push_back(e);
  if (static_cast<long>(listed.size()) != n)
    throw InputError(located(path, 4, "the header announces " + std::to_string(n) + " element(s) but lists " +
                                          std::to_string(listed.size())));
  for (const auto& e : elements)
    if (std::find(listed.begin(), listed.end(), e) == listed.end()) {
      std::string all;
      for (const auto& l : listed) all += (all.empty() ? "" : " ") + shorten(l);
      throw InputError(located(path, 4, "element " + e + " (from /elements) is not in this potential, which has: " + all));
    }
}

}  // namespace annsph::md
