// eos-train on broken data and outputs it cannot write: an error naming what is wrong, found
// before training rather than after it, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <hdf5.h>

#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "train_config.hpp"
#include "run_command.hpp"
#include "synthetic_eos.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;
namespace fs = std::filesystem;

namespace {
CommandResult train(const std::string& args) { return run("timeout 120 " + std::string(EOS_TRAIN_EXE) + " " + args); }
std::string good_data(const fs::path& dir) {
  const std::string p = (dir / "data.h5").string();
  auto f = h5::File::create(p);
  write_isotherms(f, "/dataset", SyntheticEos(), {300, 600}, 30);
  return p;
}
}  // namespace

TEST(EosTrainHostile, ZeroLengthDatasetIsAnErrorNotACrash) {
  const auto dir = temp_dir("trainzero");
  const std::string p = (dir / "empty.h5").string();
  {
    auto f = h5::File::create(p);
    const char* q[5] = {"rho", "E", "P", "T", "K"};
    const char* u[5] = {"kg/m^3", "J/kg", "Pa", "K", "Pa"};
    for (int i = 0; i < 5; ++i) f.write(std::string("/dataset/") + q[i], std::vector<double>{}, u[i]);
  }
  const auto r = train("--data " + p + " --out " + (dir / "o.ANNp").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/dataset: has 0 pairs"), std::string::npos) << r.output;
}

TEST(EosTrainHostile, OutputsAreCheckedBeforeTraining) {
  const auto dir = temp_dir("trainout");
  const std::string data = good_data(dir);
  std::ofstream(dir / "cfg.json") << R"({"max_iterations": 100000, "max_seconds": 600})";
  const std::string cfg = " --config " + (dir / "cfg.json").string();
  auto r = train("--data " + data + cfg + " --out " + (dir / "missing" / "o.ANNp").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("pairs"), std::string::npos) << "no training started: " << r.output;
  r = train("--data " + data + cfg + " --out " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
  r = train("--data " + data + cfg + " --out " + (dir / "o.ANNp").string() + " --curve " + (dir / "nope" / "c.csv").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--curve"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "o.ANNp"));
  r = train("--data " + data + cfg + " --out " + data);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("same file as the input --data"), std::string::npos) << r.output;
  EXPECT_NO_THROW(h5::File::open_read(data).read("/dataset/rho"));
}

TEST(EosTrainHostile, MaxSecondsBeyondADoubleNamesTheFile) {
  const auto dir = temp_dir("train1e999");
  std::ofstream(dir / "cfg.json") << R"({"max_seconds": 1e999})";
  const auto r = train("--data " + good_data(dir) + " --out " + (dir / "o.ANNp").string() + " --config " +
                       (dir / "cfg.json").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("cfg.json: invalid JSON"), std::string::npos) << r.output;
}

// found by the train_config fuzzer (UBSan: a double beyond int's range cast to int)
TEST(EosTrainHostile, LayerSizeBeyondAnIntIsRefusedByItsPath) {
  for (const char* size : {"1e92", "-3e10", "16.5", "0"}) {
    SCOPED_TRACE(size);
    const auto cfg = nlohmann::json::parse(std::string(R"({"architecture": [2, 16, )") + size + ", 3]}");
    try {
      (void)trainer::train_config_from_json(cfg, "cfg.json");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/architecture/2: expected a layer size 1..4096"), std::string::npos)
          << e.what();
    }
  }
}

TEST(EosTrainHostile, Utf8UnitAttributesAsH5pyWritesThemAreRead) {
  const auto dir = temp_dir("trainutf8");
  const std::string p = (dir / "py.h5").string();
  {
    auto f = h5::File::create(p);
    f.write("/x", {1.0, 2.0}, "");
  }
  // h5py's default for a str attribute: a scalar variable-length UTF-8 string
  const hid_t file = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t ds = H5Dopen2(file, "/x", H5P_DEFAULT);
  H5Adelete(ds, "units");
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(ds, "units", t, sp, H5P_DEFAULT, H5P_DEFAULT);
  const char* v = "kg/m^3";
  H5Awrite(a, t, &v);
  H5Aclose(a), H5Sclose(sp), H5Tclose(t), H5Dclose(ds), H5Fclose(file);
  EXPECT_EQ(h5::File::open_read(p).attr_string("/x", "units"), "kg/m^3");
}
