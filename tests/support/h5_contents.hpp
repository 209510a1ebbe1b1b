#pragma once
// The contents of an HDF5 file's root group as text, for comparing two files by what they hold
// rather than by their bytes (the layout HDF5 chooses may differ between serial and MPI-IO
// writes): each dataset's shape and values (hex floats, exact), and every attribute.
#include <hdf5.h>

#include <cstdio>
#include <string>
#include <vector>

namespace annsph::test {

inline herr_t h5_attribute_text(hid_t obj, const char* name, const H5A_info_t*, void* out) {
  auto& s = *static_cast<std::string*>(out);
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  s += std::string("  @") + name + " = ";
  if (H5Tget_class(t) == H5T_STRING) {
    std::string v(H5Tget_size(t), '\0');
    H5Aread(a, t, v.data());
    s += v;
  } else {
    double v = 0;
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    char b[40];
    std::snprintf(b, sizeof b, "%a", v);
    s += b;
  }
  s += "\n";
  H5Tclose(t);
  H5Aclose(a);
  return 0;
}

inline herr_t h5_dataset_text(hid_t group, const char* name, const H5L_info_t*, void* out) {
  auto& s = *static_cast<std::string*>(out);
  const hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
  if (d < 0) return 0;  // a group
  const hid_t space = H5Dget_space(d);
  hsize_t dims[4] = {0, 0, 0, 0};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  hsize_t count = 1;
  s += std::string(name) + " [";
  for (int k = 0; k < rank; ++k) s += (k ? " x " : "") + std::to_string(dims[k]), count *= dims[k];
  s += "]\n";
  std::vector<double> v(count);
  if (count) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  char b[40];
  for (const double x : v) std::snprintf(b, sizeof b, " %a", x), s += b;
  s += "\n";
  H5Aiterate2(d, H5_INDEX_NAME, H5_ITER_INC, nullptr, h5_attribute_text, out);
  H5Sclose(space);
  H5Dclose(d);
  return 0;
}

inline std::string h5_contents(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // groups are tried as datasets: no error stacks
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return "(cannot open " + path + ")";
  std::string s;
  H5Aiterate2(f, H5_INDEX_NAME, H5_ITER_INC, nullptr, h5_attribute_text, &s);
  H5Literate(f, H5_INDEX_NAME, H5_ITER_INC, nullptr, h5_dataset_text, &s);
  H5Fclose(f);
  return s;
}

}  // namespace annsph::test
