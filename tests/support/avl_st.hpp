// A small reader of AVL's stability-derivative file (OPER command ST, SUBROUTINE DERMATS of
// aoutput.f; also the body-axis file of command SB, DERMATB) and of flexstab's `aero --format
// avl`, which prints the same layout: every "NAME = value" on a line, split into the
// total-forces part and the part after "Stability-axis derivatives..." (SB: "Geometry-axis
// derivatives..."). Lines starting with '#' in the first column are
// flexstab's header (AVL's own "     # Surfaces" lines are indented) and are skipped. The
// spiral-stability line "Clb Cnr / Clr Cnb  = v" is read as the key "Clb Cnr / Clr Cnb".
#pragma once
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace flexstab::support {

struct AvlStFile {
  std::map<std::string, double> totals;       ///< before "Stability-axis derivatives..."
  std::map<std::string, double> derivatives;  ///< after it: CLa ... Cnd3, CDffd1, ed1, Xnp, spiral
};

inline AvlStFile read_avl_st(const std::string& text) {
  AvlStFile f;
  std::istringstream in(text);
  std::string line;
  bool after = false;
  static const std::regex pair(R"(([A-Za-z][A-Za-z0-9'/]*)\s*=\s*([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?))");
  static const std::string spiral = "Clb Cnr / Clr Cnb";
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    // ST's heading, or SB's (DERMATB: body-axis derivatives, headed "Geometry-axis").
    if (line.find("Stability-axis derivatives") != std::string::npos ||
        line.find("Geometry-axis derivatives") != std::string::npos)
      after = true;
    auto& into = after ? f.derivatives : f.totals;
    if (const auto at = line.find(spiral); at != std::string::npos) {
      into[spiral] = std::stod(line.substr(line.find('=', at) + 1));
      continue;
    }
    for (std::sregex_iterator it(line.begin(), line.end(), pair), end; it != end; ++it)
      into.emplace((*it)[1].str(), std::stod((*it)[2].str()));
  }
  return f;
}

#ifdef FLEXSTAB_SOURCE_DIR
/// A file of the recorded AVL runs, tests/data/avl_reference/ (README there).
inline std::string avl_reference(const std::string& name) {
  return std::string(FLEXSTAB_SOURCE_DIR) + "/tests/data/avl_reference/" + name;
}

/// One recorded ST or SB file; a missing file is an error, never an empty table.
inline AvlStFile read_avl_reference_st(const std::string& name) {
  std::ifstream in(avl_reference(name));
  if (!in) throw std::runtime_error("missing AVL reference file " + avl_reference(name));
  std::stringstream text;
  text << in.rdbuf();
  return read_avl_st(text.str());
}
#endif

}  // namespace flexstab::support
