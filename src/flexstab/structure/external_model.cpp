#include "flexstab/structure/external_model.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "flexstab/core/error.hpp"
#include "flexstab/core/input_files.hpp"
#include "flexstab/structure/fortran_number.hpp"
#include "flexstab/structure/op4_reader.hpp"

namespace flexstab::structure {
namespace {

using detail::trim;

std::string num(double v) { return detail::number_text(v, 6); }

std::string size_of(const Eigen::MatrixXd& m) { return std::to_string(m.rows()) + " x " + std::to_string(m.cols()); }

// Shared checks of one square matrix of order n: finite, symmetric, diagonal >= 0.
void check_matrix(const std::string& file, const std::string& name, const Eigen::MatrixXd& A, int n) {
  if (A.rows() != A.cols()) throw InputError(file, 0, name, "a square matrix", size_of(A));
  if (A.rows() != n)
    throw InputError(file, 0, name + " order", std::to_string(n) + " (the DOF count: 6 per node or the DOF list)",
                     std::to_string(A.rows()));
  for (Eigen::Index j = 0; j < A.cols(); ++j)
    for (Eigen::Index i = 0; i < A.rows(); ++i)
      if (!std::isfinite(A(i, j)))
        throw InputError(file, 0, name + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")",
                         "a finite number", num(A(i, j)));
  const double scale = A.cwiseAbs().maxCoeff();
  Eigen::Index i = 0, j = 0;
  const double worst = (A - A.transpose()).cwiseAbs().maxCoeff(&i, &j);
  if (worst > 1e-8 * scale)
    throw InputError(file, 0, name, "a symmetric matrix (|A_ij - A_ji| <= 1e-8 max|A|)",
                     "A(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") = " + num(A(i, j)) + " but A(" +
                         std::to_string(j + 1) + "," + std::to_string(i + 1) + ") = " + num(A(j, i)));
  for (Eigen::Index k = 0; k < A.rows(); ++k)
    if (A(k, k) < -1e-12 * scale)
      throw InputError(file, 0, name + " diagonal (" + std::to_string(k + 1) + ")",
                       ">= 0 (a positive semidefinite matrix)", num(A(k, k)));
}

Mat3 cross_matrix(const Vec3& r) {
  Mat3 S;
  S << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return S;
}

// A node id read as a double (CSV, OP4, HDF5 tables) is a whole number within int's range;
// checked before any conversion, which beyond the range is undefined behaviour.
bool is_node_id(double id) { return id == std::round(id) && std::abs(id) <= 2e9; }

// Nodes from an n x 4 table [id x y z].
void set_nodes(ExternalModel& m, const Eigen::MatrixXd& t, const std::string& file) {
  if (t.cols() != 4) throw InputError(file, 0, "nodes", "4 columns: id, x, y, z", std::to_string(t.cols()) + " columns");
  for (Eigen::Index r = 0; r < t.rows(); ++r) {
    const double id = t(r, 0);
    if (!is_node_id(id)) throw InputError(file, static_cast<int>(r + 1), "node id", "an integer", num(id));
    m.node_ids.push_back(static_cast<int>(id));
    m.positions.emplace_back(t(r, 1), t(r, 2), t(r, 3));
  }
}

// DOFs from pairs (node id, component 1..6).
void set_dofs(ExternalModel& m, const std::vector<std::pair<double, double>>& pairs, const std::string& file) {
  std::map<int, int> index;
  for (std::size_t k = 0; k < m.node_ids.size(); ++k) index[m.node_ids[k]] = static_cast<int>(k);
  for (std::size_t r = 0; r < pairs.size(); ++r) {
    const auto [id, c] = pairs[r];
    const auto it = is_node_id(id) ? index.find(static_cast<int>(id)) : index.end();
    if (it == index.end())
      throw InputError(file, static_cast<int>(r + 1), "dof node id", "a node id of the node table", num(id));
    if (c != std::round(c) || c < 1 || c > 6)
      throw InputError(file, static_cast<int>(r + 1), "dof component", "1..6 (T1 T2 T3 R1 R2 R3)", num(c));
    m.dofs.push_back({it->second, static_cast<int>(c) - 1});
  }
}

void set_modes_frequencies(ExternalModel& m, const Eigen::MatrixXd& f, const std::string& file) {
  if (f.size() == 0) return;
  if (f.rows() != 1 && f.cols() != 1)
    throw InputError(file, 0, "frequencies_hz", "a single row or column", size_of(f));
  m.frequencies_hz = Eigen::Map<const Eigen::VectorXd>(f.data(), f.size());
}

// --- HDF5 reading: raw C API behind RAII guards (io/hdf5_file.hpp only writes). ---
class H5Handle {
 public:
  H5Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Silences HDF5's error stack printing while we probe for optional datasets.
class H5Quiet {
 public:
  H5Quiet() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~H5Quiet() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

bool h5_exists(hid_t file, const std::string& path) {
  // Check each link along the path (H5Lexists fails on a missing intermediate group).
  std::size_t at = 1;
  while (true) {
    const std::size_t next = path.find('/', at);
    const std::string part = path.substr(0, next);
    if (H5Lexists(file, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    at = next + 1;
  }
}

// A dataset of rank 1 or 2 read as doubles (rows x cols; rank 1 gives n x 1).
Eigen::MatrixXd h5_read(hid_t file, const std::string& path, const std::string& fname) {
  H5Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw InputError(fname, 0, path, "a dataset", "cannot open");
  H5Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) throw InputError(fname, 0, path, "a 1- or 2-dimensional dataset", "rank " + std::to_string(rank));
  hsize_t dims[2] = {1, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  const Eigen::Index rows = static_cast<Eigen::Index>(dims[0]), cols = rank == 2 ? static_cast<Eigen::Index>(dims[1]) : 1;
  // Row-major on disk (io::H5Group::write): read into a row-major buffer.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> buf(rows, cols);
  if (buf.size() > 0 && H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    throw InputError(fname, 0, path, "a numeric dataset", "unreadable data");
  return buf;
}

std::vector<double> column(const Eigen::MatrixXd& m, const std::string& file, const std::string& name) {
  if (m.cols() != 1) throw InputError(file, 0, name, "a 1-dimensional dataset", size_of(m));
  return std::vector<double>(m.data(), m.data() + m.size());
}

}  // namespace

std::vector<ExternalDof> ExternalModel::dof_list() const {
  if (!dofs.empty()) return dofs;
  std::vector<ExternalDof> d;
  for (int n = 0; n < static_cast<int>(node_ids.size()); ++n)
    for (int c = 0; c < 6; ++c) d.push_back({n, c});
  return d;
}

int ExternalModel::node_index(int id) const {
  for (std::size_t k = 0; k < node_ids.size(); ++k)
    if (node_ids[k] == id) return static_cast<int>(k);
  throw InputError(source, 0, "node id", "one of the model's nodes", std::to_string(id));
}

void ExternalModel::validate() const {
  const std::string& f = source;
  if (node_ids.empty()) throw InputError(f, 0, "nodes", "at least one node", "none");
  if (positions.size() != node_ids.size())
    throw InputError(f, 0, "node positions", std::to_string(node_ids.size()) + " (one per node id)", std::to_string(positions.size()));
  std::set<int> ids;
  for (std::size_t k = 0; k < node_ids.size(); ++k) {
    if (!ids.insert(node_ids[k]).second) throw InputError(f, 0, "node id", "unique ids", std::to_string(node_ids[k]) + " twice");
    if (!positions[k].allFinite()) throw InputError(f, 0, "node " + std::to_string(node_ids[k]) + " position", "finite", "NaN/Inf");
  }
  std::set<std::pair<int, int>> seen;
  for (const auto& d : dofs) {
    if (d.node < 0 || d.node >= static_cast<int>(node_ids.size()) || d.component < 0 || d.component > 5)
      throw InputError(f, 0, "dof", "a node of the model and component 1..6", std::to_string(d.node) + ":" + std::to_string(d.component + 1));
    if (!seen.insert({d.node, d.component}).second)
      throw InputError(f, 0, "dof", "each (node, component) once",
                       std::to_string(node_ids[d.node]) + ":" + std::to_string(d.component + 1) + " twice");
  }
  const int n = dof_count();
  const bool hasK = stiffness.size() > 0, hasG = flexibility.size() > 0;
  if (hasK == hasG)
    throw InputError(f, 0, "stiffness / flexibility", "exactly one of them", hasK ? "both" : "neither");
  if (mass.size() == 0) throw InputError(f, 0, "mass", "a mass matrix", "none");
  check_matrix(f, "mass", mass, n);
  if (!(mass.diagonal().maxCoeff() > 0.0)) throw InputError(f, 0, "mass", "some positive mass", "a zero matrix");
  if (hasK) check_matrix(f, "stiffness", stiffness, n);
  if (hasG) {
    check_matrix(f, "flexibility", flexibility, n);
    const int c = node_index(clamped_node_id);
    const double scale = flexibility.cwiseAbs().maxCoeff();
    const auto list = dof_list();
    int found = 0;
    for (int i = 0; i < n; ++i) {
      if (list[i].node != c) continue;
      ++found;
      if (flexibility.row(i).cwiseAbs().maxCoeff() > 1e-12 * scale)
        throw InputError(f, 0, "flexibility row of clamped node " + std::to_string(clamped_node_id),
                         "zero (restrained DOF)", "max |G| " + num(flexibility.row(i).cwiseAbs().maxCoeff()));
    }
    if (found != 6)
      throw InputError(f, 0, "clamped node " + std::to_string(clamped_node_id), "all 6 DOFs in the DOF list", std::to_string(found));
  }
  if (mode_shapes.size() > 0 || frequencies_hz.size() > 0) {
    if (mode_shapes.rows() != n)
      throw InputError(f, 0, "mode shapes rows", std::to_string(n) + " (the DOF count)", std::to_string(mode_shapes.rows()));
    if (frequencies_hz.size() != mode_shapes.cols())
      throw InputError(f, 0, "frequencies_hz", std::to_string(mode_shapes.cols()) + " (one per mode shape)",
                       std::to_string(frequencies_hz.size()));
    if (!mode_shapes.allFinite()) throw InputError(f, 0, "mode shapes", "finite values", "NaN/Inf");
    for (Eigen::Index k = 0; k < frequencies_hz.size(); ++k)
      if (!(std::isfinite(frequencies_hz(k)) && frequencies_hz(k) >= 0.0))
        throw InputError(f, 0, "frequencies_hz(" + std::to_string(k + 1) + ")", "finite and >= 0", num(frequencies_hz(k)));
  }
}

AssembledModel to_assembled(const ExternalModel& m) {
  m.validate();
  const int nn = static_cast<int>(m.node_ids.size()), n = 6 * nn;
  if (m.dof_count() != n)
    throw InputError(m.source, 0, "dofs", "all 6 DOFs of every node (" + std::to_string(n) + ") for the assembled form",
                     std::to_string(m.dof_count()));
  // perm[i]: model DOF (6 node + component) of matrix row i.
  const auto list = m.dof_list();
  Eigen::VectorXi perm(n);
  for (int i = 0; i < n; ++i) perm(i) = 6 * list[i].node + list[i].component;
  auto reorder = [&](const Eigen::MatrixXd& A) {
    Eigen::MatrixXd B(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) B(perm(i), perm(j)) = A(i, j);
    return Eigen::MatrixXd(0.5 * (B + B.transpose()));
  };
  AssembledModel a;
  a.positions = m.positions;
  a.node_map.resize(nn);
  for (int k = 0; k < nn; ++k) {
    a.node_map[k].block = k;
    a.block_node.push_back(k);
  }
  a.M = reorder(m.mass);
  if (m.stiffness.size() > 0) {
    a.K = reorder(m.stiffness);
    return a;
  }
  const Eigen::MatrixXd G = reorder(m.flexibility);
  const int c = m.node_index(m.clamped_node_id);
  std::vector<int> rest;
  for (int i = 0; i < n; ++i)
    if (i / 6 != c) rest.push_back(i);
  const int nr = static_cast<int>(rest.size());
  const Eigen::MatrixXd Grr = G(rest, rest);
  Eigen::LLT<Eigen::MatrixXd> llt(Grr);
  if (llt.info() != Eigen::Success)
    throw AnalysisError("external model " + m.source + ": the restrained flexibility is not positive definite "
                        "(a DOF with zero flexibility other than the clamped node's, or a mechanism)");
  const Eigen::MatrixXd Krr = llt.solve(Eigen::MatrixXd::Identity(nr, nr));
  // T: model DOFs -> deformation of the other DOFs relative to the clamped node's rigid
  // motion; u_j(rigid) = u_c + th_c x d = u_c - S(d) th_c, th_j = th_c.
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nr, n);
  for (int r = 0; r < nr; ++r) T(r, rest[r]) = 1.0;
  for (int k = 0; k < nn; ++k) {
    if (k == c) continue;
    const int row0 = 6 * (k < c ? k : k - 1);
    Mat6 Rk = Mat6::Identity();
    Rk.topRightCorner<3, 3>() = -cross_matrix(m.positions[k] - m.positions[c]);
    T.block<6, 6>(row0, 6 * c) = -Rk;
  }
  a.K = T.transpose() * Krr * T;
  a.K = (0.5 * (a.K + a.K.transpose())).eval();
  return a;
}

ExternalModel to_si(const ExternalModel& m, const core::UnitSystem& u) {
  ExternalModel out = m;
  const auto dofs = m.dof_list();
  Eigen::VectorXd D(static_cast<Eigen::Index>(dofs.size()));
  for (std::size_t k = 0; k < dofs.size(); ++k) D(static_cast<Eigen::Index>(k)) = dofs[k].component < 3 ? u.length : 1.0;
  const Eigen::VectorXd Dinv = D.cwiseInverse();
  for (auto& x : out.positions) x *= u.length;
  const double energy = u.force * u.length, kinetic = u.mass * u.length * u.length;
  if (m.stiffness.size()) out.stiffness = energy * Dinv.asDiagonal() * m.stiffness * Dinv.asDiagonal();
  if (m.flexibility.size()) out.flexibility = (D.asDiagonal() * m.flexibility * D.asDiagonal()) / energy;
  if (m.mass.size()) out.mass = kinetic * Dinv.asDiagonal() * m.mass * Dinv.asDiagonal();
  if (m.mode_shapes.size() && m.mode_shapes.rows() == D.size()) out.mode_shapes = D.asDiagonal() * m.mode_shapes;
  return out;
}

Eigen::MatrixXd read_csv_matrix(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", "a readable CSV file", "cannot open");
  core::note_input_file(path);
  std::vector<std::vector<double>> rows;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<double> row;
    std::stringstream ss(t);
    int col = 0;
    for (std::string cell; std::getline(ss, cell, ',');) {
      ++col;
      // Plain C numbers (and Fortran D exponents); NaN and Inf are refused.
      const auto v = detail::parse_real(cell);
      if (!v) throw InputError(path, line_no, "column " + std::to_string(col), "a finite number", "'" + trim(cell) + "'");
      row.push_back(*v);
    }
    if (!t.empty() && t.back() == ',') throw InputError(path, line_no, "column " + std::to_string(col + 1), "a number", "nothing after ','");
    if (!rows.empty() && row.size() != rows.front().size())
      throw InputError(path, line_no, "row length", std::to_string(rows.front().size()) + " values (as the first row)",
                       std::to_string(row.size()));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(path, 0, "matrix", "at least one row", "none");
  Eigen::MatrixXd A(rows.size(), rows.front().size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) A(i, j) = rows[i][j];
  return A;
}

namespace {
std::vector<std::pair<double, double>> pairs_of(const Eigen::MatrixXd& t, const std::string& file) {
  if (t.cols() != 2) throw InputError(file, 0, "dofs", "2 columns: node id, component 1..6", std::to_string(t.cols()) + " columns");
  std::vector<std::pair<double, double>> p;
  for (Eigen::Index r = 0; r < t.rows(); ++r) p.emplace_back(t(r, 0), t(r, 1));
  return p;
}
}  // namespace

ExternalModel load_external_csv(const ExternalCsvFiles& files) {
  ExternalModel m;
  m.source = files.nodes;
  if (files.nodes.empty()) throw InputError("external model (CSV)", 0, "nodes", "a nodes CSV file", "none");
  set_nodes(m, read_csv_matrix(files.nodes), files.nodes);
  if (!files.dofs.empty()) set_dofs(m, pairs_of(read_csv_matrix(files.dofs), files.dofs), files.dofs);
  // Sizes are checked against each matrix's own file first, so the message names it.
  auto load = [&](const std::string& path, Eigen::MatrixXd& into, bool square) {
    if (path.empty()) return;
    into = read_csv_matrix(path);
    const int n = m.dof_count();
    if (into.rows() != n || (square && into.cols() != n))
      throw InputError(path, 0, "matrix size",
                       std::to_string(n) + (square ? " x " + std::to_string(n) : " rows") + " (the DOF count of " +
                           files.nodes + (files.dofs.empty() ? ", 6 per node" : " and " + files.dofs) + ")",
                       size_of(into));
  };
  load(files.stiffness, m.stiffness, true);
  load(files.flexibility, m.flexibility, true);
  load(files.mass, m.mass, true);
  load(files.mode_shapes, m.mode_shapes, false);
  if (!files.frequencies_hz.empty()) set_modes_frequencies(m, read_csv_matrix(files.frequencies_hz), files.frequencies_hz);
  m.clamped_node_id = files.clamped_node_id;
  for (const std::string* p : {&files.stiffness, &files.flexibility, &files.mass})
    if (!p->empty()) m.source += ", " + *p;
  m.validate();
  return m;
}

ExternalModel load_external_op4(const ExternalOp4Files& files) {
  if (files.op4.empty()) throw InputError("external model (OP4)", 0, "op4 files", "at least one", "none");
  std::vector<Op4Matrix> all;
  std::string source;
  for (const auto& p : files.op4) {
    for (auto& mat : read_op4(p)) all.push_back(std::move(mat));
    source += (source.empty() ? "" : ", ") + p;
  }
  auto get = [&](const std::string& name) -> Eigen::MatrixXd {
    const std::string want = detail::upper(trim(name));
    for (const auto& mat : all)
      if (mat.name == want) {
        if (mat.is_complex())
          throw InputError(source, 0, "matrix '" + want + "' NTYPE", "a real matrix (1 or 2)", "complex (" + std::to_string(mat.type) + ")");
        return mat.values;
      }
    std::string present;
    for (const auto& mat : all) present += (present.empty() ? "" : ", ") + mat.name;
    throw InputError(source, 0, "matrix name", "'" + want + "'", "only " + present);
  };
  ExternalModel m;
  m.source = source;
  if (!files.nodes_csv.empty() == !files.nodes_matrix.empty())
    throw InputError(source, 0, "nodes", "the node positions (a nodes CSV file or a nodes matrix), exactly one of them",
                     files.nodes_csv.empty() ? "neither (OP4 files hold matrices only)" : "both");
  if (!files.nodes_csv.empty()) set_nodes(m, read_csv_matrix(files.nodes_csv), files.nodes_csv);
  else set_nodes(m, get(files.nodes_matrix), source + " matrix " + files.nodes_matrix);
  if (!files.dofs_csv.empty()) set_dofs(m, pairs_of(read_csv_matrix(files.dofs_csv), files.dofs_csv), files.dofs_csv);
  if (!files.stiffness.empty()) m.stiffness = get(files.stiffness);
  if (!files.flexibility.empty()) m.flexibility = get(files.flexibility);
  if (!files.mass.empty()) m.mass = get(files.mass);
  if (!files.mode_shapes.empty()) m.mode_shapes = get(files.mode_shapes);
  if (!files.frequencies_hz.empty()) set_modes_frequencies(m, get(files.frequencies_hz), source);
  m.clamped_node_id = files.clamped_node_id;
  m.validate();
  return m;
}

ExternalModel load_external_hdf5(const std::string& path) {
  H5Quiet quiet;
  H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw InputError(path, 0, "file", "a readable HDF5 file", "cannot open");
  core::note_input_file(path);
  const hid_t f = file.get();
  auto need = [&](const std::string& name) {
    if (!h5_exists(f, name)) throw InputError(path, 0, name, "a dataset", "absent");
    return h5_read(f, name, path);
  };
  ExternalModel m;
  m.source = path;
  const auto ids = column(need("/nodes/id"), path, "/nodes/id");
  const Eigen::MatrixXd xyz = need("/nodes/xyz");
  if (xyz.cols() != 3 || xyz.rows() != static_cast<Eigen::Index>(ids.size()))
    throw InputError(path, 0, "/nodes/xyz", std::to_string(ids.size()) + " x 3 (one row per /nodes/id)", size_of(xyz));
  Eigen::MatrixXd table(ids.size(), 4);
  for (std::size_t k = 0; k < ids.size(); ++k) table.row(k) << ids[k], xyz(k, 0), xyz(k, 1), xyz(k, 2);
  set_nodes(m, table, path + " /nodes");
  if (h5_exists(f, "/dofs/node_id") || h5_exists(f, "/dofs/component")) {
    const auto dn = column(need("/dofs/node_id"), path, "/dofs/node_id");
    const auto dc = column(need("/dofs/component"), path, "/dofs/component");
    if (dn.size() != dc.size())
      throw InputError(path, 0, "/dofs/component", std::to_string(dn.size()) + " entries (as /dofs/node_id)", std::to_string(dc.size()));
    std::vector<std::pair<double, double>> p;
    for (std::size_t k = 0; k < dn.size(); ++k) p.emplace_back(dn[k], dc[k]);
    set_dofs(m, p, path + " /dofs");
  }
  if (h5_exists(f, "/stiffness")) m.stiffness = need("/stiffness");
  if (h5_exists(f, "/flexibility")) {
    m.flexibility = need("/flexibility");
    const auto c = column(need("/clamped_node_id"), path, "/clamped_node_id");
    if (c.size() != 1) throw InputError(path, 0, "/clamped_node_id", "one node id", std::to_string(c.size()) + " values");
    if (!is_node_id(c[0]))
      throw InputError(path, 0, "/clamped_node_id", "an integer node id", num(c[0]));
    m.clamped_node_id = static_cast<int>(c[0]);
  }
  m.mass = need("/mass");
  if (h5_exists(f, "/modes/shapes")) {
    m.mode_shapes = need("/modes/shapes");
    set_modes_frequencies(m, need("/modes/frequency_hz"), path);
  }
  m.validate();
  return m;
}

}  // namespace flexstab::structure
