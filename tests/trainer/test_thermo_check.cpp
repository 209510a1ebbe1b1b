#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "annsph/eos/annp_format.hpp"
#include "run_command.hpp"
#include "synthetic_eos.hpp"
#include "train_eos.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {
const SyntheticEos kEos;
const eos::Range kRho{kEos.rho0 * 0.85, kEos.rho0 * 1.3};
const eos::Range kE{kEos.E(kEos.rho0 * 0.85, 50), kEos.E(kEos.rho0 * 1.3, 950)};

// P = sigmoid(4 x - 12 leaky(x - 1/2)) over normalised rho x: rising below x = 1/2, falling above
// (a fold in the upper half of the density range); T rises with E; K constant.
eos::AnnNet folded_net(bool fold) {
  // hidden neurons: leaky(x_rho), leaky(x_rho - 1/2), leaky(x_E)
  Eigen::MatrixXd V1(3, 2), V2(3, 3);
  V1 << 1, 0, 1, 0, 0, 1;
  Eigen::VectorXd c1(3), c2(3);
  c1 << 0, -0.5, 0;
  V2 << 4, fold ? -12.0 : 0.0, 0, 0, 0, 3, 0, 0, 0;
  c2 << -2, -1.5, 0;
  return eos::AnnNet({2, 3, 3}, {V1, V2}, {c1, c2}, {kRho, kE},
                     {{-2e10, 1.2e11}, {0, 1200}, {5e10, 6e11}});
}

std::string write_data(const std::filesystem::path& dir, const std::vector<double>& temps, int points) {
  const std::string p = (dir / "data.h5").string();
  auto f = h5::File::create(p);
  write_isotherm_groups(f, "", kEos, temps, points);
  write_isotherm_groups(f, "/validation", kEos, {350, 550}, points / 2);
  return p;
}
}  // namespace

TEST(EosCheck, FlagsAHandMadeNetWithAFoldAndPassesOneWithout) {
  const auto dir = temp_dir("check_fold");
  const std::string data = write_data(dir, {100, 300, 500, 700, 900}, 41);
  for (bool fold : {true, false}) {
    const std::string eos = (dir / (fold ? "fold.ANNp" : "nofold.ANNp")).string();
    eos::write_annp_file(eos, folded_net(fold));
    const auto r = run(std::string(EOS_CHECK_EXE) + " --eos " + eos + " --data " + data + " --json " + eos + ".check.json");
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(std::ifstream(eos + ".check.json"));
    // states on the isotherms and half-way between them above the kink at mid-density
    long expected = 0;
    for (int k = 0; k < 5; ++k)
      for (int i = 0; i < 41; ++i) expected += (0.85 + 0.45 * i / 40.0 - 0.85) / 0.45 > 0.5 + 1e-9;
    const long states = j["states"], mids = j["midpoints"];
    EXPECT_EQ(states, 5 * 41 + mids);
    if (fold) {
      EXPECT_GE(j["folds"].get<long>(), expected) << r.output;  // plus the midpoints above the kink
      EXPECT_LT(j["folds"].get<long>(), states);
      EXPECT_NE(r.output.find("folds (dP/drho|_E <= 0): "), std::string::npos);
    } else {
      EXPECT_EQ(j["folds"].get<long>(), 0) << r.output;
    }
    EXPECT_EQ(j["negative_heat_capacity"].get<long>(), 0) << r.output;
  }
}

TEST(EosCheck, RefusesADataSetWithoutIsotherms) {
  const auto dir = temp_dir("check_bad");
  const std::string data = (dir / "flat.h5").string();
  {
    auto f = h5::File::create(data);
    write_isotherms(f, "/dataset", kEos, {300, 500}, 20);
  }
  const std::string eos = (dir / "n.ANNp").string();
  eos::write_annp_file(eos, folded_net(false));
  const auto r = run(std::string(EOS_CHECK_EXE) + " --eos " + eos + " --data " + data);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/isotherms: need at least two isotherm groups"), std::string::npos) << r.output;
}

