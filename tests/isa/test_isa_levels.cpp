// The hot kernels compiled once per x86-64 level (cmake/annsph_isa.cmake) give the same results at
// every level this CPU supports. Units: SI throughout (m, m/s, Pa, J/kg, kg/m^3).
//
// FMA contraction is on at every level (-ffp-contract=fast; only v3 and v4 have FMA) and the
// sums that may be reassociated (sph/rates.cpp) vectorise differently per level, so the levels
// agree to rounding, not bit for bit: the net to 1e-12 relative in its values (the tolerance the
// EOS tests hold it to) and 1e-11 in its derivatives. A plastic shot amplifies rounding where
// particles start to yield, so it is held to the rod's shape: length and face diameter to 1e-4
// relative (the bar for "does not change L and D"); the fields, whose small components
// differ most (about 0.5 % in RMS after 60 steps), only to 5e-2 in RMS.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "annsph/common/isa.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "run/simulation.hpp"
#include "sph/particles.hpp"
#include "run_command.hpp"
#include "scene/scene.hpp"
#include "test_nets.hpp"

using namespace annsph;
using nlohmann::json;

namespace {

std::vector<isa::Level> supported_levels() {
  std::vector<isa::Level> l;
  for (int k = 0; k < isa::kLevels; ++k)
    if (isa::supported(static_cast<isa::Level>(k))) l.push_back(static_cast<isa::Level>(k));
  return l;
}

// puts the kernels back at the level the test started with
struct LevelGuard {
  isa::Level start = isa::active();
  ~LevelGuard() { isa::use(start); }
};

// root-mean-square of a - b over that of b: 0 when bitwise equal
double field_diff(std::span<const double> a, std::span<const double> b) {
  double d = 0, m = 0;
  for (std::size_t i = 0; i < b.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]), m += b[i] * b[i];
  return m > 0 ? std::sqrt(d / m) : std::sqrt(d);
}

json plastic_shot(const std::string& eos_file) {
  return {{"rod", {{"length_m", 0.010}, {"diameter_m", 0.006}}},
          {"particles", {{"spacing_m", 1e-3}}},
          {"impact_velocity_m_s", 150},
          {"material", {{"model", "dislocation"}}},
          {"eos", {{"type", "ann"}, {"file", eos_file}, {"policy", "clamp"}}},
          {"time", {{"integrator", "leapfrog"}, {"cfl", 0.3}, {"end_time_s", 3e-6}}},
          {"output", {{"progress_every_s", 1e6}, {"checkpoint_every_s", 0}}}};
}

}  // namespace

TEST(IsaLevels, TheActiveLevelIsOneTheCpuSupportsAndOthersAreRefused) {
  if (!isa::dispatched()) GTEST_SKIP() << "one copy of the kernels in this build (ANNSPH_NATIVE)";
  EXPECT_TRUE(isa::supported(isa::active()));
  EXPECT_TRUE(isa::supported(isa::Level::baseline));
  EXPECT_NE(isa::describe().find(isa::name(isa::active())), std::string::npos) << isa::describe();
  for (int k = 0; k < isa::kLevels; ++k) {
    const auto l = static_cast<isa::Level>(k);
    if (!isa::supported(l)) {
      LevelGuard g;
      EXPECT_THROW(isa::use(l), InputError) << isa::name(l);
    }
  }
}

