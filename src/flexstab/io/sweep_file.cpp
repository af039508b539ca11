#include "flexstab/io/sweep_file.hpp"

#include <hdf5.h>

#include <filesystem>
#include <stdexcept>

#include "flexstab/io/atomic_file.hpp"
#include "flexstab/io/hdf5_file.hpp"

namespace flexstab::io {

namespace fs = std::filesystem;

namespace {
const char* kInputs[] = {"mach", "alpha_deg", "beta_deg", "phat", "qhat", "rhat"};
const char* kCoefficients[] = {"CL", "CD", "CDi", "CY", "Cl", "Cm", "Cn", "CL0", "Cm0", "x_np"};

double read_double_attribute(hid_t loc, const char* name) {
  double v = 0;
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}
}  // namespace

std::set<std::string> completed_cases(const std::string& path) {
  std::set<std::string> done;
  if (!fs::exists(path)) return done;
  auto f = H5File::open_read_only(path);
  if (!f.has("cases")) return done;
  auto cases = f.group("cases");
  for (const auto& name : cases.children())
    if (!cases.group(name).string_attribute("status").empty()) done.insert(name);
  return done;
}

void append_cases(const std::string& path, const std::string& title, const std::vector<nlohmann::json>& records) {
  if (records.empty()) return;
  // Published whole (publish_h5): the old file read into memory, extended there, written
  // to a temporary file, read back, renamed over the old. A failure leaves the old file.
  const bool existed = fs::exists(path);
  publish_h5(path, [&](H5File& f) {
    if (!existed) f.attribute("title", title);
    auto cases = f.group("cases");
    for (const auto& r : records) {
      const std::string name = r.at("name");
      if (cases.has(name)) continue;  // recorded by an earlier run
      auto g = cases.group(name);
      for (const char* k : kInputs) g.attribute(k, r.at(k).get<double>());
      std::vector<std::string> cn;
      std::vector<double> cd;
      for (const auto& [k, v] : r.at("controls").items()) { cn.push_back(k); cd.push_back(v.get<double>()); }
      g.write_strings("control_names", cn);
      g.write("control_deflection_deg", cd);
      // Optional inputs of the SD&SS axes (absent when the sweep does not vary them).
      for (const char* k : {"altitude_m", "dynamic_pressure_Pa", "mass_kg", "cg_x_m"})
        if (r.contains(k) && !r.at(k).is_null()) g.attribute(k, r.at(k).get<double>());
      if (r.at("status") == "failed") {
        g.attribute("error", r.at("error").get<std::string>());
      } else {
        auto c = g.group("coefficients");
        for (const char* k : kCoefficients)
          if (r.at("coefficients").contains(k) && !r.at("coefficients").at(k).is_null())
            c.attribute(k, r.at("coefficients").at(k).get<double>());
        auto d = g.group("derivatives");
        const auto& rows = r.at("derivatives").at("value");
        Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.at(0).size()));
        for (Eigen::Index i = 0; i < m.rows(); ++i)
          for (Eigen::Index j = 0; j < m.cols(); ++j) m(i, j) = rows.at(i).at(j).get<double>();
        d.write("value", m);
        d.write_strings("outputs", {"CL", "CD", "CY", "Cl", "Cm", "Cn"});
        d.write_strings("inputs", r.at("derivatives").at("inputs").get<std::vector<std::string>>());
        if (r.contains("sdss")) {
          // The whole SD&SS record as JSON text (docs/output.md, summary.json's `sdss`), and
          // the headline numbers of each column as attributes for quick plotting.
          auto sd = g.group("sdss");
          sd.attribute("json", r.at("sdss").dump());
          for (const auto& col : r.at("sdss").at("columns")) {
            auto cg = sd.group(col.at("name").get<std::string>());
            cg.attribute("alpha_deg", col.at("alpha").get<double>() * 180.0 / 3.14159265358979323846);
            for (const char* k : {"CL_alpha", "Cm_alpha", "Cm_q", "Cl_p", "Cn_beta"})
              cg.attribute(k, col.at("derivatives").at(k).get<double>());
            for (const char* k : {"static_margin", "maneuver_margin", "elevator_per_g_rad"}) {
              const auto& v = col.at("static_stability").at(k);
              if (!v.is_null()) cg.attribute(k, v.get<double>());
            }
          }
        }
      }
      // The status is written last: a case group without one is not complete.
      g.attribute("status", r.at("status").get<std::string>());
    }
  }, [&](const std::string& tmp) {
    auto f = H5File::open_read_only(tmp);
    auto cases = f.group("cases");
    for (const auto& r : records) {
      const std::string name = r.at("name");
      if (!cases.has(name) || cases.group(name).string_attribute("status").empty())
        throw std::runtime_error("case " + name + " is not complete in " + tmp);
    }
  }, existed);
}

std::vector<nlohmann::json> read_cases(const std::string& path) {
  std::vector<nlohmann::json> out;
  auto f = H5File::open_read_only(path);
  auto cases = f.group("cases");
  for (const auto& name : cases.children()) {
    auto g = cases.group(name);
    nlohmann::json r;
    r["name"] = name;
    r["status"] = g.string_attribute("status");
    const std::string where = "/cases/" + name;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t grp = H5Gopen2(file, where.c_str(), H5P_DEFAULT);
    for (const char* k : kInputs) r[k] = read_double_attribute(grp, k);
    if (r["status"] == "ok") {
      const hid_t c = H5Gopen2(grp, "coefficients", H5P_DEFAULT);
      for (const char* k : kCoefficients)
        if (H5Aexists(c, k) > 0) r["coefficients"][k] = read_double_attribute(c, k);
      H5Gclose(c);
      const hid_t d = H5Dopen2(grp, "derivatives/value", H5P_DEFAULT);
      const hid_t s = H5Dget_space(d);
      hsize_t dims[2] = {0, 0};
      H5Sget_simple_extent_dims(s, dims, nullptr);
      std::vector<double> v(dims[0] * dims[1]);
      H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
      H5Sclose(s);
      H5Dclose(d);
      r["derivatives"] = v;
      r["control_names"] = g.read_strings("control_names");
      r["control_deflection_deg"] = g.read_doubles("control_deflection_deg");
      if (g.has("sdss")) r["sdss"] = nlohmann::json::parse(g.group("sdss").string_attribute("json"));
    } else {
      r["error"] = g.string_attribute("error");
    }
    H5Gclose(grp);
    H5Fclose(file);
    out.push_back(r);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a["name"] < b["name"]; });
  return out;
}

}  // namespace flexstab::io
