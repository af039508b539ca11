// Small RAII wrappers over the HDF5 C API: a file, groups, datasets and attributes.
// No raw hid_t leaves this room.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace flexstab::io {

class H5Group {
 public:
  H5Group(const H5Group&) = delete;
  H5Group& operator=(const H5Group&) = delete;
  H5Group(H5Group&& o) noexcept;
  ~H5Group();

  H5Group group(const std::string& name);  ///< create (or open) a subgroup
  void write(const std::string& name, const std::vector<double>& v);
  void write(const std::string& name, const std::vector<int>& v);
  void write(const std::string& name, const Eigen::MatrixXd& m);  ///< rows x cols, row major on disk
  void write_strings(const std::string& name, const std::vector<std::string>& v);
  /// rows x cols of native ints, row major on disk. A name of its own: an overload of
  /// write() would make write(name, VectorXd) ambiguous (Eigen converts to either matrix).
  void write_int_matrix(const std::string& name, const Eigen::MatrixXi& m);
  void attribute(const std::string& name, double v);
  void attribute(const std::string& name, const std::string& v);
  /// A native-int scalar attribute (a distinct name: attribute(name, 3) writes a double).
  void int_attribute(const std::string& name, int v);

  bool has(const std::string& name) const;             ///< a link of that name exists
  std::vector<std::string> children() const;           ///< names of the links in this group
  std::string string_attribute(const std::string& name) const;  ///< "" when absent
  /// A 1-D dataset of doubles or of variable-length strings, as write() and write_strings()
  /// wrote it; std::runtime_error naming it when absent or of another type.
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;

 protected:
  explicit H5Group(long long id) : id_(id) {}
  long long id_ = -1;
  friend class H5File;
};

class H5File : public H5Group {
 public:
  /// Create (truncate) a file for writing.
  static H5File create(const std::string& path);
  /// Open an existing file for reading and writing.
  static H5File open(const std::string& path);

 private:
  explicit H5File(long long id) : H5Group(id) {}
};

}  // namespace flexstab::io