TEST(IsaLevels, TheNetGivesTheSameValuesAndDerivativesAtEveryLevel) {
  if (!isa::dispatched()) GTEST_SKIP() << "one copy of the kernels in this build (ANNSPH_NATIVE)";
  LevelGuard g;
  for (auto hidden : {eos::HiddenActivation::kLeakyRelu, eos::HiddenActivation::kLeakySoftplus}) {
    const eos::AnnNet net = test::random_eos_net(11, {2, 16, 16, 16, 16, 3}, hidden);
    const eos::AnnEos eos(net, eos::RangePolicy::Clamp);
    const int n = 1000;  // not a multiple of the block: the tail is covered
    std::vector<double> rho(n), E(n);
    for (int i = 0; i < n; ++i) rho[i] = 7000 + 3000.0 * i / n, E[i] = -2e5 + 1.7e6 * ((i * 37) % n) / n;
    auto run = [&] {
      std::vector<std::vector<double>> out(9, std::vector<double>(n));
      eos.evaluate(rho, E, {out[0], out[1], out[2], {}, out[3], out[4], out[5], out[6], out[7], out[8]});
      std::vector<double> scalar(2 * n), scalar_d(n);  // the one-state path
      for (int i = 0; i < n; ++i) {
        eos::EosDerivatives d;
        const eos::EosState s = eos.evaluate(rho[i], E[i], &d);
        scalar[2 * i] = s.P, scalar[2 * i + 1] = s.T, scalar_d[i] = d.dP_drho;
      }
      out.push_back(scalar);
      out.push_back(scalar_d);
      return out;
    };
    isa::use(isa::Level::baseline);
    const auto ref = run();
    for (isa::Level l : supported_levels()) {
      isa::use(l);
      const auto got = run();
      for (std::size_t f = 0; f < ref.size(); ++f)
        for (int i = 0; i < static_cast<int>(ref[f].size()); ++i)
          ASSERT_LT(test::rel(got[f][i], ref[f][i]), f < 3 || f == 9 ? 1e-12 : 1e-11)
              << isa::name(l) << " field " << f << " state " << i;
    }
  }
}

TEST(IsaLevels, APlasticShotEndsInTheSameStateAtEveryLevel) {
  if (!isa::dispatched()) GTEST_SKIP() << "one copy of the kernels in this build (ANNSPH_NATIVE)";
  LevelGuard g;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto sc = scene::scene_from_json(plastic_shot(std::string(ANNSPH_SOURCE_DIR) + "/pipelines/eos/Cu.EOS.ANNp"),
                                         "scene.json", ".");
  struct End {
    sph::Particles p;
    double L, D;  // m
  };
  auto run = [&] {
    run::Simulation sim(sc);
    for (int s = 0; s < 60; ++s) EXPECT_FALSE(sim.step().has_value());
    return End{sim.particles(), sim.gauge().length(sim.particles()), sim.gauge().face_diameter(sim.particles())};
  };
  isa::use(isa::Level::baseline);
  const End ref = run();
  for (isa::Level l : supported_levels()) {
    isa::use(l);
    const End got = run();
    ASSERT_EQ(got.p.n, ref.p.n);
    double worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max({worst, field_diff(got.p.x[k], ref.p.x[k]), field_diff(got.p.v[k], ref.p.v[k])});
    for (int k = 0; k < 9; ++k) worst = std::max(worst, field_diff(got.p.S[k], ref.p.S[k]));
    worst = std::max({worst, field_diff(got.p.rho, ref.p.rho), field_diff(got.p.E, ref.p.E), field_diff(got.p.P, ref.p.P)});
    std::printf("[ isa      ] %s against the baseline level: L %.3g, D %.3g relative, fields %.3g in RMS\n",
                isa::name(l), test::rel(got.L, ref.L), test::rel(got.D, ref.D), worst);
    EXPECT_LT(test::rel(got.L, ref.L), 1e-4) << isa::name(l);
    EXPECT_LT(test::rel(got.D, ref.D), 1e-4) << isa::name(l);
    EXPECT_LT(worst, 5e-2) << isa::name(l);  // a wrong kernel is off by O(1)
  }
  omp_set_num_threads(threads);
}

