#include "flexstab/config/input_fingerprint.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>

#include "flexstab/core/error.hpp"
#include "flexstab/core/sha256.hpp"
#include "flexstab/core/version.hpp"

namespace flexstab::config {

namespace {
// Length-prefixed, so that no two different trees give the same text.
void canonical(const YAML::Node& n, std::string& out) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      std::map<std::string, YAML::Node> sorted;
      for (const auto& kv : n) sorted.emplace(kv.first.Scalar(), kv.second);
      out += "{";
      for (const auto& [k, v] : sorted) {
        out += fmt::format("{}:{}=", k.size(), k);
        canonical(v, out);
        out += ";";
      }
      out += "}";
      break;
    }
    case YAML::NodeType::Sequence:
      out += "[";
      for (const auto& v : n) {
        canonical(v, out);
        out += ";";
      }
      out += "]";
      break;
    case YAML::NodeType::Scalar:
      out += fmt::format("s{}:{}", n.Scalar().size(), n.Scalar());
      break;
    default:
      out += "~";
  }
}

std::string number(double v) { return fmt::format("{:.17g}", v); }
std::string number(const std::optional<double>& v) { return v ? number(*v) : "none"; }
}  // namespace

std::string canonical_yaml(const YAML::Node& node) {
  std::string out;
  canonical(node, out);
  return out;
}

std::string case_fingerprint(const YAML::Node& root, const std::vector<std::string>& files) {
  core::Sha256 h;
  h.update("flexstab input fingerprint 1\n");
  h.update(std::string("program ") + core::version() + " " + core::git_commit() + "\n");
  YAML::Node numbers(YAML::NodeType::Map);
  if (root.IsMap())
    for (const auto& kv : root) {
      const std::string k = kv.first.Scalar();
      if (k != "title" && k != "output" && k != "conditions" && k != "sweep") numbers[k] = kv.second;
    }
  h.update("case " + canonical_yaml(numbers) + "\n");
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    if (!in) throw InputError(f, 0, "file", "a file that stays readable while the case is read", "cannot read it again");
    h.update("file " + core::sha256_hex(bytes.str()) + "\n");
  }
  return h.hex();
}

std::string condition_fingerprint(const std::string& case_fp, const ConditionInput& ci) {
  std::string t = "condition of " + case_fp + "\n";
  t += fmt::format("mach {} alpha {} beta {} p {} q {} r {}\n", number(ci.mach), number(ci.alpha_deg), number(ci.beta_deg),
                   number(ci.phat), number(ci.qhat), number(ci.rhat));
  for (const auto& [n, v] : ci.controls_deg) t += fmt::format("control {}:{} {}\n", n.size(), n, number(v));
  t += fmt::format("air q {} altitude {} density {} tas {}\n", number(ci.dynamic_pressure), number(ci.altitude),
                   number(ci.density), number(ci.tas));
  t += fmt::format("mass {} cg_x {}\n", number(ci.mass), number(ci.cg_x));
  if (ci.trim) {
    const auto& tr = *ci.trim;
    t += fmt::format("trim n {} gamma {} thrust {} pitch {}:{} roll {}:{} yaw {}:{} bank {} yawing {}\n", number(tr.load_factor),
                     number(tr.flight_path_deg), number(tr.thrust), tr.pitch_control.size(), tr.pitch_control,
                     tr.roll_control.size(), tr.roll_control, tr.yaw_control.size(), tr.yaw_control, number(tr.bank_deg),
                     number(tr.yawing_moment));
    if (tr.qhat) t += fmt::format("trim q {}\n", number(*tr.qhat));
  }
  return core::sha256_hex(t);
}

}  // namespace flexstab::config