// Training on a Mie-Grueneisen EOS (Murnaghan cold curve, constant Gamma = 2, constant cv): the
// thermodynamic terms bring the net's Grueneisen parameter and its K consistency far closer to the
// truth than a values-only fit of the same net and budget, without folds or negative heat capacity.
// (A Leaky ReLU net's input Jacobian is piecewise constant, which bounds how close: see README.)
TEST(EosTrainPhysics, RecoversGrueneisenAndKConsistencyOfAnAnalyticEos) {
  const auto dir = temp_dir("train_mg");
  const std::string data = write_data(dir, {100, 300, 500, 700, 900}, 60);
  auto train_and_check = [&](const std::string& name, const std::string& physics) {
    std::ofstream(dir / "cfg.json") << R"({"architecture": [2, 10, 10, 3], "restarts": 1, "max_iterations": 150,)"
                                       R"( "max_seconds": 600, "patience": 150, "physics": )" + physics + "}";
    const std::string out = (dir / name).string();
    auto r = run(std::string(EOS_TRAIN_EXE) + " --data " + data + " --out " + out + " --config " + (dir / "cfg.json").string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("held-out (isotherms 700 K)"), std::string::npos) << r.output;
    const auto sc = nlohmann::json::parse(std::ifstream(out + ".json"));
    EXPECT_EQ(sc["errors"]["test_temperatures_K"], nlohmann::json({350.0, 550.0}));
    r = run(std::string(EOS_CHECK_EXE) + " --eos " + out + " --data " + data + " --json " + out + ".check.json");
    EXPECT_EQ(r.code, 0) << r.output;
    std::printf("%s: %s", name.c_str(), r.output.c_str());
    return nlohmann::json::parse(std::ifstream(out + ".check.json"));
  };
  const auto phys = train_and_check("phys.ANNp", R"({"warmup_iterations": 40})");
  const auto vals = train_and_check("vals.ANNp", R"({"k_consistency": 0, "stability": 0, "grueneisen": 0})");
  EXPECT_EQ(phys["folds"].get<long>(), 0);
  EXPECT_EQ(phys["negative_heat_capacity"].get<long>(), 0);
  EXPECT_NEAR(phys["grueneisen"]["data_min"].get<double>(), 2.0, 1e-6);  // the data's secant is exact here
  EXPECT_NEAR(phys["grueneisen"]["data_max"].get<double>(), 2.0, 1e-6);
  EXPECT_LT(phys["grueneisen"]["rel_median"].get<double>(), 0.15);
  EXPECT_LT(phys["grueneisen"]["rel_p95"].get<double>(), 0.5 * vals["grueneisen"]["rel_p95"].get<double>());
  EXPECT_LT(phys["k_consistency"]["rel_p95"].get<double>(), vals["k_consistency"]["rel_p95"].get<double>());
}

TEST(EosTrainPhysics, TermsTheDataCannotSupportAreRefusedOrSwitchedOffAndBadWeightsNamed) {
  const auto dir = temp_dir("train_bad_phys");
  const std::string one = (dir / "one.h5").string();
  {
    auto f = h5::File::create(one);
    write_isotherm_groups(f, "", kEos, {300}, 1000);
  }
  auto train = [&](const std::string& data, const std::string& cfg) {
    std::ofstream(dir / "cfg.json") << cfg;
    return run(std::string(EOS_TRAIN_EXE) + " --data " + data + " --out " + (dir / "x.ANNp").string() + " --config " +
               (dir / "cfg.json").string());
  };
  auto r = train(one, R"({"physics": {"grueneisen": 1}, "max_iterations": 2})");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("physics/grueneisen: this term needs Grueneisen data"), std::string::npos) << r.output;
  r = train(one, R"({"max_iterations": 2, "architecture": [2, 4, 3], "heldout_temperatures_K": []})");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: physics/grueneisen switched off"), std::string::npos) << r.output;
  r = train(one, R"({"physics": {"stability": -1}})");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/physics/stability"), std::string::npos) << r.output;
  r = train(one, R"({"physics": {"k_consistency": "NaN"}})");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/physics/k_consistency"), std::string::npos) << r.output;
}

