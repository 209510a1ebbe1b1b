#include "hdf5_checks.hpp"

#include <limits>
#include <vector>

#include "annsph/common/error.hpp"
#include "annsph/common/hdf5_io.hpp"

namespace annsph::h5::detail {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& name, const std::string& what) {
  throw InputError(path + ": " + name + ": " + what);
}

// HDF5's predefined types, which HDF5 and h5py write: a hand-made float (odd exponent or mantissa
// fields, padding) or integer is refused rather than handed to the type conversion.
bool standard_numeric(hid_t type) {
  static const hid_t* const known[] = {
      &H5T_IEEE_F32LE_g, &H5T_IEEE_F32BE_g, &H5T_IEEE_F64LE_g, &H5T_IEEE_F64BE_g, &H5T_STD_I8LE_g,  &H5T_STD_I8BE_g,
      &H5T_STD_I16LE_g,  &H5T_STD_I16BE_g,  &H5T_STD_I32LE_g,  &H5T_STD_I32BE_g,  &H5T_STD_I64LE_g, &H5T_STD_I64BE_g,
      &H5T_STD_U8LE_g,   &H5T_STD_U8BE_g,   &H5T_STD_U16LE_g,  &H5T_STD_U16BE_g,  &H5T_STD_U32LE_g, &H5T_STD_U32BE_g,
      &H5T_STD_U64LE_g,  &H5T_STD_U64BE_g};
  H5open();  // the H5T_*_g ids are set when the library initialises
  for (const hid_t* k : known)
    if (H5Tequal(type, *k) > 0) return true;
  return false;
}

void check_chunks(hid_t dset, hid_t dcpl, const std::vector<hsize_t>& dims, hsize_t elem, hsize_t file_size,
                  const std::string& path, const std::string& name) {
  const int rank = static_cast<int>(dims.size());
  std::vector<hsize_t> chunk(dims.size(), 0);
  if (H5Pget_chunk(dcpl, rank, chunk.data()) != rank) refuse(path, name, "chunk rank differs from the dataset's");
  hsize_t chunk_bytes = elem, max_chunks = 1;
  for (int k = 0; k < rank; ++k) {
    if (chunk[k] == 0) refuse(path, name, "chunk of zero size");
    if (chunk[k] > std::numeric_limits<hsize_t>::max() / chunk_bytes) refuse(path, name, "chunk size overflows");
    chunk_bytes *= chunk[k];
    const hsize_t per_dim = dims[k] / chunk[k] + 1;
    max_chunks = per_dim > std::numeric_limits<hsize_t>::max() / max_chunks ? std::numeric_limits<hsize_t>::max()
                                                                             : max_chunks * per_dim;
  }
  const int nfilters = H5Pget_nfilters(dcpl);
  for (int i = 0; i < nfilters; ++i) {
    unsigned flags = 0;
    size_t nvalues = 0;
    const H5Z_filter_t id = H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &nvalues, nullptr, 0, nullptr, nullptr);
    if (id != H5Z_FILTER_DEFLATE && id != H5Z_FILTER_SHUFFLE && id != H5Z_FILTER_FLETCHER32)
      refuse(path, name, "filter " + std::to_string(id) + " (only deflate, shuffle and fletcher32 are read)");
  }
  // the whole dataset's space (H5S_ALL is not accepted here by 1.10)
  Handle space(H5Dget_space(dset), H5Sclose);
  hsize_t nchunks = 0;
  if (H5Dget_num_chunks(dset, space.id(), &nchunks) < 0) refuse(path, name, "chunk index cannot be read");
  if (nchunks > max_chunks) refuse(path, name, "more stored chunks than its shape holds");
  std::vector<hsize_t> offset(dims.size(), 0);
  for (hsize_t i = 0; i < nchunks; ++i) {
    const std::string which = "chunk " + std::to_string(i);
    hsize_t size = 0;
    haddr_t addr = HADDR_UNDEF;
    unsigned mask = 0;
    if (H5Dget_chunk_info(dset, space.id(), i, offset.data(), &mask, &addr, &size) < 0)
      refuse(path, name, which + " cannot be located");
    for (int k = 0; k < rank; ++k)
      if (offset[k] >= dims[k] || offset[k] % chunk[k] != 0) refuse(path, name, which + " at an offset outside the dataset");
    if (addr == HADDR_UNDEF || addr > file_size || size > file_size - addr)
      refuse(path, name, which + " lies outside the file");
    if (nfilters == 0 && size != chunk_bytes)
      refuse(path, name, which + " stores " + std::to_string(size) + " bytes, its shape " + std::to_string(chunk_bytes));
  }
}

}  // namespace

