#pragma once
// Per-run part files (written as each run finishes, so an interrupted job loses nothing) and
// the merge of all parts into the stage's HDF5 training set. Layout: README.md, "md stage".
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "isotherm_run.hpp"
#include "md_config.hpp"

namespace annsph::md {

struct RunKey {
  double T_K;
  Branch branch;
  bool validation;
  std::string name() const;  // e.g. "T300K_compression"
};

void write_part(const std::string& path, const RunKey& key, const Curve& c, const std::string& hash);
bool part_is_current(const std::string& path, const std::string& hash);  // throws if made by another config
Curve read_part(const std::string& path);

void write_reference(const std::string& path, const StaticReference& r, const std::string& hash);
StaticReference read_reference(const std::string& path);

struct MergeSummary {
  long training_pairs = 0, validation_pairs = 0;
  double rho0_300K = 0, K0_300K = 0;  // zero-pressure density and bulk modulus at 300 K, if run
  nlohmann::json noise;               // per isotherm, as in the file's `noise` attribute
};

MergeSummary merge_parts(const std::string& out, const std::string& parts_dir, const MdConfig& c,
                         const StaticReference& ref, const std::vector<RunKey>& runs, int lammps_version);

}  // namespace annsph::md
