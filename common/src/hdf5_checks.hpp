#pragma once
// Checks of an input dataset's and attribute's own metadata before HDF5 reads its data. libhdf5
// (1.10.8 in Debian 12) trusts what a file says about its storage: a compact dataset whose stored
// size is smaller than its dataspace makes H5Dread copy past the stored bytes (HDF5 issue #2606,
// fixed upstream after 1.10.8), and an attribute read writes as many elements as the file's
// dataspace holds into a buffer we size. These checks accept what HDF5 itself writes (our writers,
// h5py) and refuse anything else with an InputError naming the file and the object.
#include <hdf5.h>

#include <string>
#include <vector>

namespace annsph::h5::detail {

// A dataset of `rank` dimensions and an IEEE float or a standard integer type, stored compact,
// contiguous (in this file, not external) or in chunks (deflate/shuffle/fletcher32 filters only),
// whose stored bytes match its shape and lie inside the file. Returns its dimensions.
std::vector<hsize_t> checked_shape(hid_t file, hid_t dset, const std::string& path, const std::string& name, int rank);

// An attribute holding exactly one element (a scalar, or a 1-element simple dataspace).
void check_single_element(hid_t attr, const std::string& path, const std::string& obj, const std::string& name);

}  // namespace annsph::h5::detail
