// eos-query --table / --check-table: the nodes are the net's values, the file states its units,
// box and mask, and the bilinear interpolation error at cell centres falls as the grid refines.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <nlohmann/json.hpp>

#include "annsph/common/hdf5_io.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/annp_format.hpp"
#include "annsph/eos/inverse.hpp"
#include "run_command.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {

std::vector<double> read_all(const h5::File& f, const std::string& name, hid_t type, size_t n) {
  std::vector<double> v(n);
  h5::Handle d(H5Dopen2(f.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (type == H5T_NATIVE_UINT8) {
    std::vector<std::uint8_t> u(n);
    H5Dread(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, u.data());
    for (size_t i = 0; i < n; ++i) v[i] = u[i];
  } else {
    H5Dread(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  }
  return v;
}

class EosTable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = temp_dir("eostable");
    path = (dir / "net.ANNp").string();
    eos::write_annp_file(path, random_eos_net(11));
  }
  nlohmann::json table(const std::string& out, const std::string& args) {
    const auto r = run(std::string(EOS_QUERY_EXE) + " --eos " + path + " --table " + out + " " + args +
                       " --check-table " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    const size_t brace = r.output.find('{');  // after the progress line on stderr
    EXPECT_NE(brace, std::string::npos) << r.output;
    return nlohmann::json::parse(r.output.substr(brace == std::string::npos ? 0 : brace));
  }
  std::filesystem::path dir;
  std::string path;
};

TEST_F(EosTable, RhoEGridHoldsTheNetAtItsNodesWithUnitsBoxAndMask) {
  const std::string out = (dir / "t.h5").string();
  table(out, "--shape 9x7");
  const eos::AnnEos e = eos::AnnEos::load(path);
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.attr_string("/", "grid"), "rho,E");
  EXPECT_EQ(f.attr_string("/rho", "units"), "kg/m^3");
  EXPECT_EQ(f.attr_string("/E", "units"), "J/kg");
  EXPECT_EQ(f.attr_string("/P", "units"), "Pa");
  EXPECT_EQ(f.attr_string("/T", "units"), "K");
  EXPECT_EQ(f.attr_double("/", "training_box_rho_min_kg_m3"), e.rho_box().min);
  EXPECT_EQ(f.attr_double("/", "training_box_E_max_J_kg"), e.E_box().max);
  const auto rho = f.read("/rho"), E = f.read("/E");
  ASSERT_EQ(rho.size(), 9u);
  ASSERT_EQ(E.size(), 7u);
  EXPECT_EQ(rho.front(), e.rho_box().min);
  EXPECT_EQ(rho.back(), e.rho_box().max);
  const auto P = read_all(f, "/P", H5T_NATIVE_DOUBLE, 63), K = read_all(f, "/K", H5T_NATIVE_DOUBLE, 63);
  const auto mask = read_all(f, "/in_range", H5T_NATIVE_UINT8, 63);
  for (size_t i = 0; i < 9; ++i)
    for (size_t j = 0; j < 7; ++j) {
      const auto s = e.evaluate(rho[i], E[j]);
      EXPECT_NEAR(P[i * 7 + j], s.P, 1e-12 * std::fabs(s.P) + 1e-3);
      EXPECT_NEAR(K[i * 7 + j], s.K, 1e-12 * std::fabs(s.K) + 1e-3);
      EXPECT_EQ(mask[i * 7 + j], 1.0);
    }
}

TEST_F(EosTable, InterpolationErrorFallsWithRefinement) {
  const auto coarse = table((dir / "c.h5").string(), "--shape 9x9");
  const auto fine = table((dir / "f.h5").string(), "--shape 65x65");
  EXPECT_EQ(coarse["cells_checked"].get<long>(), 64);
  EXPECT_EQ(fine["cells_checked"].get<long>(), 64 * 64);
  for (const char* q : {"P", "T", "K"}) {
    EXPECT_GT(coarse[q]["mean"].get<double>(), 0.0) << q;
    EXPECT_LT(fine[q]["mean"].get<double>(), coarse[q]["mean"].get<double>() / 4) << q;
  }
}

TEST_F(EosTable, RhoTGridSolvesEAtItsNodes) {
  const std::string out = (dir / "rt.h5").string();
  const auto j = table(out, "--grid rho,T --shape 9x9");
  EXPECT_GT(j["cells_checked"].get<long>(), 0);
  const eos::AnnEos e = eos::AnnEos::load(path);
  const h5::File f = h5::File::open_read(out);
  EXPECT_EQ(f.attr_string("/", "grid"), "rho,T");
  EXPECT_EQ(f.attr_string("/T", "units"), "K");
  EXPECT_EQ(f.attr_string("/E", "units"), "J/kg");
  const auto rho = f.read("/rho"), T = f.read("/T");
  const auto E = read_all(f, "/E", H5T_NATIVE_DOUBLE, 81), mask = read_all(f, "/in_range", H5T_NATIVE_UINT8, 81);
  int solved = 0;
  for (size_t i = 0; i < 9; ++i)
    for (size_t k = 0; k < 9; ++k) {
      if (!mask[i * 9 + k]) {
        EXPECT_TRUE(std::isnan(E[i * 9 + k]));
        continue;
      }
      ++solved;
      EXPECT_NEAR(e.evaluate(rho[i], E[i * 9 + k]).T, T[k], 1e-8 * T[k]);
    }
  EXPECT_GT(solved, 0);
}

TEST_F(EosTable, BadShapeAndNonTableAreClearErrors) {
  auto r = run(std::string(EOS_QUERY_EXE) + " --eos " + path + " --table " + (dir / "x.h5").string() + " --shape 9by9");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--shape: expected NxM"), std::string::npos) << r.output;
  const std::string notable = (dir / "n.h5").string();
  { h5::File::create(notable).write("/rho", {1.0}, "kg/m^3"); }
  r = run(std::string(EOS_QUERY_EXE) + " --eos " + path + " --check-table " + notable);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not an eos-query table"), std::string::npos) << r.output;
}

}  // namespace
