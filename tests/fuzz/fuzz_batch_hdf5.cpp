// eos-query's batch HDF5 input (--in FILE.h5), through the real reader and writer (files under
// $TMPDIR). An input that starts with HDF5's signature is the input file itself; any other input
// describes one (so that the fuzzer reaches the reader's checks, not only HDF5's own): per
// dataset rho, E, P, T one byte (present, type, rank, units attribute), one byte of length, then
// that many doubles (any bit pattern) while the input lasts.
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "../support/test_nets.hpp"
#include "annsph/eos/ann_eos.hpp"
#include "batch.hpp"
#include "fuzz_target.hpp"

namespace {
namespace fs = std::filesystem;
struct Setup {
  fs::path dir = fs::temp_directory_path() / ("annsph_fuzz_h5_" + std::to_string(::getpid()));
  fs::path in = dir / "in.h5", out = dir / "out.h5";
  annsph::eos::AnnEos eos;
  Setup() : eos(make()) {}
  annsph::eos::AnnEos make() {
    fs::create_directories(dir);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures are expected: no error stacks on stderr
    return annsph::eos::AnnEos(annsph::test::KnownNet().net(), annsph::eos::RangePolicy::Error);
  }
  ~Setup() { fs::remove_all(dir); }
};

void put_units(hid_t obj, const char* units, bool utf8) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::strlen(units) + 1);
  if (utf8) H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(obj, "units", type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (a >= 0) {
    H5Awrite(a, type, units);
    H5Aclose(a);
  }
  H5Sclose(space);
  H5Tclose(type);
}

void describe(const fs::path& path, const std::string& in) {
  // the format readers accept (checksummed metadata: annsph::h5::Metadata), as h5py's libver='v108'
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (f < 0) return;
  std::size_t at = 0;
  const auto byte = [&]() { return at < in.size() ? static_cast<unsigned char>(in[at++]) : 0u; };
  for (const char* name : {"rho", "E", "P", "T"}) {
    const unsigned spec = byte(), n = byte();
    if (!(spec & 1)) continue;
    std::vector<double> v(n);
    for (auto& x : v) {
      if (at + 8 > in.size()) break;
      std::memcpy(&x, in.data() + at, 8);
      at += 8;
    }
    const hid_t type = (spec & 6) == 0 ? H5T_NATIVE_DOUBLE : (spec & 6) == 2 ? H5T_NATIVE_FLOAT
                       : (spec & 6) == 4 ? H5T_NATIVE_INT : H5T_C_S1;
    const bool two_d = spec & 8;
    const hsize_t dims[2] = {two_d ? n / 2 + 1 : n, 2};
    const hid_t space = H5Screate_simple(two_d ? 2 : 1, dims, nullptr);
    const hid_t d = H5Dcreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (d >= 0) {
      if (type != H5T_C_S1 && !two_d && n > 0) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
      static const char* units[] = {"kg/m^3", "J/kg", "Pa", "K", "", "g/cm^3"};
      if (spec & 16) put_units(d, units[(spec >> 5) % 6], spec & 128);
      H5Dclose(d);
    }
    H5Sclose(space);
  }
  H5Fclose(f);
}
}  // namespace

void annsph::fuzz::fuzz_one(const std::string& input) {
  static Setup s;
  if (input.rfind("\x89HDF\r\n\x1a\n", 0) == 0) std::ofstream(s.in, std::ios::binary | std::ios::trunc) << input;
  else describe(s.in, input);
  (void)annsph::eos::query::batch_hdf5(s.eos, s.in.string(), s.out.string());
}
