#pragma once
// Thin RAII layer over the HDF5 C API: the handful of operations every stage needs (1-D double
// datasets with a `units` attribute, string attributes, groups, streaming by slabs). Errors are
// InputErrors naming the file and the object. Built against the serial HDF5 (annsph_hdf5) or the
// Open MPI one (annsph_hdf5_mpi, common/CMakeLists.txt); the latter adds files opened by every
// rank of a communicator together.
#include <hdf5.h>

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace annsph::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t id() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// What a reader accepts of a file's metadata. libhdf5 decodes a file's metadata before any check of
// ours can run, and 1.10.8 (Debian 12) trusts the sizes it finds there: its attribute, local-heap and
// object-header decoders read past a damaged message (HDF5 issues #1368 and #2529, fixed in 1.14.1
// by PR #2749; tests/fuzz/findings/README.md). In the format of HDF5 1.8 and later (superblock 2 or
// later) every metadata block carries a checksum that HDF5 verifies before it decodes the block, so a
// damaged file is refused, not decoded. Every reader insists on it; `any` exists for the tests of
// our own structural checks (hdf5_checks.hpp), which a file with valid checksums can still fail.
enum class Metadata { any, checksummed };

class File {
 public:
  static File open_read(const std::string& path, Metadata accept = Metadata::checksummed);
  static File open_rw(const std::string& path, Metadata accept = Metadata::checksummed);
  // Truncates: callers write to a temp path. Metadata with checksums (superblock version 2 or
  // later, object header version 2); readable by HDF5 1.8 and later.
  static File create(const std::string& path);
#ifdef H5_HAVE_PARALLEL
  // Collective over comm (MPI-IO): every rank then makes every group, dataset and attribute call
  // with the same arguments; dataset contents are written by selection (H5Dwrite with the
  // transfer list transfer_collective()).
  static File create(const std::string& path, MPI_Comm comm);
  static Handle transfer_collective();  // a dataset transfer property list
#endif
  const std::string& path() const { return path_; }
  hid_t id() const { return h_.id(); }

  bool exists(const std::string& obj) const;  // path like "/a/b"; intermediate groups checked
  void ensure_group(const std::string& group);
  std::vector<std::string> children(const std::string& group) const;

  void write(const std::string& dset, std::span<const double> v, const std::string& units);
  void write(const std::string& dset, const std::vector<double>& v, const std::string& units) {
    write(dset, std::span<const double>(v), units);
  }
  void write_u8(const std::string& dset, const std::vector<std::uint8_t>& v, const std::string& units);
  std::vector<double> read(const std::string& dset) const;
  long length(const std::string& dset) const;                 // 1-D datasets only
  // The dimensions of a numeric dataset of `rank` dimensions, after checking that its stored
  // bytes match them (a hostile file's metadata would otherwise make HDF5 read out of bounds):
  // call it before any H5Dread of a dataset from a file we did not just write.
  std::vector<hsize_t> shape(const std::string& dset, int rank) const;
  void read_slab(const std::string& dset, long offset, long count, double* out) const;

  // Extendible 1-D dataset for streaming writes.
  void create_extendible(const std::string& dset, const std::string& units, bool u8 = false);
  void append(const std::string& dset, const double* v, long count);
  void append_u8(const std::string& dset, const std::uint8_t* v, long count);

  void set_attr(const std::string& obj, const std::string& name, const std::string& value);
  void set_attr(const std::string& obj, const std::string& name, double value);
  bool has_attr(const std::string& obj, const std::string& name) const;
  std::string attr_string(const std::string& obj, const std::string& name) const;
  double attr_double(const std::string& obj, const std::string& name) const;

 private:
  File(Handle h, std::string path) : h_(std::move(h)), path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& obj, const std::string& what) const;
  // Opens a numeric dataset of `rank` dimensions whose metadata passed the checks of
  // src/hdf5_checks.hpp (once per dataset until this File writes to it) and sets its dimensions.
  Handle open_checked(const std::string& dset, int rank, std::vector<hsize_t>& dims) const;
  Handle h_;
  std::string path_;
  mutable std::map<std::string, std::vector<hsize_t>> checked_;
};

}  // namespace annsph::h5