std::vector<hsize_t> checked_shape(hid_t file, hid_t dset, const std::string& path, const std::string& name,
                                   int rank) {
  Handle type(H5Dget_type(dset), H5Tclose);
  if (!type) refuse(path, name, "datatype cannot be read");
  const H5T_class_t cls = H5Tget_class(type.id());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) refuse(path, name, "expected a numeric dataset");
  if (!standard_numeric(type.id())) refuse(path, name, "expected an IEEE float or a standard integer datatype");
  const hsize_t elem = H5Tget_size(type.id());

  Handle space(H5Dget_space(dset), H5Sclose);
  if (!space || H5Sget_simple_extent_type(space.id()) != H5S_SIMPLE || H5Sget_simple_extent_ndims(space.id()) != rank)
    refuse(path, name, "expected a " + std::to_string(rank) + "-D dataset");
  std::vector<hsize_t> dims(static_cast<size_t>(rank)), maxdims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), maxdims.data());
  hsize_t bytes = elem;
  for (int k = 0; k < rank; ++k) {
    if (maxdims[k] != H5S_UNLIMITED && maxdims[k] < dims[k]) refuse(path, name, "extent beyond its maximum extent");
    if (dims[k] != 0 && bytes > static_cast<hsize_t>(std::numeric_limits<long>::max()) / dims[k])
      refuse(path, name, "size overflows");
    bytes *= dims[k];
  }

  hsize_t file_size = 0;
  if (H5Fget_filesize(file, &file_size) < 0) refuse(path, name, "file size unknown");
  Handle dcpl(H5Dget_create_plist(dset), H5Pclose);
  if (!dcpl) refuse(path, name, "storage properties cannot be read");
  const hsize_t stored = H5Dget_storage_size(dset);
  switch (H5Pget_layout(dcpl.id())) {
    case H5D_COMPACT:  // the data are in the object header: exactly its shape (HDF5 issue #2606)
      if (stored != bytes)
        refuse(path, name, "compact storage of " + std::to_string(stored) + " bytes for a shape of " +
                               std::to_string(bytes) + " bytes (corrupt or hostile file)");
      break;
    case H5D_CONTIGUOUS: {
      if (H5Pget_external_count(dcpl.id()) != 0) refuse(path, name, "data in external files are not read");
      const haddr_t addr = H5Dget_offset(dset);
      if (addr == HADDR_UNDEF) break;  // never written: reads give the fill value
      if (stored < bytes || addr > file_size || stored > file_size - addr)
        refuse(path, name, "contiguous storage of " + std::to_string(stored) + " bytes at byte " +
                               std::to_string(addr) + " for a shape of " + std::to_string(bytes) + " bytes in a file of " +
                               std::to_string(file_size) + " (corrupt or hostile file)");
      break;
    }
    case H5D_CHUNKED:
      check_chunks(dset, dcpl.id(), dims, elem, file_size, path, name);
      break;
    default:  // virtual datasets map other files' data
      refuse(path, name, "storage layout other than compact, contiguous or chunked");
  }
  return dims;
}

void check_single_element(hid_t attr, const std::string& path, const std::string& obj, const std::string& name) {
  Handle space(H5Aget_space(attr), H5Sclose);
  const H5S_class_t cls = space ? H5Sget_simple_extent_type(space.id()) : H5S_NO_CLASS;
  if (cls == H5S_SCALAR) return;
  if (cls != H5S_SIMPLE || H5Sget_simple_extent_npoints(space.id()) != 1)
    refuse(path, obj, "attribute '" + name + "' is not a single value");
}

}  // namespace annsph::h5::detail
