// The HDF5 reader's checks of a dataset's own metadata (common/src/hdf5_checks.hpp): files that
// lie about their storage are refused with the file and the dataset named, and every layout HDF5
// itself (our writers, h5py) produces is still read.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"
#include "test_nets.hpp"

using namespace annsph;

namespace {

const std::vector<double> kValues = {1.25, -2.5, 3.75};

// HDF5 1.8's format, with checksummed metadata (h5py's libver='v108'); H5P_DEFAULT is the oldest
// format (h5py's default), which readers refuse unless told `Metadata::any`.
struct Format {
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  explicit Format(bool checksummed) {
    if (checksummed) H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  }
  ~Format() { H5Pclose(fapl); }
};

// One 1-D dataset /x holding kValues, stored as `dcpl` says, in type `file_type`.
void write_x(const std::string& path, hid_t dcpl, hid_t file_type = H5T_IEEE_F64LE, bool checksummed = true) {
  const Format format(checksummed);
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, format.fapl);
  const hsize_t n[1] = {kValues.size()};
  const hid_t space = H5Screate_simple(1, n, nullptr);
  const hid_t d = H5Dcreate2(f, "x", file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, kValues.data()), 0);
  H5Dclose(d);
  H5Sclose(space);
  H5Fclose(f);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void expect_refused(const std::string& path, const std::string& dset, const std::string& what,
                    h5::Metadata accept = h5::Metadata::checksummed) {
  try {
    const auto f = h5::File::open_read(path, accept);
    (void)f.read(dset);
    FAIL() << path << " was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": " + dset + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

}  // namespace

// The fuzzer's finding (tests/fuzz/corpus/batch_hdf5/crash-compact_size_0): a compact dataset
// whose layout message stores fewer bytes than its dataspace needs made libhdf5 1.10.8 copy past
// the stored bytes inside H5Dread (HDF5 issue #2606). Our check stands behind the checksums (a
// file can be made with valid ones), so it is tested on the unchecksummed format, read as `any`.
TEST(Hdf5Hostile, CompactStorageSmallerThanItsShapeIsRefused) {
  const auto dir = annsph::test::temp_dir("h5compact");
  const std::string p = (dir / "compact.h5").string();
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_layout(dcpl, H5D_COMPACT);
  write_x(p, dcpl, H5T_IEEE_F64LE, false);
  H5Pclose(dcpl);
  EXPECT_EQ(h5::File::open_read(p, h5::Metadata::any).read("/x"), kValues);  // as written, it is read

  // The version-3 layout message of a compact dataset: version 3, class 0, a 2-byte size, then the
  // data. Set the size to 0 as the fuzzer's input has it.
  std::string bytes = read_bytes(p);
  std::string data(reinterpret_cast<const char*>(kValues.data()), kValues.size() * sizeof(double));
  const std::string message = std::string("\x03\x00\x18\x00", 4) + data;
  const auto at = bytes.find(message);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 2] = 0;
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  expect_refused(p, "/x", "compact storage of 0 bytes for a shape of 24 bytes", h5::Metadata::any);
}

