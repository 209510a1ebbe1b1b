#include "annsph/common/hdf5_io.hpp"

#include <filesystem>
#include <fstream>
#include <mutex>
#include <system_error>

#include "annsph/common/error.hpp"
#include "hdf5_checks.hpp"

namespace annsph::h5 {
namespace {

// HDF5 prints its own error stacks to stderr; our messages say what went wrong instead.
void silence_hdf5() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

// The oldest format whose metadata all carry checksums (HDF5 1.8's: superblock 2, object headers 2).
Handle checksummed_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  return fapl;
}

// The superblock version, read from the file's first bytes before libhdf5 decodes anything; -1 when
// the file does not start with HDF5's signature (a user block would move it: our files have none).
int superblock_version(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[9] = {};
  if (!in.read(head, sizeof head) || std::string(head, 8) != "\x89HDF\r\n\x1a\n") return -1;
  return static_cast<unsigned char>(head[8]);
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && close_) close_(id_);
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

Handle::~Handle() {
  if (id_ >= 0 && close_) close_(id_);
}

void File::fail(const std::string& obj, const std::string& what) const {
  throw InputError(path_ + ": " + obj + ": " + what);
}

namespace {

// Refuses, before libhdf5 reads it, a file that is missing, not HDF5, or (when checksums are
// required) in the format without metadata checksums, saying how to rewrite it.
void check_before_open(const std::string& path, Metadata accept) {
  silence_hdf5();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": " + (ec ? ec.message() : std::string("no such file")));
  if (accept != Metadata::checksummed) return;
  const int version = superblock_version(path);
  if (version < 0) throw InputError(path + ": not an HDF5 file (no HDF5 signature at its start)");
  if (version < 2)
    throw InputError(path + ": HDF5 superblock version " + std::to_string(version) +
                     ", whose metadata carry no checksums: expected HDF5 1.8's format or later (superblock "
                     "version 2 or later), so that damage is detected rather than decoded; rewrite it with "
                     "`h5repack -L IN OUT`, or write it from h5py with h5py.File(path, 'w', libver='v108')");
}

}  // namespace

File File::open_read(const std::string& path, Metadata accept) {
  check_before_open(path, accept);
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(path + ": not a readable HDF5 file");
  return File(Handle(id, H5Fclose), path);
}

File File::open_rw(const std::string& path, Metadata accept) {
  check_before_open(path, accept);
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (id < 0) throw InputError(path + ": cannot open HDF5 file for writing");
  return File(Handle(id, H5Fclose), path);
}

File File::create(const std::string& path) {
  silence_hdf5();
  const Handle fapl = checksummed_access();
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id());
  if (id < 0) throw InputError(path + ": cannot create HDF5 file");
  return File(Handle(id, H5Fclose), path);
}

#ifdef H5_HAVE_PARALLEL
File File::create(const std::string& path, MPI_Comm comm) {
  silence_hdf5();
  Handle fapl = checksummed_access();
  H5Pset_fapl_mpio(fapl.id(), comm, MPI_INFO_NULL);
  // metadata written once, by one process, instead of by each (HDF5's collective metadata writes)
  H5Pset_coll_metadata_write(fapl.id(), true);
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id());
  if (id < 0) throw InputError(path + ": cannot create HDF5 file (MPI-IO)");
  return File(Handle(id, H5Fclose), path);
}

