#include "isotherm_run.hpp"

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <vector>
#include <cmath>
#include <sstream>

#include "annsph/common/error.hpp"
#include "canonical_estimators.hpp"
#include "curve_reduction.hpp"
#include "lammps_input.hpp"
#include "lammps_session.hpp"

namespace annsph::md {

const char* to_string(Branch b) { return b == Branch::Compression ? "compression" : "tension"; }

namespace {
constexpr double kAngstrom = 1e-10;
constexpr double kPs = 1e-12;

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}
}  // namespace

// LAMMPS metal units: Angstrom, ps, eV, bar. Converted here and nowhere else.
std::string lammps_setup_commands(const MdConfig& c, double a0_m) {
  std::ostringstream s;
  const int R = c.repeat;
  s << "units metal\natom_style atomic\nboundary p p p\n"
    << "lattice fcc " << num(a0_m / kAngstrom) << "\n"
    << "region box block 0 " << R << " 0 " << R << " 0 " << R << "\n"
    << "create_box " << c.elements.size() << " box\ncreate_atoms 1 box\n";
  for (size_t i = 0; i < c.elements.size(); ++i) s << "mass " << i + 1 << " " << num(c.masses_amu[i]) << "\n";
  int k = 0;
  for (const auto& [el, x] : c.alloy_fractions) {
    int type = 0;
    for (size_t i = 0; i < c.elements.size(); ++i)
      if (c.elements[i] == el) type = static_cast<int>(i) + 1;
    // host atoms become `el` at fraction x of the original host count
    s << "set type 1 type/fraction " << type << " " << num(x) << " " << c.seed + 17 * ++k << "\n";
  }
  // config strings are checked against what they can be, whoever built the MdConfig
  if (c.pair_style != "eam/alloy" && c.pair_style != "adp") throw InputError("unsupported pair style " + shorten(c.pair_style));
  s << "pair_style " << c.pair_style << "\npair_coeff * * " << lammps_quoted_path(c.potential_file);
  for (const auto& e : c.elements) {
    if (!is_element_symbol(e)) throw InputError("not a chemical symbol: \"" + shorten(e) + "\"");
    s << " " << e;
  }
  s << "\nneighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes\n"
    << "timestep " << num(c.timestep_s / kPs) << "\n"
    << "thermo_style custom step temp press pe ke etotal vol lx\nthermo 1000\n";
  return s.str();
}

StaticReference compute_static_reference(MPI_Comm comm, const MdConfig& c, const std::string& log) {
  LammpsSession l(comm, log);
  l.commands(lammps_setup_commands(c, c.a0_guess_m));
  l.commands("fix relax all box/relax iso 0.0 vmax 0.001\nminimize 0 1e-12 10000 100000\nunfix relax\n"
             "minimize 0 1e-12 10000 100000\nrun 0");
  StaticReference r;
  r.natoms = l.natoms();
  r.a0_m = l.thermo("lx") / c.repeat * kAngstrom;
  r.E0_J_per_atom = l.thermo("pe") / r.natoms * kEv;
  return r;
}