// What a user runs: ANNSPH_ISA forces a level in sph-taylor and eos-query, the run says which,
// the results agree, and an unknown level is refused before any output.
TEST(IsaLevels, TheToolsTakeANNSPH_ISAAndAgreeAtEveryLevel) {
  if (!isa::dispatched()) GTEST_SKIP() << "one copy of the kernels in this build (ANNSPH_NATIVE)";
  const auto dir = test::temp_dir("isa_cli");
  const std::string eos_file = std::string(ANNSPH_SOURCE_DIR) + "/pipelines/eos/Cu.EOS.ANNp";
  std::ofstream(dir / "s.json") << plastic_shot(eos_file).dump();
  {
    std::ofstream f(dir / "pts.csv");
    f << "rho_kg_m3,E_J_kg\n";
    for (int i = 0; i < 500; ++i) f << 8000 + 1500.0 * i / 500 << "," << 1e4 + 4e5 * ((i * 37) % 500) / 500.0 << "\n";
  }
  auto with = [](const std::string& level) { return "env ANNSPH_ISA=" + level + " OMP_NUM_THREADS=1 "; };
  json ref_summary;
  std::vector<double> ref_csv;
  auto read_csv = [](const std::filesystem::path& p) {
    std::ifstream f(p);
    std::string line;
    std::getline(f, line);
    std::vector<double> v;
    while (std::getline(f, line)) {
      double a, b, P, T, K;
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &a, &b, &P, &T, &K) == 5) v.insert(v.end(), {P, T, K});
    }
    return v;
  };
  for (isa::Level l : supported_levels()) {
    SCOPED_TRACE(isa::name(l));
    const std::string out = (dir / isa::short_name(l)).string();
    const auto r = test::run(with(isa::short_name(l)) + SPH_TAYLOR_EXE + " --scene " + (dir / "s.json").string() +
                             " --out " + out);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(std::string("kernels for ") + isa::name(l) + " (ANNSPH_ISA="), std::string::npos)
        << r.output;
    const json s = json::parse(std::ifstream(out + "/summary.json"));
    const auto q = test::run(with(isa::short_name(l)) + EOS_QUERY_EXE + " --eos " + eos_file + " --policy clamp --in " +
                             (dir / "pts.csv").string() + " --out " + out + ".csv");
    ASSERT_EQ(q.code, 0) << q.output;
    const auto csv = read_csv(out + ".csv");
    ASSERT_EQ(csv.size(), 1500u);
    if (l == isa::Level::baseline) {
      ref_summary = s, ref_csv = csv;
      continue;
    }
    for (const char* key : {"final_length_mm", "final_diameter_mm"})
      EXPECT_NEAR(s[key].get<double>(), ref_summary[key].get<double>(), 1e-4 * ref_summary[key].get<double>()) << key;
    // The shipped net's smooth activation (model.md eq. (26s)) evaluates exp and log1p with each level's own
    // vector maths and FMA contraction: a few ulps more apart than the Leaky ReLU's products.
    for (std::size_t i = 0; i < csv.size(); ++i) ASSERT_LT(test::rel(csv[i], ref_csv[i]), 1e-11) << "value " << i;
  }
  for (const char* bad : {"v9", "avx512"}) {
    const auto r = test::run(with(bad) + SPH_TAYLOR_EXE + " --scene " + (dir / "s.json").string() + " --out " +
                             (dir / "refused").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(std::string("ANNSPH_ISA=") + bad + ": unknown level"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "refused" / "summary.json"));
    const auto q = test::run(with(bad) + EOS_QUERY_EXE + " --eos " + eos_file + " --rho 8900 --E 1e5");
    EXPECT_EQ(q.code, 2) << q.output;
  }
  for (int k = 0; k < isa::kLevels; ++k) {  // on a CPU without some level: refused with the reason
    const auto l = static_cast<isa::Level>(k);
    if (isa::supported(l)) continue;
    const auto r = test::run(with(isa::short_name(l)) + EOS_QUERY_EXE + " --eos " + eos_file + " --rho 8900 --E 1e5");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(std::string("this CPU does not support ") + isa::name(l)), std::string::npos) << r.output;
  }
}
