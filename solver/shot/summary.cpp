#include "summary.hpp"

#include <omp.h>

#include <algorithm>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/provenance.hpp"

namespace annsph::shot {

nlohmann::json shot_summary(run::Simulation& sim, const measure::ShotShape& shape, const std::string& end_reason,
                            double wall_s, double output_s) {
  const auto& sc = sim.scene();
  const run::Diagnostics d = sim.diagnostics();
  const auto& p = sim.particles();
  const bool unloaded = sc.final_state == scene::FinalState::unloaded && sim.free_period_done();
  const double L_stop = sim.rod_length(), Lf = unloaded ? sim.free_mean_length() : L_stop, Df = sim.face_diameter();
  const auto& pt = sim.phase_times();
  const run::EnergyBudget eb = sim.energy_budget();
  const run::RunStats& st = sim.stats();
  return {
      {"units", "SI except where the key says mm"},
      {"end_reason", end_reason},
      {"final_length_mm", Lf * 1e3},
      // model.md §9: "unloaded" is the free rod's mean over one period; "at the stop" the length where it stopped
      {"final_length_state", unloaded ? "unloaded" : "at the stop"},
      {"length_at_stop_mm", L_stop * 1e3},
      {"free_rod_window_s", {st.free_since, st.free_until}},  // [-1, -1]: it never left the anvil (or was not asked)
      {"final_diameter_mm", Df * 1e3},
      {"initial_length_mm", sc.length * 1e3},
      {"initial_diameter_mm", sc.diameter * 1e3},
      {"radial_strain", 0.5 * ((Df / sc.diameter) * (Df / sc.diameter) - 1)},  // model.md eq. (41)
      {"final_face_diameter_estimators_mm",
       {{"centre_radius", shape.face.centre * 1e3}, {"mean_caliper", shape.face.caliper * 1e3},
        {"hull_area", shape.face.area * 1e3}}},
      {"face_check",  // measure/face_check.hpp: whether final_diameter_mm is a footprint's
       {{"ok", shape.check.ok()}, {"checked", shape.check.checked}, {"lifted", shape.check.lifted}, {"flanged", shape.check.flanged},
        {"flared", shape.check.flared},
        {"problem", shape.check.problem()},
        {"lowest_plane_lift_mm", (shape.check.lowest_plane_z - shape.check.lowest_particle_z) * 1e3},
        {"widest_plane_diameter_mm", shape.check.widest_diameter * 1e3},
        {"widest_plane_z_mm", shape.check.widest_z * 1e3},
        {"face_over_plane_above", shape.check.above_diameter > 0 ? shape.check.face_caliper / shape.check.above_diameter : 0.0},
        {"plane_above_z_mm", shape.check.above_z * 1e3}}},
      {"peak_radial_strain_rate_face_per_s", st.peak_face_strain_rate},
      {"peak_temperature_K", std::max(st.peak_temperature, d.max_temperature)},
      {"final_min_density_kg_m3", d.min_density},
      {"final_max_temperature_K", d.max_temperature},
      {"stop_time_s", sim.time()},
      {"steps", sim.steps()},
      {"particles", p.total},
      {"eos_out_of_range_queries", st.eos_out_of_range},
      {"eos_evaluation", sim.eos_evaluation()},
      {"plasticity_substeps", st.plastic_substeps},
      {"neighbour_builds", st.neighbour_builds},
      {"wall_time_s", wall_s},
      {"threads", omp_get_max_threads()},
      {"ranks", sim.comm().size()},
      {"rank0_time_in_mpi_s", sim.comm().seconds_in_mpi()},  // halo exchange, reductions and waiting for the others
      {"energy_J", {{"initial_total", sim.initial_energy()}, {"kinetic", eb.kinetic}, {"internal", eb.internal},
                    {"elastic_deviatoric", eb.elastic}, {"stored_plastic", eb.stored}, {"anvil_loss", eb.anvil_loss}}},
      {"energy_error", (eb.total() - sim.initial_energy()) / sim.initial_kinetic()},
      {"time_per_phase_s",
       {{"neighbours", pt.neighbours}, {"eos", pt.eos}, {"sph_sums", pt.sph}, {"material", pt.material},
        {"integrate", pt.integrate}, {"output", output_s}}},
      {"ns_per_particle_step", 1e9 * wall_s / std::max<double>(1, static_cast<double>(p.total) * sim.steps())},
      {"scene", sc.source},
      {"provenance", provenance_record("sph-taylor")}};
}

nlohmann::json failure_record(const run::Failure& f, const run::Simulation& sim, double wall_s) {
  return {{"step", f.step},
          {"particle", f.particle},
          {"quantity", f.quantity},
          {"detail", f.detail},
          {"time_s", sim.time()},
          {"wall_time_s", wall_s},
          {"scene", sim.scene().source},
          {"kept", "last good checkpoint.h5 and snapshots are from before this step"}};
}

void write_json(const std::string& path, const nlohmann::json& j) {
  write_text_atomically(path, [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

}  // namespace annsph::shot
