#pragma once
// Tabulated EOS for codes that read tables: the net sampled on a regular (rho, E) or (rho, T)
// grid, written to HDF5 with units, the training box and an in-range mask, and the check of a
// table's bilinear interpolation against the net at the cell centres.
#include <nlohmann/json.hpp>
#include <string>

#include "annsph/eos/ann_eos.hpp"

namespace annsph::eos::query {

struct TableSpec {
  bool rho_T = false;   // grid over (rho, T) instead of (rho, E)
  int n_rho = 65, n_2 = 65;  // nodes along rho and along E (or T)
  Range rho{0, 0}, second{0, 0};  // axes; min == max means "the training box" (for T: the range of T over it)
};

// Parses "rho,E" | "rho,T".
bool parse_table_grid(const std::string& s);

// Fills the default axes of spec from the EOS (see TableSpec).
TableSpec resolve_axes(const AnnEos& eos, TableSpec spec);

// Layout: /rho [n_rho], /E or /T [n_2] axes; 2-D [n_rho][n_2] row-major /P, /T or /E, /K and
// /in_range (uint8: inside the training box; on a (rho, T) grid: solved inside it). Written atomically.
void write_table(const AnnEos& eos, const TableSpec& spec, const std::string& path);

// Bilinear interpolation of the table at every cell centre whose four nodes are in range, against
// the net there; errors relative to each quantity's range over the table.
nlohmann::json check_table(const AnnEos& eos, const std::string& path);

}  // namespace annsph::eos::query
