#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/inverse.hpp"
#include "run_command.hpp"
#include "synthetic_eos.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {
const std::vector<double> kTemps{100, 300, 500, 700, 900};

std::string train(const std::filesystem::path& dir, const std::string& data, const std::string& cfg_text,
                  CommandResult& r) {
  std::ofstream(dir / "cfg.json") << cfg_text;
  const std::string out = (dir / "Cu.EOS.ANNp").string();
  r = run(std::string(EOS_TRAIN_EXE) + " --data " + data + " --out " + out + " --config " + (dir / "cfg.json").string());
  return out;
}
}  // namespace

class EosTrain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = new std::filesystem::path(temp_dir("train"));
    data = new std::string((*dir / "data.h5").string());
    {
      auto f = h5::File::create(*data);
      write_isotherms(f, "/dataset", SyntheticEos(), kTemps, 240);
      write_isotherms(f, "/validation/dataset", SyntheticEos(), {350, 550}, 40);
    }
    CommandResult r;
    eos_path = new std::string(train(*dir, *data,
                                     R"({"optimizer": "lm", "max_iterations": 120, "max_seconds": 900, "patience": 40,)"
                                     R"( "physics": {"k_consistency": 0, "stability": 0, "grueneisen": 0}})", r));
    ASSERT_EQ(r.code, 0) << r.output;
    log = new std::string(r.output);
  }
  static std::filesystem::path* dir;
  static std::string *data, *eos_path, *log;
};
std::filesystem::path* EosTrain::dir;
std::string *EosTrain::data, *EosTrain::eos_path, *EosTrain::log;

TEST_F(EosTrain, ReproducesTheDataWithinTheReportedErrors) {
  const auto sc = nlohmann::json::parse(std::ifstream(*eos_path + ".json"));
  const auto e = eos::AnnEos::load(*eos_path);
  const SyntheticEos s;
  const double range[3] = {s.P(s.rho0 * 1.3, 900) - s.P(s.rho0 * 0.85, 100), 800,
                           s.K(s.rho0 * 1.3, 900) - s.K(s.rho0 * 0.85, 100)};
  const char* q[3] = {"P", "T", "K"};
  for (int o = 0; o < 3; ++o) {
    const double mean = sc["errors"]["train"][q[o]]["mean"], mx = sc["errors"]["train"][q[o]]["max"];
    // 20 s of LM on a smooth function: loose bounds (the sidecar records what was reached)
    EXPECT_LT(mean, o == 0 ? 0.01 : 0.05) << q[o];
    EXPECT_LT(mx, 0.12) << q[o];
    // our own re-evaluation through the EOS library agrees with what the trainer reported
    double worst = 0;
    for (double T : kTemps)
      for (int i = 0; i < 240; i += 7) {
        const double rho = s.rho0 * (0.85 + 0.45 * i / 239.0);
        const auto st = e.evaluate(rho, s.E(rho, T));
        const double y[3] = {st.P, st.T, st.K}, t[3] = {s.P(rho, T), T, s.K(rho, T)};
        worst = std::max(worst, std::fabs(y[o] - t[o]) / range[o]);
      }
    EXPECT_LE(worst, mx * 1.0001 + 1e-12) << q[o];
  }
  EXPECT_TRUE(sc["errors"].contains("validation"));
  EXPECT_EQ(sc["provenance"]["data_sha256"].get<std::string>().size(), 64u);
  EXPECT_TRUE(std::filesystem::exists(*eos_path + ".curve.csv"));
}

TEST_F(EosTrain, BulkModulusIsConsistentWithTheNetsOwnSlopeAndPIsMonotonic) {
  const auto e = eos::AnnEos::load(*eos_path);
  const SyntheticEos s;
  double worst = 0, sum = 0;
  int count = 0;
  for (double T : {150.0, 450.0, 850.0}) {
    double prevP = -1e300;
    for (int i = 2; i < 98; ++i) {
      const double rho = s.rho0 * (0.86 + 0.43 * i / 99.0);
      const auto r = eos::solve_E_given_rho_T(e, rho, T);
      eos::EosDerivatives d;
      const auto st = e.evaluate(rho, r.E, &d);
      EXPECT_GT(st.P, prevP) << "P must rise with rho along the " << T << " K isotherm";
      prevP = st.P;
      const double KT = rho * (d.dP_drho + d.dP_dE * (-d.dT_drho / d.dT_dE));  // rho dP/drho along the isotherm
      EXPECT_GT(KT, 0);
      worst = std::max(worst, std::fabs(KT - st.K) / st.K);
      sum += std::fabs(KT - st.K) / st.K, ++count;
    }
  }
  std::printf("[ measured ] K output vs rho dP/drho|_T of the net: mean %.3f, max %.3f relative difference\n",
              sum / count, worst);
  EXPECT_LT(sum / count, 0.2);  // same magnitude on average
  EXPECT_LT(worst, 1.0);        // and never off by a factor of two
}

