#include <gtest/gtest.h>

#include <fstream>

#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/annp_format.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

TEST(AnnEos, RangePolicies) {
  eos::AnnEos e(KnownNet().net(), eos::RangePolicy::Error);
  EXPECT_TRUE(e.evaluate(8000, 1e5).in_range);
  EXPECT_THROW(e.evaluate(11000, 1e5), eos::OutOfRangeError);
  EXPECT_THROW(e.evaluate(std::nan(""), 1e5), eos::OutOfRangeError);
  e.set_policy(eos::RangePolicy::Warn);
  const auto w = e.evaluate(11000, 1e5);
  EXPECT_FALSE(w.in_range);
  EXPECT_NEAR(w.P, KnownNet().value(0, 11000, 1e5), 1e-4);  // extrapolated, not clamped
  e.set_policy(eos::RangePolicy::Clamp);
  const auto c = e.evaluate(11000, 2e6);
  EXPECT_FALSE(c.in_range);
  EXPECT_NEAR(c.P, KnownNet().value(0, 10000, 1.5e6), 1e-4);
}

TEST(AnnEos, BatchedMatchesScalarAndCountsOutOfRange) {
  eos::AnnEos e(random_eos_net(9), eos::RangePolicy::Warn);
  const int n = 300;
  std::vector<double> rho(n), E(n), P(n), T(n), K(n), d[6];
  std::vector<std::uint8_t> in(n);
  for (auto& v : d) v.resize(n);
  for (int i = 0; i < n; ++i) rho[i] = 6900 + 11.0 * i, E[i] = -2e5 + 5e3 * i;
  const long outside = e.evaluate(rho, E, {P, T, K, in, d[0], d[1], d[2], d[3], d[4], d[5]});
  long expect_out = 0;
  for (int i = 0; i < n; ++i) {
    eos::EosDerivatives dd;
    const auto s = e.evaluate(rho[i], E[i], &dd);
    expect_out += !s.in_range;
    EXPECT_EQ(bool(in[i]), s.in_range);
    EXPECT_NEAR(P[i], s.P, 1e-12 * 1.4e11);
    EXPECT_NEAR(T[i], s.T, 1e-12 * 1200);
    EXPECT_NEAR(K[i], s.K, 1e-12 * 6e11);
    EXPECT_NEAR(d[0][i], dd.dP_drho, 1e-11 * std::fabs(dd.dP_drho) + 1e-3);
    EXPECT_NEAR(d[1][i], dd.dP_dE, 1e-11 * std::fabs(dd.dP_dE) + 1e-9);
  }
  EXPECT_EQ(outside, expect_out);
  EXPECT_GT(outside, 0);
  e.set_policy(eos::RangePolicy::Error);
  EXPECT_THROW(e.evaluate(rho, E, {P, T, K}), eos::OutOfRangeError);
  std::vector<double> shortP(n - 1);
  EXPECT_THROW(e.evaluate(rho, E, {shortP, T, K}), InputError);
}

TEST(AnnEos, SidecarGivesTrainingBoxAndIsOptional) {
  const auto dir = temp_dir("sidecar");
  const std::string path = (dir / "Cu.EOS.ANNp").string();
  eos::write_annp_file(path, random_eos_net(2));
  auto plain = eos::AnnEos::load(path);
  EXPECT_EQ(plain.rho_box().min, 7000);  // no sidecar: the file's input min/max
  eos::Sidecar sc;
  sc.rho_training = {7500, 9500};
  sc.E_training = {0, 1e6};
  sc.provenance = {{"tool", "test"}};
  eos::write_sidecar(path, sc);
  auto withsc = eos::AnnEos::load(path);
  EXPECT_EQ(withsc.rho_box().min, 7500);
  EXPECT_EQ(withsc.E_box().max, 1e6);
  EXPECT_THROW(withsc.evaluate(7200, 1e5), eos::OutOfRangeError);
  std::ofstream(eos::sidecar_path(path)) << R"({"format":"Cu.EOS.ANNp","format_version":1,"training_ranges":{"rho":[9,1],"E":[0,1]}})";
  try {
    eos::AnnEos::load(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/training_ranges/rho"), std::string::npos) << e.what();
  }
  EXPECT_THROW(eos::AnnEos(random_eos_net(1, {2, 4, 2})), InputError);  // not (P, T, K)
}
