#include <gtest/gtest.h>

#include "annsph/eos/inverse.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

TEST(Inverse, EGivenRhoTRecoversTheState) {
  const eos::AnnEos e(KnownNet().net());
  for (double rho : {7100.0, 8930.0, 9900.0})
    for (double E : {-1.5e5, 2e5, 1.2e6}) {
      const double T = e.evaluate(rho, E).T;
      const auto r = eos::solve_E_given_rho_T(e, rho, T);
      EXPECT_NEAR(r.E, E, 1e-6 * 1.7e6) << rho << " " << E;
      EXPECT_NEAR(r.state.T, T, 1e-8);
      EXPECT_LT(r.iterations, 60);
    }
}

TEST(Inverse, RhoEGivenPTRecoversTheState) {
  const eos::AnnEos e(KnownNet().net());
  for (double rho : {7300.0, 8930.0, 9800.0})
    for (double E : {-1e5, 3e5, 1.1e6}) {
      const auto s = e.evaluate(rho, E);
      const auto r = eos::solve_rho_E_given_P_T(e, s.P, s.T);
      EXPECT_NEAR(r.rho, rho, 1e-6 * 3000);
      EXPECT_NEAR(r.E, E, 1e-5 * 1.7e6);
      EXPECT_NEAR(r.state.P, s.P, 1e-6 * std::fabs(s.P) + 1);
    }
}

TEST(Inverse, NoSolutionIsAClearError) {
  const eos::AnnEos e(KnownNet().net());
  try {
    eos::solve_E_given_rho_T(e, 8000, 5000);
    FAIL();
  } catch (const eos::NoSolutionError& ex) {
    EXPECT_NE(std::string(ex.what()).find("no solution"), std::string::npos);
    EXPECT_NE(std::string(ex.what()).find("T = 5000"), std::string::npos) << ex.what();
  }
  EXPECT_THROW(eos::solve_E_given_rho_T(e, 20000, 300), eos::NoSolutionError);
  EXPECT_THROW(eos::solve_rho_E_given_P_T(e, 1e13, 300), eos::NoSolutionError);
}