TEST_F(EosTrain, EosQueryReadsTheTrainedFile) {
  const auto r = run(std::string(EOS_QUERY_EXE) + " --eos " + *eos_path + " --rho 8930 --T 300 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["P_Pa"].get<double>(), SyntheticEos().P(8930, 300), 0.02 * 1.4e11);
}

TEST_F(EosTrain, BadInputGivesClearErrorsAndKeepsTheOldFile) {
  const std::string before = test::fmt_double(std::filesystem::file_size(*eos_path));
  CommandResult r;
  auto bad = [&](const std::string& name, auto fill) {
    const std::string p = (*dir / name).string();
    {
      auto f = h5::File::create(p);
      fill(f);
    }
    return p;
  };
  const std::string missing = bad("missing.h5", [](h5::File& f) { f.write("/dataset/rho", {1, 2}, "kg/m^3"); });
  train(*dir, missing, "{}", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/dataset/E: dataset missing"), std::string::npos) << r.output;
  const std::string nan = bad("nan.h5", [](h5::File& f) {
    write_isotherms(f, "/dataset", SyntheticEos(), kTemps, 240);
    f.write("/dataset/T", std::vector<double>(1200, std::nan("")), "K");
  });
  train(*dir, nan, "{}", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/dataset/T: entry 0 is not finite"), std::string::npos) << r.output;
  const std::string mism = bad("mism.h5", [](h5::File& f) {
    write_isotherms(f, "/dataset", SyntheticEos(), kTemps, 240);
    f.write("/dataset/K", {1, 2, 3}, "Pa");
  });
  train(*dir, mism, "{}", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/dataset/K: has 3 entries"), std::string::npos) << r.output;
  const std::string small = bad("small.h5", [](h5::File& f) { write_isotherms(f, "/dataset", SyntheticEos(), {300}, 50); });
  train(*dir, small, "{}", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("need at least as many pairs as parameters"), std::string::npos) << r.output;
  train(*dir, *data, R"({"architecture": [2, 16, 2]})", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/architecture"), std::string::npos) << r.output;
  train(*dir, *data, R"({"optimiser": "lm"})", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/optimiser: unknown key"), std::string::npos) << r.output;
  EXPECT_EQ(test::fmt_double(std::filesystem::file_size(*eos_path)), before);  // untouched
}

TEST(EosTrainOptimisers, AdamAndLbfgsAlsoFit) {
  const auto dir = temp_dir("train_opt");
  const std::string data = (dir / "d.h5").string();
  {
    auto f = h5::File::create(data);
    write_isotherms(f, "/dataset", SyntheticEos(), {100, 500, 900}, 100);
  }
  for (const char* opt : {"adam", "lbfgs"}) {
    CommandResult r;
    const std::string out = train(dir, data,
                                  std::string(R"({"architecture": [2, 8, 8, 3], "optimizer": ")") + opt +
                                      R"(", "max_iterations": 5000, "max_seconds": 8, "patience": 5000,)"
                                      R"( "adam": {"learning_rate": 0.005, "decay_every": 1000}})",
                                  r);
    ASSERT_EQ(r.code, 0) << r.output;
    const auto sc = nlohmann::json::parse(std::ifstream(out + ".json"));
    EXPECT_LT(sc["errors"]["train"]["P"]["mean"].get<double>(), 0.03) << opt;
  }
}

// The opt-in smooth hidden activation (model.md eq. (26s)): the config key reaches the file's
// marker and the sidecar, every reader evaluates it, and a bad name is refused naming the key.
TEST(EosTrainSmooth, HiddenActivationKeyReachesTheFile) {
  const auto dir = temp_dir("train_smooth");
  const std::string data = (dir / "d.h5").string();
  {
    auto f = h5::File::create(data);
    write_isotherms(f, "/dataset", SyntheticEos(), {100, 500, 900}, 100);
  }
  CommandResult r;
  const std::string out = train(dir, data,
                                R"({"architecture": [2, 8, 8, 3], "hidden_activation": "leaky_softplus",)"
                                R"( "max_iterations": 60, "max_seconds": 10, "patience": 60,)"
                                R"( "physics": {"k_consistency": 0.3, "stability": 10, "grueneisen": 0, "warmup_iterations": 20}})",
                                r);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("hidden leaky_softplus"), std::string::npos) << r.output;
  const eos::AnnEos eos = eos::AnnEos::load(out);
  EXPECT_EQ(eos.net().hidden_activation(), eos::HiddenActivation::kLeakySoftplus);
  const auto sc = nlohmann::json::parse(std::ifstream(out + ".json"));
  EXPECT_EQ(sc["provenance"]["hidden_activation"].get<std::string>(), "leaky_softplus");
  EXPECT_LT(sc["errors"]["train"]["P"]["mean"].get<double>(), 0.05);
  // eos-query evaluates the smooth net as the library does
  const auto q = run(std::string(EOS_QUERY_EXE) + " --eos " + out + " --rho 8900 --E 2e5 --policy clamp --json");
  ASSERT_EQ(q.code, 0) << q.output;
  const eos::EosState st = eos::AnnEos::load(out, eos::RangePolicy::Clamp).evaluate(8900, 2e5);
  EXPECT_NEAR(nlohmann::json::parse(q.output)["P_Pa"].get<double>(), st.P, 1e-9 * std::fabs(st.P) + 1);

  train(dir, data, R"({"hidden_activation": "softplus"})", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/hidden_activation"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST_F(EosTrain, TrainingSetFromANewerMdStageIsRefusedNamingTheAttribute) {
  const std::string p = (*dir / "newer.h5").string();
  {
    auto f = h5::File::create(p);
    write_isotherms(f, "/dataset", SyntheticEos(), kTemps, 240);
    f.set_attr("/", "format_version", 99.0);
  }
  CommandResult r;
  train(*dir, p, "{}", r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/format_version is 99"), std::string::npos) << r.output;
}
