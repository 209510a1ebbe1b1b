#include "particle_h5.hpp"

#include <algorithm>
#include <exception>
#include <numeric>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"

#ifndef H5_HAVE_PARALLEL
#error "the solver is built against the Open MPI HDF5 (libhdf5-openmpi-dev, annsph_hdf5_mpi)"
#endif

namespace annsph::io {
namespace {
using h5::Handle;

// The rank's particles in global-id order, and that order cut into runs of consecutive ids: one
// hyperslab each (a slab of the rod is one run).
struct Selection {
  std::vector<std::size_t> order;  // positions in OwnedParticles, by ascending global id
  std::vector<std::pair<std::uint64_t, std::uint64_t>> runs;  // (first global id, count)
};

Selection select(const OwnedParticles& o) {
  Selection s;
  s.order.resize(o.local.size());
  std::iota(s.order.begin(), s.order.end(), std::size_t{0});
  if (!std::is_sorted(o.global.begin(), o.global.end()))
    std::sort(s.order.begin(), s.order.end(), [&](std::size_t a, std::size_t b) { return o.global[a] < o.global[b]; });
  for (const std::size_t k : s.order) {
    const std::uint64_t g = o.global[k];
    if (!s.runs.empty() && s.runs.back().first + s.runs.back().second == g)
      ++s.runs.back().second;
    else
      s.runs.push_back({g, 1});
  }
  return s;
}

// The file space of a [total x components] dataset with this rank's rows selected.
Handle file_space(const OwnedParticles& o, const Selection& s, int components) {
  const int rank = components == 1 ? 1 : 2;
  const hsize_t dims[2] = {o.total, static_cast<hsize_t>(components)};
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  H5Sselect_none(space.id());
  for (const auto& [first, count] : s.runs) {
    const hsize_t start[2] = {first, 0}, cnt[2] = {count, static_cast<hsize_t>(components)};
    H5Sselect_hyperslab(space.id(), H5S_SELECT_OR, start, nullptr, cnt, nullptr);
  }
  return space;
}

Handle memory_space(std::size_t values) {
  const hsize_t dims[1] = {std::max<hsize_t>(values, 1)};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  if (values == 0) H5Sselect_none(space.id());
  return space;
}
}  // namespace

OwnedParticles owned_particles(const sph::Particles& p) {
  OwnedParticles o;
  o.total = p.total;
  o.local.resize(p.last - p.first);
  std::iota(o.local.begin(), o.local.end(), p.first);
  o.global.resize(o.local.size());
  for (std::size_t k = 0; k < o.local.size(); ++k) o.global[k] = p.global(o.local[k]);
  return o;
}

OwnedParticles stored_particles(const sph::Particles& p) {
  OwnedParticles o;
  o.total = p.total;
  o.local.resize(p.n);
  std::iota(o.local.begin(), o.local.end(), std::size_t{0});
  o.global.resize(p.n);
  for (std::size_t k = 0; k < p.n; ++k) o.global[k] = p.global(k);
  return o;
}

h5::File create_shared(const std::string& path, const parallel::Comm& c) {
  return c.serial() ? h5::File::create(path) : h5::File::create(path, c.handle());
}

void write_atomically_collective(const parallel::Comm& c, const std::string& target,
                                 const std::function<void(const std::string& tmp)>& write) {
  if (c.serial()) {
    write_atomically(target, [&](const std::filesystem::path& tmp) { write(tmp.string()); });
    return;
  }
  // Every rank writes into rank 0's temporary; each rank's failure is agreed on before rank 0
  // renames, and rank 0's rename before anyone returns.
  const auto write_here = [&](const std::string& tmp) {
    std::exception_ptr local;
    try {
      write(tmp);
    } catch (...) {
      local = std::current_exception();
    }
    if (c.any(local != nullptr)) {
      if (local) std::rethrow_exception(local);
      throw InputError(target + ": another rank failed to write its part");
    }
  };
  if (c.rank() == 0) {
    std::exception_ptr failed;
    bool shared = false;
    try {
      write_atomically(target, [&](const std::filesystem::path& tmp) {
        std::string t = tmp.string();
        c.bcast(t, 0);
        shared = true;
        write_here(t);
      });
    } catch (...) {
      failed = std::current_exception();
    }
    if (!shared) {
      std::string none;
      c.bcast(none, 0);
    }
    c.bcast(failed == nullptr, 0);
    if (failed) std::rethrow_exception(failed);
    return;
  }
  std::string tmp;
  c.bcast(tmp, 0);
  std::exception_ptr failed;
  if (!tmp.empty()) {
    try {
      write_here(tmp);
    } catch (...) {
      failed = std::current_exception();
    }
  }
  const bool ok = c.bcast(false, 0);
  if (failed) std::rethrow_exception(failed);
  if (!ok) throw InputError(target + ": not written (rank 0 could not write or rename it)");
}

void write_particle_field(h5::File& f, const parallel::Comm& c, const std::string& dset, const OwnedParticles& o,
                          int components, const std::function<void(std::size_t, double*)>& value,
                          const std::string& units) {
  const Selection s = select(o);
  const int rank = components == 1 ? 1 : 2;
  const hsize_t dims[2] = {o.total, static_cast<hsize_t>(components)};
  f.ensure_group(dset.substr(0, dset.rfind('/')));
  {
    Handle full(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    Handle d(H5Dcreate2(f.id(), dset.c_str(), H5T_IEEE_F64LE, full.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
    if (!d) throw InputError(f.path() + ": " + dset + ": cannot create dataset");
    std::vector<double> buf(s.order.size() * static_cast<std::size_t>(components));
    for (std::size_t j = 0; j < s.order.size(); ++j) value(o.local[s.order[j]], &buf[j * components]);
    const Handle fs = file_space(o, s, components), mem = memory_space(buf.size());
    const Handle dxpl = c.serial() ? Handle() : h5::File::transfer_collective();
    if (H5Dwrite(d.id(), H5T_NATIVE_DOUBLE, mem.id(), fs.id(), dxpl ? dxpl.id() : H5P_DEFAULT, buf.data()) < 0)
      throw InputError(f.path() + ": " + dset + ": write failed");
  }
  f.set_attr(dset, "units", units);
}

void write_particle_field(h5::File& f, const parallel::Comm& c, const std::string& dset, const OwnedParticles& o,
                          std::span<const double> v, const std::string& units) {
  write_particle_field(f, c, dset, o, 1, [&](std::size_t i, double* out) { *out = v[i]; }, units);
}

void read_particle_field(const h5::File& f, const std::string& dset, const OwnedParticles& o,
                         const std::function<void(std::size_t, double)>& store) {
  if (f.length(dset) != static_cast<long>(o.total))
    throw InputError(f.path() + ": " + dset + ": wrong length (" + std::to_string(f.length(dset)) + ", expected " +
                     std::to_string(o.total) + ")");
  const Selection s = select(o);
  Handle d(H5Dopen2(f.id(), dset.c_str(), H5P_DEFAULT), H5Dclose);
  std::vector<double> buf(s.order.size());
  const Handle fs = file_space(o, s, 1), mem = memory_space(buf.size());
  if (H5Dread(d.id(), H5T_NATIVE_DOUBLE, mem.id(), fs.id(), H5P_DEFAULT, buf.data()) < 0)
    throw InputError(f.path() + ": " + dset + ": read failed");
  for (std::size_t j = 0; j < s.order.size(); ++j) store(o.local[s.order[j]], buf[j]);
}

}  // namespace annsph::io
