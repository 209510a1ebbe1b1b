// The C interface against the C++ library it wraps: same numbers, status codes instead of
// exceptions, thread-local messages, and one handle shared by many threads.
#include <gtest/gtest.h>

#include <annsph/eos.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/annp_format.hpp"
#include "annsph/eos/inverse.hpp"
#include "test_nets.hpp"

namespace {

namespace fs = std::filesystem;
using annsph::eos::AnnEos;
using annsph::eos::RangePolicy;

struct CapiTest : ::testing::Test {
  void SetUp() override {
    dir = fs::temp_directory_path() / ("annsph_capi_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    path = (dir / "net.ANNp").string();
    annsph::eos::write_annp_file(path, annsph::test::random_eos_net(7));
  }
  void TearDown() override { fs::remove_all(dir); }
  annsph_eos_t open(int policy) {
    annsph_eos_t h = 0;
    EXPECT_EQ(annsph_eos_open(path.c_str(), policy, &h), ANNSPH_EOS_OK) << annsph_eos_last_error();
    return h;
  }
  fs::path dir;
  std::string path;
};

std::vector<double> spread(int n, double lo, double hi, int k) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + (hi - lo) * ((i * k) % n) / double(n);
  return v;
}

TEST_F(CapiTest, BatchEqualsTheCppBatchBitForBitAndCountsOutside) {
  const AnnEos eos = AnnEos::load(path, RangePolicy::Clamp);
  const int n = 3000;
  const auto rho = spread(n, 6000, 11000, 7), E = spread(n, -4e5, 2e6, 13);  // box is 7000..10000, -2e5..1.5e6
  std::vector<double> P(n), T(n), K(n), Pc(n), Tc(n), Kc(n);
  std::vector<std::uint8_t> in(n), inc(n);
  const long outside = eos.evaluate(rho, E, {Pc, Tc, Kc, inc});
  const annsph_eos_t h = open(ANNSPH_EOS_POLICY_CLAMP);
  size_t n_out = 0;
  ASSERT_EQ(annsph_eos_evaluate_batch(h, n, rho.data(), E.data(), P.data(), T.data(), K.data(), in.data(), &n_out),
            ANNSPH_EOS_OK);
  EXPECT_GT(outside, 0);
  EXPECT_EQ(long(n_out), outside);
  EXPECT_EQ(P, Pc);
  EXPECT_EQ(T, Tc);
  EXPECT_EQ(K, Kc);
  EXPECT_EQ(in, inc);
  std::vector<unsigned char> inside(n);
  ASSERT_EQ(annsph_eos_in_range_batch(h, n, rho.data(), E.data(), inside.data()), ANNSPH_EOS_OK);
  EXPECT_EQ(std::vector<std::uint8_t>(inside.begin(), inside.end()), inc);
  annsph_eos_close(h);
}

TEST_F(CapiTest, DerivativesMatchTheScalarCall) {
  const annsph_eos_t h = open(ANNSPH_EOS_POLICY_WARN);
  const int n = 64;
  const auto rho = spread(n, 7100, 9900, 5), E = spread(n, -1e5, 1.4e6, 11);
  std::vector<double> P(n), T(n), K(n), d[6];
  for (auto& v : d) v.resize(n);
  ASSERT_EQ(annsph_eos_evaluate_batch_derivatives(h, n, rho.data(), E.data(), P.data(), T.data(), K.data(), nullptr,
                                                  d[0].data(), d[1].data(), d[2].data(), d[3].data(), d[4].data(),
                                                  d[5].data()),
            ANNSPH_EOS_OK);
  for (int i = 0; i < n; ++i) {
    annsph_eos_state s;
    annsph_eos_derivatives dd;
    ASSERT_EQ(annsph_eos_evaluate(h, rho[i], E[i], &s, &dd), ANNSPH_EOS_OK);
    EXPECT_NEAR(s.P, P[i], 1e-12 * std::fabs(P[i]) + 1e-3);
    EXPECT_NEAR(dd.dP_drho, d[0][i], 1e-9 * std::fabs(d[0][i]) + 1e-9);
    EXPECT_NEAR(dd.dT_dE, d[3][i], 1e-9 * std::fabs(d[3][i]) + 1e-15);
    EXPECT_NEAR(dd.dK_dE, d[5][i], 1e-9 * std::fabs(d[5][i]) + 1e-9);
  }
  annsph_eos_close(h);
}

TEST_F(CapiTest, InverseQueriesRoundTripAndReportNoSolution) {
  const annsph_eos_t h = open(ANNSPH_EOS_POLICY_ERROR);
  annsph_eos_state s;
  ASSERT_EQ(annsph_eos_evaluate(h, 8500, 4e5, &s, nullptr), ANNSPH_EOS_OK);
  double E = 0, rho = 0;
  ASSERT_EQ(annsph_eos_E_from_rho_T(h, 8500, s.T, &E, nullptr), ANNSPH_EOS_OK) << annsph_eos_last_error();
  annsph_eos_state s2;
  ASSERT_EQ(annsph_eos_evaluate(h, 8500, E, &s2, nullptr), ANNSPH_EOS_OK);
  EXPECT_NEAR(s2.T, s.T, 1e-8 * s.T);
  ASSERT_EQ(annsph_eos_rho_E_from_P_T(h, s.P, s.T, &rho, &E, &s2), ANNSPH_EOS_OK) << annsph_eos_last_error();
  EXPECT_NEAR(s2.P, s.P, 1e-6 * std::fabs(s.P) + 1e3);
  EXPECT_NEAR(s2.T, s.T, 1e-6 * s.T);
  EXPECT_EQ(annsph_eos_E_from_rho_T(h, 8500, 1e7, &E, nullptr), ANNSPH_EOS_ERR_NO_SOLUTION);
  EXPECT_NE(std::string(annsph_eos_last_error()).find("no solution"), std::string::npos);
  const double rhos[2] = {8500, 8500}, Ts[2] = {s.T, 1e7};
  double Es[2], Ps[2], Ks[2];
  unsigned char solved[2];
  size_t failed = 0;
  ASSERT_EQ(annsph_eos_E_from_rho_T_batch(h, 2, rhos, Ts, Es, Ps, Ks, solved, &failed), ANNSPH_EOS_OK);
  EXPECT_EQ(failed, 1u);
  EXPECT_EQ(solved[0], 1);
  EXPECT_EQ(solved[1], 0);
  EXPECT_TRUE(std::isnan(Es[1]));
  annsph_eos_close(h);
}

TEST_F(CapiTest, ErrorsAreCodesWithTheLibraryMessages) {
  const annsph_eos_t h = open(ANNSPH_EOS_POLICY_ERROR);
  annsph_eos_state s;
  EXPECT_EQ(annsph_eos_evaluate(h, 1.0, 1e5, &s, nullptr), ANNSPH_EOS_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(annsph_eos_last_error()).find("outside its training box"), std::string::npos);
  EXPECT_EQ(annsph_eos_evaluate(h, 8000, std::numeric_limits<double>::infinity(), &s, nullptr),
            ANNSPH_EOS_ERR_ARGUMENT);
  EXPECT_EQ(annsph_eos_evaluate(h, 8000, 1e5, nullptr, nullptr), ANNSPH_EOS_ERR_ARGUMENT);
  EXPECT_EQ(annsph_eos_evaluate(12345, 8000, 1e5, &s, nullptr), ANNSPH_EOS_ERR_HANDLE);
  EXPECT_EQ(annsph_eos_evaluate_batch(h, 0, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr),
            ANNSPH_EOS_OK);

  // a malformed file: the message the C++ reader throws, which eos-query prints
  const std::string bad = (dir / "bad.ANNp").string();
  std::ofstream(bad) << "3\n2 4 x\n";
  std::string expected;
  try {
    AnnEos::load(bad);
  } catch (const annsph::InputError& e) {
    expected = e.what();
  }
  ASSERT_FALSE(expected.empty());
  annsph_eos_t hb = 99;
  EXPECT_EQ(annsph_eos_open(bad.c_str(), ANNSPH_EOS_POLICY_ERROR, &hb), ANNSPH_EOS_ERR_FILE);
  EXPECT_EQ(hb, 0);
  EXPECT_EQ(annsph_eos_last_error(), expected);
  EXPECT_EQ(expected.rfind(bad + ":2:", 0), 0u) << expected;

  // messages are per thread
  std::string other;
  std::thread([&] { other = annsph_eos_last_error(); }).join();
  EXPECT_EQ(other, "");
  EXPECT_EQ(annsph_eos_last_error(), expected);

  EXPECT_EQ(annsph_eos_close(h), ANNSPH_EOS_OK);
  EXPECT_EQ(annsph_eos_evaluate(h, 8000, 1e5, &s, nullptr), ANNSPH_EOS_ERR_HANDLE);
  EXPECT_EQ(annsph_eos_close(h), ANNSPH_EOS_ERR_HANDLE);
  // a new handle never reuses a closed one
  const annsph_eos_t h2 = open(ANNSPH_EOS_POLICY_ERROR);
  EXPECT_NE(h2, h);
  EXPECT_EQ(annsph_eos_evaluate(h, 8000, 1e5, &s, nullptr), ANNSPH_EOS_ERR_HANDLE);
  annsph_eos_close(h2);
}

TEST_F(CapiTest, ThreadsShareOneHandle) {
  const annsph_eos_t h = open(ANNSPH_EOS_POLICY_CLAMP);
  const int n = 20000, nthreads = 4;
  const auto rho = spread(n, 6500, 10500, 7), E = spread(n, -3e5, 1.7e6, 13);
  std::vector<double> P0(n), T0(n), K0(n);
  ASSERT_EQ(annsph_eos_evaluate_batch(h, n, rho.data(), E.data(), P0.data(), T0.data(), K0.data(), nullptr, nullptr),
            ANNSPH_EOS_OK);
  std::vector<int> mismatches(nthreads, -1);
  std::vector<std::thread> pool;
  for (int t = 0; t < nthreads; ++t)
    pool.emplace_back([&, t] {
      std::vector<double> P(n), T(n), K(n);
      int bad = 0;
      for (int rep = 0; rep < 3; ++rep) {
        if (annsph_eos_evaluate_batch(h, n, rho.data(), E.data(), P.data(), T.data(), K.data(), nullptr, nullptr) !=
            ANNSPH_EOS_OK)
          ++bad;
        for (int i = t; i < n; i += 97) {  // scalar calls interleaved with the other threads' batches
          annsph_eos_state s;
          if (annsph_eos_evaluate(h, rho[i], E[i], &s, nullptr) != ANNSPH_EOS_OK ||
              std::fabs(s.P - P0[i]) > 1e-12 * std::fabs(P0[i]) + 1e-3)
            ++bad;
        }
        if (P != P0 || T != T0 || K != K0) ++bad;
      }
      mismatches[t] = bad;
    });
  for (auto& th : pool) th.join();
  for (int t = 0; t < nthreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
  annsph_eos_close(h);
}

}  // namespace