Handle File::transfer_collective() {
  Handle h(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(h.id(), H5FD_MPIO_COLLECTIVE);
  return h;
}
#endif

bool File::exists(const std::string& obj) const {
  if (obj == "/" || obj.empty()) return true;
  size_t pos = 0;
  while (true) {
    pos = obj.find('/', pos + 1);
    const std::string part = obj.substr(0, pos);
    if (H5Lexists(id(), part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

void File::ensure_group(const std::string& group) {
  size_t pos = 0;
  while (pos != std::string::npos) {
    pos = group.find('/', pos + 1);
    const std::string part = group.substr(0, pos);
    if (part.empty() || part == "/") continue;
    if (H5Lexists(id(), part.c_str(), H5P_DEFAULT) > 0) continue;
    hid_t g = H5Gcreate2(id(), part.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) fail(part, "cannot create group");
    H5Gclose(g);
  }
}

std::vector<std::string> File::children(const std::string& group) const {
  std::vector<std::string> names;
  if (!exists(group)) return names;
  Handle g(H5Gopen2(id(), group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g) fail(group, "not a group");
  H5G_info_t info;
  H5Gget_info(g.id(), &info);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    ssize_t n = H5Lget_name_by_idx(g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string s(static_cast<size_t>(n), '\0');
    H5Lget_name_by_idx(g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, s.data(), static_cast<size_t>(n) + 1, H5P_DEFAULT);
    names.push_back(s);
  }
  return names;
}

namespace {
void write_1d(File& f, hid_t file, const std::string& dset, hid_t type, const void* data, size_t n) {
  hsize_t dims[1] = {n};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  if (H5Lexists(file, dset.c_str(), H5P_DEFAULT) > 0) H5Ldelete(file, dset.c_str(), H5P_DEFAULT);
  Handle d(H5Dcreate2(file, dset.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d) throw InputError(f.path() + ": " + dset + ": cannot create dataset");
  if (n && H5Dwrite(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw InputError(f.path() + ": " + dset + ": write failed");
}
}  // namespace

void File::write(const std::string& dset, std::span<const double> v, const std::string& units) {
  checked_.erase(dset);
  ensure_group(dset.substr(0, dset.rfind('/')));
  write_1d(*this, id(), dset, H5T_NATIVE_DOUBLE, v.data(), v.size());
  set_attr(dset, "units", units);
}

void File::write_u8(const std::string& dset, const std::vector<std::uint8_t>& v, const std::string& units) {
  checked_.erase(dset);
  ensure_group(dset.substr(0, dset.rfind('/')));
  write_1d(*this, id(), dset, H5T_NATIVE_UINT8, v.data(), v.size());
  set_attr(dset, "units", units);
}

Handle File::open_checked(const std::string& dset, int rank, std::vector<hsize_t>& dims) const {
  if (!exists(dset)) fail(dset, "dataset missing");
  Handle d(H5Dopen2(id(), dset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d) fail(dset, "not a dataset");
  const auto known = checked_.find(dset);
  if (known != checked_.end() && known->second.size() == static_cast<size_t>(rank)) {
    dims = known->second;
  } else {
    dims = detail::checked_shape(id(), d.id(), path_, dset, rank);
    checked_[dset] = dims;
  }
  return d;
}

std::vector<hsize_t> File::shape(const std::string& dset, int rank) const {
  std::vector<hsize_t> dims;
  open_checked(dset, rank, dims);
  return dims;
}

long File::length(const std::string& dset) const { return static_cast<long>(shape(dset, 1)[0]); }

std::vector<double> File::read(const std::string& dset) const {
  std::vector<double> v(static_cast<size_t>(length(dset)));
  read_slab(dset, 0, static_cast<long>(v.size()), v.data());
  return v;
}

void File::read_slab(const std::string& dset, long offset, long count, double* out) const {
  if (count == 0) return;
  std::vector<hsize_t> dims;
  const Handle d = open_checked(dset, 1, dims);
  const long n = static_cast<long>(dims[0]);
  if (offset < 0 || count < 0 || offset > n || count > n - offset)
    fail(dset, "slab " + std::to_string(offset) + "+" + std::to_string(count) + " beyond its length " + std::to_string(n));
  Handle space(H5Dget_space(d.id()), H5Sclose);
  hsize_t off[1] = {static_cast<hsize_t>(offset)}, cnt[1] = {static_cast<hsize_t>(count)};
  H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, off, nullptr, cnt, nullptr);
  Handle mem(H5Screate_simple(1, cnt, nullptr), H5Sclose);
  if (H5Dread(d.id(), H5T_NATIVE_DOUBLE, mem.id(), space.id(), H5P_DEFAULT, out) < 0)
    fail(dset, "read failed (out of range slab or corrupt file)");
}

void File::create_extendible(const std::string& dset, const std::string& units, bool u8) {
  checked_.erase(dset);
  ensure_group(dset.substr(0, dset.rfind('/')));
  hsize_t dims[1] = {0}, maxd[1] = {H5S_UNLIMITED}, chunk[1] = {65536};
  Handle space(H5Screate_simple(1, dims, maxd), H5Sclose);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(plist.id(), 1, chunk);
  Handle d(H5Dcreate2(id(), dset.c_str(), u8 ? H5T_NATIVE_UINT8 : H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                      plist.id(), H5P_DEFAULT),
           H5Dclose);
  if (!d) fail(dset, "cannot create dataset");
  d = Handle();
  set_attr(dset, "units", units);
}

namespace {
void append_1d(const File& f, hid_t file, const std::string& dset, hid_t type, const void* v, long count) {
  Handle d(H5Dopen2(file, dset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d) throw InputError(f.path() + ": " + dset + ": dataset missing");
  Handle space(H5Dget_space(d.id()), H5Sclose);
  hsize_t dims[1];
  H5Sget_simple_extent_dims(space.id(), dims, nullptr);
  hsize_t nd[1] = {dims[0] + static_cast<hsize_t>(count)};
  H5Dset_extent(d.id(), nd);
  Handle fs(H5Dget_space(d.id()), H5Sclose);
  hsize_t off[1] = {dims[0]}, cnt[1] = {static_cast<hsize_t>(count)};
  H5Sselect_hyperslab(fs.id(), H5S_SELECT_SET, off, nullptr, cnt, nullptr);
  Handle mem(H5Screate_simple(1, cnt, nullptr), H5Sclose);
  if (H5Dwrite(d.id(), type, mem.id(), fs.id(), H5P_DEFAULT, v) < 0)
    throw InputError(f.path() + ": " + dset + ": append failed");
}
}  // namespace

void File::append(const std::string& dset, const double* v, long count) {
  checked_.erase(dset);
  append_1d(*this, id(), dset, H5T_NATIVE_DOUBLE, v, count);
}
void File::append_u8(const std::string& dset, const std::uint8_t* v, long count) {
  checked_.erase(dset);
  append_1d(*this, id(), dset, H5T_NATIVE_UINT8, v, count);
}

void File::set_attr(const std::string& obj, const std::string& name, const std::string& value) {
  if (H5Aexists_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.id(), H5T_STR_NULLPAD);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate_by_name(id(), obj.c_str(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT),
           H5Aclose);
  if (!a) fail(obj, "cannot write attribute " + name);
  const std::string v = value.empty() ? std::string(1, '\0') : value;
  H5Awrite(a.id(), type.id(), v.data());
}

void File::set_attr(const std::string& obj, const std::string& name, double value) {
  if (H5Aexists_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate_by_name(id(), obj.c_str(), name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                             H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose);
  if (!a) fail(obj, "cannot write attribute " + name);
  H5Awrite(a.id(), H5T_NATIVE_DOUBLE, &value);
}

bool File::has_attr(const std::string& obj, const std::string& name) const {
  if (!exists(obj)) return false;
  // HDF5 verifies an object header's checksum when it first reads it, which for the root group is here
  const htri_t found = H5Aexists_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT);
  if (found < 0) fail(obj, "its attributes cannot be read (damaged metadata: HDF5 refused its checksum or structure)");
  return found > 0;
}

std::string File::attr_string(const std::string& obj, const std::string& name) const {
  if (!has_attr(obj, name)) fail(obj, "attribute '" + name + "' missing");
  Handle a(H5Aopen_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a) fail(obj, "attribute '" + name + "' cannot be opened");
  detail::check_single_element(a.id(), path_, obj, name);  // H5Aread fills one element per point
  Handle type(H5Aget_type(a.id()), H5Tclose);
  if (H5Tget_class(type.id()) != H5T_STRING) fail(obj, "attribute '" + name + "' is not a string");
  if (H5Tis_variable_str(type.id()) > 0) {
    char* s = nullptr;
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.id(), H5T_VARIABLE);
    // the file's character set (h5py writes UTF-8): HDF5 will not convert ASCII <-> UTF-8
    H5Tset_cset(mt.id(), H5Tget_cset(type.id()));
    if (H5Aread(a.id(), mt.id(), &s) < 0) fail(obj, "attribute '" + name + "' cannot be read as a string");
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  // an attribute lives in its object header (at most 64 KiB) or dense storage: a longer one is hostile
  constexpr size_t kMaxAttr = 1 << 20;
  if (H5Tget_size(type.id()) > kMaxAttr) fail(obj, "attribute '" + name + "' is longer than 1 MiB");
  std::string s(H5Tget_size(type.id()), '\0');
  if (H5Aread(a.id(), type.id(), s.data()) < 0) fail(obj, "attribute '" + name + "' cannot be read as a string");
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

double File::attr_double(const std::string& obj, const std::string& name) const {
  if (!has_attr(obj, name)) fail(obj, "attribute '" + name + "' missing");
  Handle a(H5Aopen_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a) fail(obj, "attribute '" + name + "' cannot be opened");
  detail::check_single_element(a.id(), path_, obj, name);
  double v = 0;
  if (H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v) < 0) fail(obj, "attribute '" + name + "' is not a number");
  return v;
}

}  // namespace annsph::h5