TEST(Hdf5Hostile, LayoutsHdf5WritesAreRead) {
  const auto dir = annsph::test::temp_dir("h5layouts");
  const auto check = [&](const std::string& name, hid_t dcpl, hid_t type) {
    const std::string p = (dir / (name + ".h5")).string();
    write_x(p, dcpl, type);
    const auto f = h5::File::open_read(p);
    EXPECT_EQ(f.read("/x"), kValues) << name;
    std::vector<double> slab(2);
    f.read_slab("/x", 1, 2, slab.data());
    EXPECT_EQ(slab, std::vector<double>(kValues.begin() + 1, kValues.end())) << name;
  };
  check("contiguous", H5P_DEFAULT, H5T_IEEE_F64LE);
  check("big_endian", H5P_DEFAULT, H5T_IEEE_F64BE);
  check("float32", H5P_DEFAULT, H5T_IEEE_F32LE);  // the values are exact in binary32
  const hid_t compact = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_layout(compact, H5D_COMPACT);
  check("compact", compact, H5T_IEEE_F64LE);
  H5Pclose(compact);
  const hsize_t chunk[1] = {2};
  const hid_t filtered = H5Pcreate(H5P_DATASET_CREATE);  // as h5py's compression="gzip", shuffle, fletcher32
  H5Pset_chunk(filtered, 1, chunk);
  H5Pset_shuffle(filtered);
  H5Pset_deflate(filtered, 4);
  H5Pset_fletcher32(filtered);
  check("filtered", filtered, H5T_IEEE_F64LE);
  H5Pclose(filtered);
  const hid_t chunked = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(chunked, 1, chunk);
  check("chunked", chunked, H5T_IEEE_F64LE);
  H5Pclose(chunked);

  // Integers, and a dataset never written (its fill value, no storage).
  const std::string p = (dir / "ints.h5").string();
  {
    const Format format(true);
    const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, format.fapl);
    const hsize_t n[1] = {3};
    const hid_t space = H5Screate_simple(1, n, nullptr);
    const int v[3] = {7, -8, 9};
    const hid_t d = H5Dcreate2(f, "i", H5T_STD_I32BE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(d);
    H5Dclose(H5Dcreate2(f, "empty", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Sclose(space);
    H5Fclose(f);
  }
  const auto f = h5::File::open_read(p);
  EXPECT_EQ(f.read("/i"), (std::vector<double>{7, -8, 9}));
  EXPECT_EQ(f.read("/empty"), (std::vector<double>{0, 0, 0}));

  // Our own streaming writer's extendible, chunked datasets.
  const std::string s = (dir / "streamed.h5").string();
  {
    auto out = h5::File::create(s);
    out.create_extendible("/s", "K");
    out.append("/s", kValues.data(), 3);
  }
  EXPECT_EQ(h5::File::open_read(s).read("/s"), kValues);
}

// The oldest format (h5py's default) is refused before libhdf5 decodes it, saying how to rewrite it;
// `any` reads it (for the tests of our own checks).
TEST(Hdf5Hostile, TheFormatWithoutChecksumsIsRefusedUnreadNamingTheRewrite) {
  const auto dir = annsph::test::temp_dir("h5v0");
  const std::string p = (dir / "v0.h5").string();
  write_x(p, H5P_DEFAULT, H5T_IEEE_F64LE, false);
  for (const bool rw : {false, true}) {
    try {
      (void)(rw ? h5::File::open_rw(p) : h5::File::open_read(p));
      ADD_FAILURE() << "opened";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(p + ": HDF5 superblock version 0, whose metadata carry no checksums"), std::string::npos) << m;
      EXPECT_NE(m.find("h5repack -L"), std::string::npos) << m;
      EXPECT_NE(m.find("libver='v108'"), std::string::npos) << m;
    }
  }
  EXPECT_EQ(h5::File::open_read(p, h5::Metadata::any).read("/x"), kValues);
  std::ofstream(dir / "text.h5") << "rho,E\n";
  try {
    (void)h5::File::open_read((dir / "text.h5").string());
    ADD_FAILURE() << "opened";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("text.h5: not an HDF5 file (no HDF5 signature at its start)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Hdf5Hostile, ExternalStorageIsRefused) {
  // An external file list would make a reader copy whatever file the list names into its output.
  const auto dir = annsph::test::temp_dir("h5external");
  const std::string secret = (dir / "secret.bin").string();
  std::ofstream(secret, std::ios::binary) << std::string(64, 'S');
  const std::string p = (dir / "external.h5").string();
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_external(dcpl, secret.c_str(), 0, 24);
  write_x(p, dcpl);
  H5Pclose(dcpl);
  expect_refused(p, "/x", "external files");
}

TEST(Hdf5Hostile, UnknownFiltersAndHandMadeTypesAreRefused) {
  const auto dir = annsph::test::temp_dir("h5filters");
  const std::string p = (dir / "filter.h5").string();
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  const hsize_t chunk[1] = {3};
  H5Pset_chunk(dcpl, 1, chunk);
  H5Pset_filter(dcpl, 32000, H5Z_FLAG_OPTIONAL, 0, nullptr);  // not registered: HDF5 skips it on write
  write_x(p, dcpl);
  H5Pclose(dcpl);
  expect_refused(p, "/x", "filter 32000");

  const std::string q = (dir / "type.h5").string();
  const hid_t t = H5Tcopy(H5T_IEEE_F64LE);
  H5Tset_ebias(t, 1000);  // a float no writer we read produces
  write_x(q, H5P_DEFAULT, t);
  H5Tclose(t);
  expect_refused(q, "/x", "expected an IEEE float or a standard integer datatype");
}

TEST(Hdf5Hostile, AttributesOfMoreThanOneElementAreRefused) {
  // H5Aread fills one element per point of the attribute's dataspace: a 3-element `units`
  // attribute would overflow a buffer sized for one.
  const auto dir = annsph::test::temp_dir("h5attr");
  const std::string p = (dir / "attr.h5").string();
  {
    auto f = h5::File::create(p);
    f.write("/x", kValues, "Pa");
  }
  {
    const hid_t file = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(file, "x", H5P_DEFAULT);
    const hsize_t n[1] = {3};
    const hid_t space = H5Screate_simple(1, n, nullptr);
    const hid_t st = H5Tcopy(H5T_C_S1);
    H5Tset_size(st, 2);
    H5Adelete(d, "units");
    const hid_t a = H5Acreate2(d, "units", st, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, st, "PaPaPa");
    H5Aclose(a);
    const double v[3] = {1, 2, 3};
    const hid_t b = H5Acreate2(d, "scale", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(b, H5T_NATIVE_DOUBLE, v);
    H5Aclose(b);
    H5Tclose(st);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(file);
  }
  const auto f = h5::File::open_read(p);
  for (const char* name : {"units", "scale"}) {
    try {
      if (std::string(name) == "units") (void)f.attr_string("/x", name);
      else (void)f.attr_double("/x", name);
      FAIL() << name << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(p + ": /x: attribute '" + name + "' is not a single value"),
                std::string::npos)
          << e.what();
    }
  }
}