// The choice among restarts: a net with folds or negative heat capacity over the data's domain
// loses to one without, whatever their held-out errors; equal counts fall back to the held-out error.
TEST(EosTrainRestarts, ThermodynamicFailuresRankBeforeHeldOutError) {
  using trainer::RestartSummary;
  RestartSummary clean{0, 0.010, 0, 0, 0.1, 0.01}, folded{1, 0.002, 3, 0, 0.1, 0.01}, soft{2, 0.002, 0, 5, 0.1, 0.01};
  RestartSummary better{3, 0.005, 0, 0, 0.3, 0.05}, unchecked{4, 0.001, -1, -1, 0, 0};
  EXPECT_TRUE(trainer::restart_ranks_before(clean, folded));
  EXPECT_FALSE(trainer::restart_ranks_before(folded, clean));
  EXPECT_TRUE(trainer::restart_ranks_before(clean, soft));
  EXPECT_TRUE(trainer::restart_ranks_before(folded, soft));  // 3 failures against 5
  EXPECT_TRUE(trainer::restart_ranks_before(better, clean));  // no failures either: held-out error decides
  EXPECT_TRUE(trainer::restart_ranks_before(unchecked, better));  // no check possible: held-out error alone
  EXPECT_EQ(unchecked.failures(), 0);
}

// Two restarts on an analytic data set: each restart's check is recorded in the sidecar, the chosen
// one ranks first, and the written file is the chosen net (eos-check of the file gives its counts).
TEST(EosTrainRestarts, EachRestartIsCheckedAndTheFileIsTheChosenOne) {
  const auto dir = temp_dir("train_restarts");
  const std::string data = write_data(dir, {100, 300, 500, 700, 900}, 40);
  std::ofstream(dir / "cfg.json") << R"({"architecture": [2, 8, 8, 3], "hidden_activation": "leaky_softplus", "restarts": 2,)"
                                     R"( "max_iterations": 30, "max_seconds": 600, "patience": 100, "physics": {"warmup_iterations": 20}})";
  const std::string out = (dir / "r.ANNp").string();
  auto r = run("OMP_NUM_THREADS=2 " + std::string(EOS_TRAIN_EXE) + " --data " + data + " --out " + out + " --config " +
               (dir / "cfg.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("<- chosen"), std::string::npos) << r.output;
  const auto sc = nlohmann::json::parse(std::ifstream(out + ".json"));
  const auto& rs = sc["provenance"]["restarts"];
  ASSERT_EQ(rs["each"].size(), 2u) << rs.dump();
  const int chosen = rs["chosen"];
  auto summary = [&](int k) {
    const auto& e = rs["each"][k];
    return trainer::RestartSummary{e["restart"], e["heldout_mean"], e["folds"], e["negative_cv"], e["grueneisen_rel_p95"],
                                   e["k_consistency_rel_p95"]};
  };
  for (int k = 0; k < 2; ++k) {
    EXPECT_GE(summary(k).folds, 0);
    EXPECT_GE(summary(k).negative_cv, 0);
    if (k != chosen) EXPECT_FALSE(trainer::restart_ranks_before(summary(k), summary(chosen)));
  }
  r = run(std::string(EOS_CHECK_EXE) + " --eos " + out + " --data " + data + " --json " + out + ".check.json");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto c = nlohmann::json::parse(std::ifstream(out + ".check.json"));
  EXPECT_EQ(c["folds"].get<long>(), summary(chosen).folds);
  EXPECT_EQ(c["negative_heat_capacity"].get<long>(), summary(chosen).negative_cv);
  EXPECT_NEAR(c["k_consistency"]["rel_p95"].get<double>(), summary(chosen).k_p95, 1e-9);
  // the restarts run side by side on the available threads; one thread gives the same file, bit for bit
  const std::string one = (dir / "one.ANNp").string();
  r = run("OMP_NUM_THREADS=1 " + std::string(EOS_TRAIN_EXE) + " --data " + data + " --out " + one + " --config " +
          (dir / "cfg.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  auto slurp = [](const std::string& p) { return std::string(std::istreambuf_iterator<char>(std::ifstream(p).rdbuf()), {}); };
  EXPECT_EQ(slurp(one), slurp(out));
}
