#include "flexstab/io/hdf5_file.hpp"

#include <hdf5.h>

#include <cstring>
#include <stdexcept>

namespace flexstab::io {

namespace {
hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}
void check(herr_t status, const std::string& what, int) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

void write_dataset(hid_t loc, const std::string& name, hid_t type, int rank, const hsize_t* dims,
                   const void* data) {
  const hid_t space = check(H5Screate_simple(rank, dims, nullptr), "create dataspace for " + name);
  const hid_t set = H5Dcreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {
    H5Sclose(space);
    throw std::runtime_error("HDF5: cannot create dataset " + name);
  }
  const herr_t st = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  H5Sclose(space);
  check(st, "write dataset " + name, 0);
}

void write_scalar_attribute(hid_t loc, const std::string& name, hid_t type, const void* value) {
  const hid_t space = check(H5Screate(H5S_SCALAR), "create dataspace for attribute " + name);
  const hid_t a = H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = a >= 0 ? H5Awrite(a, type, value) : -1;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  check(st, "write attribute " + name, 0);
}
}  // namespace

H5Group::H5Group(H5Group&& o) noexcept : id_(o.id_) { o.id_ = -1; }

H5Group::~H5Group() {
  if (id_ < 0) return;
  const H5I_type_t t = H5Iget_type(id_);
  if (t == H5I_FILE) H5Fclose(id_);
  else if (t == H5I_GROUP) H5Gclose(id_);
}

H5File H5File::create(const std::string& path) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("HDF5: cannot create " + path);
  return H5File(f);
}

H5File H5File::open(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("HDF5: cannot open " + path);
  return H5File(f);
}

bool H5Group::has(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

std::vector<std::string> H5Group::children() const {
  std::vector<std::string> out;
  H5Literate(id_, H5_INDEX_NAME, H5_ITER_INC, nullptr,
              [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
                static_cast<std::vector<std::string>*>(data)->push_back(name);
                return 0;
              },
              &out);
  return out;
}

std::string H5Group::string_attribute(const std::string& name) const {
  if (H5Aexists(id_, name.c_str()) <= 0) return "";
  const hid_t a = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  const std::size_t n = H5Tget_size(t);
  std::string v(n, '\0');
  H5Aread(a, t, v.data());
  H5Tclose(t);
  H5Aclose(a);
  v.resize(std::strlen(v.c_str()));
  return v;
}

namespace {
// The element count of a 1-D dataset, its handle open (closed by the caller).
hsize_t open_vector(hid_t loc, const std::string& name, hid_t& set) {
  set = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "open dataset " + name);
  const hid_t space = H5Dget_space(set);
  hsize_t n = 0;
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank == 1) H5Sget_simple_extent_dims(space, &n, nullptr);
  H5Sclose(space);
  if (rank != 1) {
    H5Dclose(set);
    throw std::runtime_error("HDF5: dataset " + name + " is not one-dimensional");
  }
  return n;
}
}  // namespace

std::vector<double> H5Group::read_doubles(const std::string& name) const {
  hid_t set = -1;
  std::vector<double> v(open_vector(id_, name, set));
  const herr_t st = v.empty() ? 0 : H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  check(st, "read dataset " + name + " as doubles", 0);
  return v;
}

std::vector<std::string> H5Group::read_strings(const std::string& name) const {
  hid_t set = -1;
  const hsize_t n = open_vector(id_, name, set);
  std::vector<char*> p(n, nullptr);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const herr_t st = n == 0 ? 0 : H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data());
  std::vector<std::string> out;
  if (st >= 0)
    for (char* c : p) out.emplace_back(c ? c : "");
  if (st >= 0 && n > 0) {
    const hid_t space = H5Dget_space(set);
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, p.data());
    H5Sclose(space);
  }
  H5Tclose(type);
  H5Dclose(set);
  check(st, "read dataset " + name + " as strings", 0);
  return out;
}

H5Group H5Group::group(const std::string& name) {
  hid_t g;
  if (H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0)
    g = H5Gopen2(id_, name.c_str(), H5P_DEFAULT);
  else
    g = H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  return H5Group(check(g, "create group " + name));
}

void H5Group::write(const std::string& name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  write_dataset(id_, name, H5T_NATIVE_DOUBLE, 1, &n, v.data());
}

void H5Group::write(const std::string& name, const std::vector<int>& v) {
  const hsize_t n = v.size();
  write_dataset(id_, name, H5T_NATIVE_INT, 1, &n, v.data());
}

void H5Group::write(const std::string& name, const Eigen::MatrixXd& m) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  const hsize_t dims[2] = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
  write_dataset(id_, name, H5T_NATIVE_DOUBLE, 2, dims, r.data());
}

void H5Group::write_int_matrix(const std::string& name, const Eigen::MatrixXi& m) {
  const Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  const hsize_t dims[2] = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
  write_dataset(id_, name, H5T_NATIVE_INT, 2, dims, r.data());
}

void H5Group::write_strings(const std::string& name, const std::vector<std::string>& v) {
  std::vector<const char*> p;
  for (const auto& s : v) p.push_back(s.c_str());
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hsize_t n = v.size();
  try {
    write_dataset(id_, name, type, 1, &n, p.data());
  } catch (...) {
    H5Tclose(type);
    throw;
  }
  H5Tclose(type);
}

void H5Group::attribute(const std::string& name, double v) {
  write_scalar_attribute(id_, name, H5T_NATIVE_DOUBLE, &v);
}

void H5Group::int_attribute(const std::string& name, int v) {
  write_scalar_attribute(id_, name, H5T_NATIVE_INT, &v);
}

void H5Group::attribute(const std::string& name, const std::string& v) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, v.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(id_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = a >= 0 ? H5Awrite(a, type, v.c_str()) : -1;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  check(st, "write attribute " + name, 0);
}

}  // namespace flexstab::io
