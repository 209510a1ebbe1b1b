#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "annsph/common/hdf5_io.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/annp_format.hpp"
#include "run_command.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

class EosQuery : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = temp_dir("eosq");
    path = (dir / "Cu.EOS.ANNp").string();
    eos::write_annp_file(path, KnownNet().net());
  }
  std::string q(const std::string& args) const { return std::string(EOS_QUERY_EXE) + " --eos " + path + " " + args; }
  std::filesystem::path dir;
  std::string path;
  KnownNet k;
};

TEST_F(EosQuery, ForwardJson) {
  const auto r = run(q("--rho 8930 --E 1e5 --json"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_LT(rel(j["P_Pa"].get<double>(), k.value(0, 8930, 1e5)), 1e-12);
  EXPECT_LT(rel(j["T_K"].get<double>(), k.value(1, 8930, 1e5)), 1e-12);
  EXPECT_LT(rel(j["K_Pa"].get<double>(), k.value(2, 8930, 1e5)), 1e-12);
  EXPECT_TRUE(j["in_range"].get<bool>());
}

TEST_F(EosQuery, InverseQueries) {
  const double T = k.value(1, 8930, 1e5), P = k.value(0, 8930, 1e5);
  auto r = run(q("--rho 8930 --T " + fmt_double(T) + " --json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NEAR(nlohmann::json::parse(r.output)["E_J_kg"].get<double>(), 1e5, 1e-3);
  r = run(q("--P " + fmt_double(P) + " --T " + fmt_double(T) + " --json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NEAR(nlohmann::json::parse(r.output)["rho_kg_m3"].get<double>(), 8930, 1e-3);
  r = run(q("--rho 8930 --T 99999"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no solution"), std::string::npos) << r.output;
}

TEST_F(EosQuery, OutOfRangePolicyAndBadArguments) {
  auto r = run(q("--rho 12000 --E 1e5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("outside its training box"), std::string::npos) << r.output;
  r = run(q("--rho 12000 --E 1e5 --policy warn --json"));
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("\"in_range\":false"), std::string::npos) << r.output;
  r = run(q("--rho 8000"));
  EXPECT_EQ(r.code, 2);
}

TEST_F(EosQuery, BatchCsvStreamsAndNamesBadLines) {
  const auto in = dir / "pts.csv", out = dir / "res.csv";
  {
    std::ofstream f(in);
    f << "# a comment\nrho_kg_m3,E_J_kg\n";
    for (int i = 0; i < 70000; ++i) f << 7000 + 3000.0 * i / 70000 << "," << -2e5 + 1.7e6 * ((i * 37) % 70000) / 70000.0 << "\n";
  }
  auto r = run(q("--in " + in.string() + " --out " + out.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream f(out);
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "rho_kg_m3,E_J_kg,P_Pa,T_K,K_Pa,in_range");
  long rows = 0;
  while (std::getline(f, line)) {
    double rho, E, P;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &rho, &E, &P), 3);
    if (rows % 997 == 0) {
      EXPECT_LT(rel(P, k.value(0, rho, E)), 1e-12);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 70000);
  // a bad value on line 5 of the file
  std::ofstream(in) << "rho,E\n8000,1e5\n8100,1e5\n8200,1e5\n8300,abc\n";
  r = run(q("--in " + in.string() + " --out " + out.string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("pts.csv:5:"), std::string::npos) << r.output;
  EXPECT_EQ(rows, 70000);
  std::ifstream again(out);
  long rows2 = -1;
  while (std::getline(again, line)) ++rows2;
  EXPECT_EQ(rows2, 70000);  // the failed run left the earlier output intact
  std::ofstream(in) << "rho,T\n8930," << fmt_double(k.value(1, 8930, 2e5)) << "\n";
  r = run(q("--in " + in.string() + " --out " + out.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream inv(out);
  std::getline(inv, line);
  std::getline(inv, line);
  double rho, E;
  ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &rho, &E), 2);
  EXPECT_NEAR(E, 2e5, 1e-3);
}

TEST_F(EosQuery, BatchHdf5) {
  const std::string in = (dir / "pts.h5").string(), out = (dir / "res.h5").string();
  {
    auto f = h5::File::create(in);
    f.write("/rho", {7500, 8930, 9500}, "kg/m^3");
    f.write("/E", {0, 1e5, 1e6}, "J/kg");
  }
  const auto r = run(q("--in " + in + " --out " + out));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto f = h5::File::open_read(out);
  const auto P = f.read("/P");
  ASSERT_EQ(P.size(), 3u);
  EXPECT_LT(rel(P[1], k.value(0, 8930, 1e5)), 1e-12);
  EXPECT_EQ(f.attr_string("/P", "units"), "Pa");
}
