#include "flexstab/config/avl_reader.hpp"
#include "flexstab/config/list_directed.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "flexstab/core/error.hpp"
#include "flexstab/core/input_files.hpp"
#include "flexstab/core/text_check.hpp"

namespace flexstab::config {

namespace fs = std::filesystem;

namespace {

struct Line {
  int no = 0;        // 1-based line number in the file
  std::string text;  // comment stripped, trimmed, non-empty
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n\f\v");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n\f\v");
  return s.substr(b, e - b + 1);
}

/// Removes a trailing comment: '!' anywhere, '#' at the start or after white space;
/// neither inside double quotes (AFILE names may be quoted).
std::string strip_comment(const std::string& raw) {
  bool quoted = false;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const char ch = raw[i];
    if (ch == '"') {
      quoted = !quoted;
    } else if (!quoted) {
      if (ch == '!') return trim(raw.substr(0, i));
      if (ch == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(raw[i - 1]))))
        return trim(raw.substr(0, i));
    }
  }
  return trim(raw);
}

std::vector<Line> significant_lines(std::istream& in, const std::string& file) {
  std::vector<Line> out;
  std::string raw;
  int no = 0;
  while (std::getline(in, raw)) {
    ++no;
    if (no == 1 && raw.size() >= 3 && static_cast<unsigned char>(raw[0]) == 0xEF &&
        static_cast<unsigned char>(raw[1]) == 0xBB && static_cast<unsigned char>(raw[2]) == 0xBF)
      raw.erase(0, 3);
    core::refuse_binary(raw, file, no, "an AVL geometry file (text)");
    std::string t = strip_comment(raw);
    if (!t.empty()) out.push_back({no, std::move(t)});
  }
  return out;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const char* const kBodiesNotSupported =
    "slender bodies are not supported yet; --skip-bodies (skip_bodies: true in a case file) "
    "skips BODY blocks with a warning";

const char* const kKnownKeywords =
    "SURFACE, COMPONENT, INDEX, YDUPLICATE, SCALE, TRANSLATE, ANGLE, NOWAKE, NOALBE, "
    "NOLOAD, SECTION, NACA, AIRFOIL, AFILE, CONTROL, CLAF, CDCL, DESIGN, BODY, BFILE";

class Parser {
 public:
  Parser(std::vector<Line> lines, std::string file, fs::path base, AvlReadOptions opt)
      : lines_(std::move(lines)), file_(std::move(file)), base_(std::move(base)), opt_(opt) {}

  AvlGeometry run() {
    g_.file = file_;
    header();
    while (pos_ < lines_.size()) keyword(lines_[pos_++]);
    finish_surface();
    not_honoured_warning();
    return std::move(g_);
  }

 private:
  std::vector<Line> lines_;
  std::size_t pos_ = 0;
  std::string file_;
  fs::path base_;
  AvlReadOptions opt_;
  AvlGeometry g_;

  // The surface being read, with its transformations (applied when it ends).
  bool in_surface_ = false;
  AvlSurface surf_;
  Vec3 scale_{1, 1, 1}, translate_{0, 0, 0};
  double angle_ = 0.0;
  ProfilePolar surface_cdcl_;   // CDCL given before the surface's first SECTION
  std::set<std::string> seen_;  // surface-level keywords given so far

  // Inputs read but not honoured, for the one warning of the file.
  std::vector<std::string> skipped_bodies_;  // "'name' (line n)"
  std::vector<int> cdcl_without_cdmin_;      // CDCL lines whose CDmin is 0

  [[noreturn]] void fail(int line, const std::string& field, const std::string& expected,
                         const std::string& found) const {
    throw InputError(file_, line, field, expected, found);
  }

  void warn(int line, const std::string& what) {
    g_.warnings.push_back(file_ + ":" + std::to_string(line) + ": " + what);
  }

  /// One warning naming every input of the file that was read but is not honoured.
  void not_honoured_warning() {
    std::vector<std::string> items;
    auto join = [](const std::vector<std::string>& v) {
      std::string out;
      for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
      return out;
    };
    if (!skipped_bodies_.empty())
      items.push_back("BODY skipped: slender bodies are not supported yet (bodies " +
                      join(skipped_bodies_) + ")");
    if (!cdcl_without_cdmin_.empty()) {
      std::vector<std::string> l;
      for (int n : cdcl_without_cdmin_) l.push_back(std::to_string(n));
      items.push_back("CDCL with CD = 0 at the minimum-drag point gives no profile drag, as in "
                      "AVL (lines " + join(l) + ")");
    }
    if (items.empty()) return;
    std::string w = file_ + ": read but not honoured: ";
    for (std::size_t i = 0; i < items.size(); ++i) w += (i ? "; " : "") + items[i];
    g_.warnings.push_back(w);
  }

  int last_line_no() const { return lines_.empty() ? 0 : lines_.back().no; }

  /// The data line that must follow keyword line `kw` (or the previous header line).
  const Line& data_line(int after_line, const std::string& field, const std::string& expected) {
    if (pos_ >= lines_.size()) fail(after_line, field, expected, "end of file");
    return lines_[pos_++];
  }

  /// Parses the numbers of `line` named `names` (the first `nmin` required, the rest
  /// optional); `what` prefixes field names in messages.  Values past names.size()
  /// are ignored with a warning.
  std::vector<double> numbers(const Line& line, const std::string& what,
                              const std::vector<std::string>& names, std::size_t nmin,
                              std::size_t skip_tokens = 0) {
    auto tok = split_fields(line.text);
    tok.erase(tok.begin(), tok.begin() + static_cast<long>(std::min(skip_tokens, tok.size())));
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : " ") + n;
    if (tok.size() < nmin) {
      fail(line.no, what + " " + names[tok.size()],
           std::to_string(nmin) + " number" + (nmin > 1 ? "s" : "") + " '" + all + "'",
           std::to_string(tok.size()) + " value" + (tok.size() == 1 ? "" : "s") + " in " +
               quote(line.text));
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < tok.size() && i < names.size(); ++i) {
      double x = 0;
      if (!parse_number(tok[i], x)) fail(line.no, what + " " + names[i], "a number", quote(tok[i]));
      v.push_back(x);
    }
    if (tok.size() > names.size())
      warn(line.no, what + ": extra values after '" + all + "' ignored");
    return v;
  }

  int as_int(double v, const Line& line, const std::string& field) const {
    if (!(std::abs(v) < 1e9) || std::abs(v - std::round(v)) > 1e-9)
      fail(line.no, field, "an integer", num(v));
    return static_cast<int>(std::lround(v));
  }

  void check_spacing(double v, const Line& line, const std::string& field) const {
    if (v < -3.0 || v > 3.0) fail(line.no, field, "a spacing parameter in -3..3", num(v));
  }

  static std::string kw4(const Line& l) {
    const auto t = split_fields(l.text);
    std::string k = upper(t.empty() ? std::string() : t[0]);
    return k.substr(0, 4);
  }

  static std::string first_token(const Line& l) {
    const auto t = split_fields(l.text);
    return t.empty() ? std::string() : t[0];
  }

  static bool starts_with_number(const Line& l) {
    double x = 0;
    return parse_number(first_token(l), x);
  }

  /// Optional chord range "X1 X2" in `tok` (empty: none).  Returns true if given.
  bool chord_range(const std::vector<std::string>& tok, const Line& line, const std::string& what,
                   double& x1, double& x2) const {
    if (tok.empty()) return false;
    if (tok.size() != 2)
      fail(line.no, what + " X1 X2", "two numbers X1 X2 (or none)", quote(line.text));
    if (!parse_number(tok[0], x1)) fail(line.no, what + " X1", "a number", quote(tok[0]));
    if (!parse_number(tok[1], x2)) fail(line.no, what + " X2", "a number", quote(tok[1]));
    return true;
  }

  /// The chord range "X1 X2" on an airfoil keyword's own line (NACA, AIRFOIL, AFILE): the
  /// part of the airfoil the section uses, 0 1 when not given.
  std::pair<double, double> keyword_chord_range(const Line& kl, const std::string& what) const {
    double x1 = 0, x2 = 1;
    auto kt = split_fields(kl.text);
    kt.erase(kt.begin());
    chord_range(kt, kl, what, x1, x2);
    return {x1, x2};
  }

  // ---------------------------------------------------------------------------
  void header() {
    if (lines_.empty()) fail(0, "title", "an AVL geometry file (title line first)", "an empty file");
    g_.title = lines_[pos_++].text;
    const int title_line = lines_[0].no;

    const Line& m = data_line(title_line, "Mach", "the Mach line after the title");
    g_.mach = numbers(m, "header", {"Mach"}, 1)[0];
    g_.mach_line = m.no;
    if (g_.mach < 0) fail(m.no, "header Mach", "Mach >= 0", num(g_.mach));

    const Line& s = data_line(m.no, "iYsym", "the line 'iYsym iZsym Zsym'");
    const auto sv = numbers(s, "header", {"iYsym", "iZsym", "Zsym"}, 3);
    g_.iysym = as_int(sv[0], s, "header iYsym");
    g_.izsym = as_int(sv[1], s, "header iZsym");
    g_.zsym = sv[2];
    for (int* flag : {&g_.iysym, &g_.izsym}) {
      if (*flag > 1 || *flag < -1) {
        warn(s.no, std::string(flag == &g_.iysym ? "iYsym" : "iZsym") + " = " +
                       std::to_string(*flag) + " taken as its sign (AVL convention)");
        *flag = *flag > 0 ? 1 : -1;
      }
    }

    const Line& r = data_line(s.no, "Sref", "the line 'Sref Cref Bref'");
    const auto rv = numbers(r, "header", {"Sref", "Cref", "Bref"}, 3);
    const char* rn[3] = {"Sref", "Cref", "Bref"};
    for (int i = 0; i < 3; ++i)
      if (!(rv[i] > 0)) fail(r.no, std::string("header ") + rn[i], std::string(rn[i]) + " > 0", num(rv[i]));
    g_.sref = rv[0];
    g_.cref = rv[1];
    g_.bref = rv[2];

    const Line& x = data_line(r.no, "Xref", "the line 'Xref Yref Zref'");
    const auto xv = numbers(x, "header", {"Xref", "Yref", "Zref"}, 3);
    g_.xyzref = {xv[0], xv[1], xv[2]};

    // Optional CDp: a line starting with a number (a keyword line does not).
    if (pos_ < lines_.size() && starts_with_number(lines_[pos_])) {
      const Line& c = lines_[pos_++];
      g_.cdp = numbers(c, "header", {"CDp"}, 1)[0];
    }
  }

  // ---------------------------------------------------------------------------
  /// Every keyword AVL reads (its first four letters, as AVL matches them) and the member
  /// that reads it; anything else is an error naming the list (kKnownKeywords).
  void keyword(const Line& kl) {
    using Handler = void (Parser::*)(const Line&);
    static constexpr std::pair<const char*, Handler> kKeywords[] = {
        {"SURF", &Parser::surface},      {"BODY", &Parser::body},         {"BFIL", &Parser::body_part},
        {"BSEC", &Parser::body_part},    {"COMP", &Parser::component},    {"INDE", &Parser::component},
        {"YDUP", &Parser::yduplicate},   {"SCAL", &Parser::scale},        {"TRAN", &Parser::translate},
        {"ANGL", &Parser::angle},        {"NOWA", &Parser::surface_flag}, {"NOAL", &Parser::surface_flag},
        {"NOLO", &Parser::surface_flag}, {"SECT", &Parser::section},      {"NACA", &Parser::naca},
        {"AIRF", &Parser::airfoil},      {"AFIL", &Parser::afile},        {"CONT", &Parser::control},
        {"CLAF", &Parser::claf},         {"CDCL", &Parser::cdcl},         {"DESI", &Parser::design},
    };
    const std::string k = kw4(kl);
    for (const auto& [kw, read] : kKeywords)
      if (k == kw) return (this->*read)(kl);
    fail(kl.no, "keyword", std::string("one of ") + kKnownKeywords, quote(first_token(kl)));
  }

  /// BFILE / BSEC outside a BODY block (inside one, body() consumes them).
  void body_part(const Line& kl) {
    const std::string tok0 = first_token(kl);
    if (!opt_.skip_bodies)
      fail(kl.no, upper(tok0), std::string("no body input (") + kBodiesNotSupported + ")", quote(kl.text));
    fail(kl.no, upper(tok0), "to follow a BODY", "no BODY before it");
  }

  void component(const Line& kl) {
    need_surface(kl);
    const Line& d = data_line(kl.no, "COMPONENT Lcomp", "the line 'Lcomp'");
    const double v = numbers(d, "COMPONENT", {"Lcomp"}, 1)[0];
    // Honoured by the geometry builder (junction checks; geometry/strip_matching.hpp).
    surf_.component = as_int(v, d, "COMPONENT Lcomp");
    repeated(kl, "COMPONENT");
  }

  void yduplicate(const Line& kl) {
    need_surface(kl);
    const Line& d = data_line(kl.no, "YDUPLICATE Ydupl", "the line 'Ydupl'");
    surf_.ydup = numbers(d, "YDUPLICATE", {"Ydupl"}, 1)[0];
    surf_.yduplicate = true;
    if (g_.iysym != 0)
      warn(kl.no, "YDUPLICATE with iYsym = " + std::to_string(g_.iysym) +
                      ": the duplicate coincides with the symmetry image (AVL requires iYsym = 0)");
    repeated(kl, "YDUPLICATE");
  }

  void scale(const Line& kl) {
    need_surface(kl);
    const Line& d = data_line(kl.no, "SCALE Xscale", "the line 'Xscale Yscale Zscale'");
    const auto v = numbers(d, "SCALE", {"Xscale", "Yscale", "Zscale"}, 3);
    if (!(v[0] > 0)) fail(d.no, "SCALE Xscale", "Xscale > 0 (chords are scaled by it)", num(v[0]));
    scale_ = {v[0], v[1], v[2]};
    repeated(kl, "SCALE");
  }

  void translate(const Line& kl) {
    need_surface(kl);
    const Line& d = data_line(kl.no, "TRANSLATE dX", "the line 'dX dY dZ'");
    const auto v = numbers(d, "TRANSLATE", {"dX", "dY", "dZ"}, 3);
    translate_ = {v[0], v[1], v[2]};
    repeated(kl, "TRANSLATE");
  }

  void angle(const Line& kl) {
    need_surface(kl);
    const Line& d = data_line(kl.no, "ANGLE dAinc", "the line 'dAinc'");
    angle_ = numbers(d, "ANGLE", {"dAinc"}, 1)[0];
    repeated(kl, "ANGLE");
  }

  /// NOWAKE, NOALBE, NOLOAD: a flag of the surface.
  void surface_flag(const Line& kl) {
    need_surface(kl);
    const std::string k = kw4(kl);
    (k == "NOWA" ? surf_.nowake : k == "NOAL" ? surf_.noalbe : surf_.noload) = true;
  }

  void claf(const Line& kl) {
    AvlSection& s = need_section(kl, "CLAF");
    const Line& d = data_line(kl.no, "CLAF CLaf", "the line 'CLaf'");
    const double v = numbers(d, "CLAF", {"CLaf"}, 1)[0];
    // AVL (ainput.f, CLAF) replaces a value outside 0..2 with 1 and says so; flexstab
    // refuses it, so that a mistyped factor cannot change the model silently.
    if (!(v > 0.0 && v < 2.0)) fail(d.no, "CLAF CLaf", "0 < CLaf < 2 (AVL's range)", num(v));
    s.claf = v;
  }

  void design(const Line& kl) {
    AvlSection& s = need_section(kl, "DESIGN");
    const Line& d = data_line(kl.no, "DESIGN DName", "the line 'DName Wdes'");
    const auto t = split_fields(d.text);
    if (t.empty()) fail(d.no, "DESIGN DName", "a design variable name", quote(d.text));
    double x = 0;
    if (parse_number(t[0], x)) fail(d.no, "DESIGN DName", "a design variable name first", quote(t[0]));
    AvlDesign des;
    des.name = t[0];
    des.line = kl.no;
    if (t.size() >= 2) des.weight = numbers(d, "DESIGN", {"Wdes"}, 1, 1)[0];
    s.designs.push_back(std::move(des));
  }

  /// CDCL: a section's polar, or, before the surface's first SECTION, the default of its
  /// sections (AVL ainput.f: CLCDSRF, copied to each new section). The three points are
  /// sorted by CL as AVL sorts them.
  void cdcl(const Line& kl) {
    need_surface(kl);
    const Line& d = data_line(kl.no, "CDCL CL1", "the line 'CL1 CD1 CL2 CD2 CL3 CD3'");
    const auto v = numbers(d, "CDCL", {"CL1", "CD1", "CL2", "CD2", "CL3", "CD3"}, 6);
    std::array<std::pair<double, double>, 3> pt{{{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}}};
    std::sort(pt.begin(), pt.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    // cdcl.f gives no drag at all for a polar whose CL values are not distinct.
    if (!(pt[0].first < pt[1].first && pt[1].first < pt[2].first))
      fail(d.no, "CDCL CL1", "three different CL values (CL1, CL2, CL3)", quote(d.text));
    ProfilePolar p;
    p.v = {pt[0].first, pt[0].second, pt[1].first, pt[1].second, pt[2].first, pt[2].second};
    if (p.empty()) cdcl_without_cdmin_.push_back(kl.no);
    if (surf_.sections.empty())
      surface_cdcl_ = p;
    else
      surf_.sections.back().cdcl = p;
  }

  void need_surface(const Line& kl) const {
    if (!in_surface_) fail(kl.no, upper(first_token(kl)), "to follow a SURFACE", "no SURFACE before it");
  }

  AvlSection& need_section(const Line& kl, const std::string& what) {
    need_surface(kl);
    if (surf_.sections.empty())
      fail(kl.no, what, "to follow a SECTION of the surface", "no SECTION before it");
    return surf_.sections.back();
  }

  void repeated(const Line& kl, const std::string& what) {
    if (!seen_.insert(what).second)
      warn(kl.no, what + " given again for surface " + quote(surf_.name) + ": the last one is used");
  }

  // ---------------------------------------------------------------------------
  void surface(const Line& kl) {
    finish_surface();
    in_surface_ = true;
    surf_ = AvlSurface{};
    scale_ = {1, 1, 1};
    translate_ = {0, 0, 0};
    angle_ = 0.0;
    surface_cdcl_ = ProfilePolar{};
    seen_.clear();
    surf_.line = kl.no;
    surf_.name = data_line(kl.no, "SURFACE name", "the surface name line").text;
    const Line& d = data_line(kl.no, "SURFACE Nchord", "the line 'Nchord Cspace [Nspan Sspace]'");
    const auto v = numbers(d, "SURFACE", {"Nchord", "Cspace", "Nspan", "Sspace"}, 2);
    if (v.size() == 3)
      fail(d.no, "SURFACE Sspace", "Nspan and Sspace together (or neither)", quote(d.text));
    surf_.nchord = as_int(v[0], d, "SURFACE Nchord");
    if (surf_.nchord < 1) fail(d.no, "SURFACE Nchord", "Nchord >= 1", num(v[0]));
    surf_.cspace = v[1];
    check_spacing(surf_.cspace, d, "SURFACE Cspace");
    if (v.size() == 4) {
      surf_.nspan = as_int(v[2], d, "SURFACE Nspan");
      if (surf_.nspan < 0) fail(d.no, "SURFACE Nspan", "Nspan >= 0", num(v[2]));
      surf_.sspace = v[3];
      check_spacing(surf_.sspace, d, "SURFACE Sspace");
    }
  }

  void section(const Line& kl) {
    need_surface(kl);
    AvlSection s;
    s.line = kl.no;
    const Line& d =
        data_line(kl.no, "SECTION Xle", "the line 'Xle Yle Zle Chord Ainc [Nspan Sspace]'");
    const auto v =
        numbers(d, "SECTION", {"Xle", "Yle", "Zle", "Chord", "Ainc", "Nspan", "Sspace"}, 5);
    if (v.size() == 6)
      fail(d.no, "SECTION Sspace", "Nspan and Sspace together (or neither)", quote(d.text));
    s.xle = {v[0], v[1], v[2]};
    s.chord = v[3];
    // A zero chord is a pointed tip (or apex); AVL accepts it.
    if (!(s.chord >= 0)) fail(d.no, "SECTION Chord", "Chord >= 0", num(s.chord));
    s.cdcl = surface_cdcl_;
    s.ainc_deg = v[4];
    if (v.size() == 7) {
      s.nspan = as_int(v[5], d, "SECTION Nspan");
      if (s.nspan < 0) fail(d.no, "SECTION Nspan", "Nspan >= 0", num(v[5]));
      s.sspace = v[6];
      check_spacing(s.sspace, d, "SECTION Sspace");
    }
    surf_.sections.push_back(std::move(s));
  }

  void naca(const Line& kl) {
    AvlSection& s = need_section(kl, "NACA");
    auto [x1, x2] = keyword_chord_range(kl, "NACA");
    const Line& d = data_line(kl.no, "NACA designation", "the line with the 4 NACA digits");
    auto dt = split_fields(d.text);
    if (dt.empty()) fail(d.no, "NACA designation", "4 digits (e.g. 2412)", quote(d.text));
    const std::string digits = dt[0];
    const bool ok = !digits.empty() && digits.size() <= 4 &&
                    std::all_of(digits.begin(), digits.end(),
                                [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (!ok) fail(d.no, "NACA designation", "4 digits (e.g. 2412)", quote(digits));
    dt.erase(dt.begin());
    chord_range(dt, d, "NACA", x1, x2);
    try {
      s.camber = naca4_camber(std::stoi(digits), x1, x2);
    } catch (const std::invalid_argument& e) {
      fail(d.no, "NACA", "a NACA 4-digit mean line", e.what());
    }
  }

  void airfoil(const Line& kl) {
    AvlSection& s = need_section(kl, "AIRFOIL");
    auto [x1, x2] = keyword_chord_range(kl, "AIRFOIL");
    AirfoilCoordinates c;
    // Coordinate lines run until a line that does not start with a number.
    while (pos_ < lines_.size() && starts_with_number(lines_[pos_])) {
      const Line& p = lines_[pos_++];
      const auto t = split_fields(p.text);
      double x = 0, y = 0;
      if (t.size() != 2 || !parse_number(t[0], x) || !parse_number(t[1], y))
        fail(p.no, "AIRFOIL x/c y/c", "two numbers 'x/c y/c'", quote(p.text));
      c.xy.push_back({x, y});
    }
    try {
      s.camber = mean_line_from_coordinates(c, x1, x2, "AIRFOIL (inline)");
    } catch (const std::invalid_argument& e) {
      fail(kl.no, "AIRFOIL coordinates", "an airfoil (two surfaces of x/c y/c points)", e.what());
    }
  }

  void afile(const Line& kl) {
    AvlSection& s = need_section(kl, "AFILE");
    auto [x1, x2] = keyword_chord_range(kl, "AFILE");
    const Line& d = data_line(kl.no, "AFILE filename", "the airfoil file name line");
    std::string name, rest;
    if (d.text[0] == '"') {
      const auto q = d.text.find('"', 1);
      if (q == std::string::npos || q == 1)
        fail(d.no, "AFILE filename", "a file name, in matching double quotes if quoted",
             quote(d.text));
      name = d.text.substr(1, q - 1);
      rest = d.text.substr(q + 1);
    } else {
      const auto sp = d.text.find_first_of(" \t");
      name = d.text.substr(0, sp);
      rest = sp == std::string::npos ? std::string() : d.text.substr(sp);
    }
    chord_range(split_fields(rest), d, "AFILE", x1, x2);
    fs::path p(name);
    if (p.is_relative()) p = base_ / p;
    const std::string path = p.lexically_normal().string();
    std::error_code ec;
    std::ifstream in;
    // A regular file only: a device (/dev/zero) or a FIFO would be read for ever.
    if (fs::is_regular_file(p, ec)) in.open(p);
    if (!in.is_open() || !in)
      fail(d.no, "AFILE filename", "a readable airfoil coordinate file", quote(path) + " (not found)");
    core::note_input_file(path);
    const AirfoilCoordinates c = read_airfoil_coordinates(in, path);
    try {
      s.camber = mean_line_from_coordinates(c, x1, x2, path);
    } catch (const std::invalid_argument& e) {
      fail(d.no, "AFILE " + quote(path), "an airfoil (two surfaces of x/c y/c points)", e.what());
    }
  }

  void control(const Line& kl) {
    AvlSection& s = need_section(kl, "CONTROL");
    const Line& d = data_line(kl.no, "CONTROL name",
                              "the line 'name gain Xhinge XYZhvec SgnDup'");
    AvlControl c;
    c.line = kl.no;
    const auto ct = split_fields(d.text);
    if (ct.empty()) fail(d.no, "CONTROL name", "a control variable name", quote(d.text));
    c.name = ct[0];
    double x = 0;
    if (parse_number(c.name, x))
      fail(d.no, "CONTROL name", "a control variable name first", quote(c.name));
    const auto v = numbers(d, "CONTROL", {"gain", "Xhinge", "Xhvec", "Yhvec", "Zhvec", "SgnDup"},
                           6, 1);
    c.gain = v[0];
    c.xhinge = v[1];
    if (std::abs(c.xhinge) > 1.0) fail(d.no, "CONTROL Xhinge", "-1 <= Xhinge <= 1", num(v[1]));
    c.hinge_vector = {v[2], v[3], v[4]};
    c.sgn_dup = v[5];
    s.controls.push_back(std::move(c));
  }

  // ---------------------------------------------------------------------------
  void body(const Line& kl) {
    if (!opt_.skip_bodies)
      fail(kl.no, "BODY", std::string("lifting surfaces only (") + kBodiesNotSupported + ")",
           quote(kl.text));
    finish_surface();
    const std::string name = data_line(kl.no, "BODY name", "the body name line").text;
    const Line& d = data_line(kl.no, "BODY Nbody", "the line 'Nbody Bspace'");
    numbers(d, "BODY", {"Nbody", "Bspace"}, 2);
    while (pos_ < lines_.size()) {
      const Line& l = lines_[pos_];
      const std::string k = kw4(l);
      if (k == "SURF" || k == "BODY") break;
      if (k == "YDUP" || k == "SCAL" || k == "TRAN" || k == "ANGL" || k == "BFIL" || k == "BSEC") {
        ++pos_;
        data_line(l.no, upper(first_token(l)), "its data line");
        continue;
      }
      fail(l.no, "keyword",
           "one of YDUPLICATE, SCALE, TRANSLATE, ANGLE, BFILE, BSECTION (in a BODY), or the "
           "next SURFACE or BODY",
           quote(first_token(l)));
    }
    skipped_bodies_.push_back(quote(name) + " (line " + std::to_string(kl.no) + ")");
  }

  // ---------------------------------------------------------------------------
  void finish_surface() {
    if (!in_surface_) return;
    in_surface_ = false;
    if (surf_.sections.size() < 2)
      fail(surf_.line, "SURFACE " + quote(surf_.name), "at least 2 SECTIONs",
           std::to_string(surf_.sections.size()));
    for (std::size_t i = 0; i + 1 < surf_.sections.size(); ++i) {
      const AvlSection& b = surf_.sections[i + 1];
      if (surf_.sections[i].chord == 0.0 && b.chord == 0.0)
        fail(b.line, "SECTION Chord",
             "Chord > 0 here or on the previous SECTION (two zero chords enclose no area)", "0");
    }
    if (surf_.nspan == 0) {
      for (std::size_t i = 0; i + 1 < surf_.sections.size(); ++i) {
        const AvlSection& s = surf_.sections[i];
        if (s.nspan < 1)
          fail(s.line, "SECTION Nspan",
               "Nspan >= 1 on the SECTION line (the SURFACE line gives no Nspan)",
               s.nspan == 0 ? "none" : std::to_string(s.nspan));
      }
    }
    for (AvlSection& s : surf_.sections) {
      for (int j = 0; j < 3; ++j) s.xle[j] = s.xle[j] * scale_[j] + translate_[j];
      s.chord *= scale_[0];
      s.ainc_deg += angle_;
    }
    g_.surfaces.push_back(std::move(surf_));
    surf_ = AvlSurface{};
  }
};

}  // namespace

AvlGeometry parse_avl(std::istream& in, const std::string& file_name,
                      const AvlReadOptions& options) {
  fs::path base = fs::path(file_name).parent_path();
  Parser p(significant_lines(in, file_name), file_name, base, options);
  return p.run();
}

AvlGeometry read_avl(const std::string& path, const AvlReadOptions& options) {
  std::error_code ec;
  std::ifstream in;
  if (fs::is_regular_file(path, ec)) in.open(path);  // not a directory, device or FIFO
  if (!in.is_open() || !in) throw InputError(path, 0, "file", "a readable AVL geometry file", "cannot open it");
  core::note_input_file(path);
  return parse_avl(in, path, options);
}

}  // namespace flexstab::config