Curve run_branch(MPI_Comm comm, const MdConfig& c, const StaticReference& ref, double T_K, Branch b,
                 const std::string& log, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  LammpsSession l(comm, log);
  l.commands(lammps_setup_commands(c, ref.a0_m));
  const double dt = c.timestep_s;
  const long neq = std::max<long>(c.block_steps, std::lround(c.equilibration_s / dt));
  const std::string T = num(T_K), tdamp = num(c.thermostat_damping_s / kPs), pdamp = num(c.barostat_damping_s / kPs);

  // Zero-pressure state at T: NPT, then the box set to its time-averaged size.
  l.command("velocity all create " + num(2 * T_K) + " " + std::to_string(c.seed + static_cast<long>(T_K)) +
            " mom yes rot yes dist gaussian");
  l.command("fix eq all npt temp " + T + " " + T + " " + tdamp + " iso 0 0 " + pdamp);
  l.command("run " + std::to_string(neq));
  l.command("variable lxv equal lx");
  l.command("fix lxavg all ave/time " + std::to_string(c.sample_every_steps) + " " +
            std::to_string(neq / c.sample_every_steps) + " " + std::to_string(neq / c.sample_every_steps * c.sample_every_steps) +
            " v_lxv");
  l.command("run " + std::to_string(neq / c.sample_every_steps * c.sample_every_steps));
  const double L0 = l.fix_scalar("lxavg");
  l.commands("unfix lxavg\nunfix eq");
  l.command("change_box all x final 0 " + num(L0) + " y final 0 " + num(L0) + " z final 0 " + num(L0) +
            " remap units box");
  l.command("fix nvt all nvt temp " + T + " " + T + " " + tdamp);
  l.command("run " + std::to_string(neq / 2));

  Curve cv;
  cv.natoms = l.natoms();
  const double m_total = mean_atom_mass_kg(c) * cv.natoms;
  const double V0 = std::pow(L0 * kAngstrom, 3);
  cv.rho0 = m_total / V0;

  const double sign = b == Branch::Compression ? -1.0 : 1.0;
  const double erate_ps = sign * c.strain_rate_per_s * kPs;
  // Strain at which to stop for certain: compression to roughly 0.6 V0 covers 100 GPa in Cu.
  const double strain_cap = b == Branch::Compression ? 0.25 : c.max_tension_strain;
  const long total = std::lround(strain_cap / (c.strain_rate_per_s * dt));
  const long nblocks = std::max<long>(1, total / c.block_steps);
  l.command("reset_timestep 0");  // fix deform and the block averages count from here
  l.command("fix def all deform 1 x erate " + num(erate_ps) + " y erate " + num(erate_ps) + " z erate " +
            num(erate_ps) + " remap x");
  l.commands("compute pvir all pressure NULL virial\nvariable p equal press\nvariable pv equal c_pvir\n"
             "variable pe equal pe\nvariable ke equal ke\nvariable t equal temp\nvariable v equal vol");
  // Block averages go to a file LAMMPS flushes after every block; the runs are chunks of many
  // blocks, because each `run` call costs a setup (bench/results/design_measurements.md). The stop
  // criteria are applied block by block.
  constexpr int kCols = 6;  // p pv pe ke t v
  const std::string blocks_file = log + ".blocks";
  l.command("fix blk all ave/time " + std::to_string(c.sample_every_steps) + " " +
            std::to_string(c.block_steps / c.sample_every_steps) + " " + std::to_string(c.block_steps) +
            " v_p v_pv v_pe v_ke v_t v_v file " + blocks_file + " format \" %.17g\"");
  const long per_chunk = std::max<long>(1, 1000 / c.block_steps);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::ifstream blocks;
  const double m_atom = mean_atom_mass_kg(c);
  const CavitationRule cavitation;
  double Pmin = 0;
  int last_report = -1;
  bool done = false;
  for (long k0 = 0; k0 < nblocks && !done; k0 += per_chunk) {
    const long nk = std::min(per_chunk, nblocks - k0);
    l.command("run " + std::to_string(nk * c.block_steps) + " start 0 stop " + std::to_string(nblocks * c.block_steps) +
              (k0 == 0 ? " post no" : " pre no post no"));  // setup once, then skip it
    // rank 0 of the group reads this chunk's blocks and shares them, so all ranks stop together
    std::vector<double> vals(kCols * nk, 0.0);
    if (rank == 0) {
      if (!blocks.is_open()) blocks.open(blocks_file);
      long got = 0;
      for (std::string line; got < nk && std::getline(blocks, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        double step;
        ls >> step;
        for (int q = 0; q < kCols; ++q) ls >> vals[kCols * got + q];
        if (!ls) throw std::runtime_error("LAMMPS block file " + blocks_file + ": unreadable line '" + line + "'");
        ++got;
      }
      if (got != nk) throw std::runtime_error("LAMMPS block file " + blocks_file + " is short: " + std::to_string(got) +
                                              " of " + std::to_string(nk) + " blocks");
    }
    MPI_Bcast(vals.data(), static_cast<int>(vals.size()), MPI_DOUBLE, 0, comm);
    for (long j = 0; j < nk && !done; ++j) {
      const long k = k0 + j + 1;
      const double* v = &vals[kCols * j];
      BlockRaw blk;
      blk.P_Pa = v[0] * kBar;
      blk.P_virial_Pa = v[1] * kBar;
      blk.PE_J = v[2] * kEv;
      blk.KE_J = v[3] * kEv;
      blk.T_K = v[4];
      blk.V_m3 = v[5] * 1e-30;
      const BlockCanonical can = canonical_block(blk, cv.natoms, T_K, ref.E0_J_per_atom, m_atom);
      // block-mean strain: the midpoint of the block
      cv.strain.push_back(erate_ps * (k - 0.5) * c.block_steps * dt / kPs);
      cv.rho.push_back(m_total / blk.V_m3);
      cv.E.push_back(can.E_J_per_kg);
      cv.P.push_back(can.P_Pa);
      cv.T.push_back(can.T_K);
      cv.raw.P.push_back(blk.P_Pa);
      cv.raw.P_virial.push_back(blk.P_virial_Pa);
      cv.raw.T.push_back(blk.T_K);
      cv.raw.E.push_back(raw_energy_J_per_kg(blk, cv.natoms, ref.E0_J_per_atom, m_atom));
      cv.raw.PE.push_back((blk.PE_J / cv.natoms - ref.E0_J_per_atom) / m_atom);
      cv.raw.KE.push_back(blk.KE_J / cv.natoms / m_atom);
      cv.atom_steps += cv.natoms * c.block_steps;
      const double P = can.P_Pa;
      double frac = static_cast<double>(k) / nblocks;
      if (b == Branch::Compression) {
        frac = std::max(frac, P / c.max_pressure_Pa);
        done = P >= c.max_pressure_Pa;
      } else {
        done = cavitation.released(Pmin, P);
        Pmin = std::min(Pmin, P);
      }
      const int pct = static_cast<int>(std::min(1.0, frac) * 10);
      if (progress && (pct != last_report || done)) {
        last_report = pct;
        std::ostringstream st;
        st.precision(3);
        st << "P = " << P / 1e9 << " GPa, strain " << cv.strain.back();
        progress(std::min(1.0, frac), st.str());
      }
    }
  }
  cv.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return cv;
}

}  // namespace annsph::md
