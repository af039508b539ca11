#include "flexstab/structure/nastran_bulk.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <functional>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

#include "flexstab/core/error.hpp"
#include "flexstab/core/input_files.hpp"
#include "flexstab/core/text_check.hpp"
#include "flexstab/structure/fortran_number.hpp"

namespace flexstab::structure {
namespace {

using detail::parse_integer;
using detail::parse_real;
using detail::trim;
using detail::upper;

std::string num(double v) { return detail::number_text(v, 8); }

// ---------------------------------------------------------------------------------------
// Cards: name and data fields (index 0 = NASTRAN field 2 of the first line; each small- or
// free-field line contributes 8 fields, each large-field line 4), with their line numbers.
struct RawCard {
  std::string name;
  std::vector<std::string> fields;
  std::vector<int> lines;
  int line = 0;
};

std::string expand_tabs(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\t') {
      do out.push_back(' ');
      while (out.size() % 8 != 0);
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::vector<RawCard> split_cards(const std::string& text, const std::string& src) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      core::refuse_binary(l, src, static_cast<int>(lines.size()) + 1, "a NASTRAN bulk-data file (text)");
      lines.push_back(l);
    }
  }
  auto is_begin_bulk = [](const std::string& l) {
    std::string u = upper(trim(l));
    for (char& c : u)
      if (c == ',') c = ' ';
    std::istringstream s(u);
    std::string a, b;
    s >> a >> b;
    return a == "BEGIN" && (b == "BULK" || b.rfind("BULK", 0) == 0);
  };
  std::size_t start = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (is_begin_bulk(lines[i])) {
      start = i + 1;
      break;
    }
  std::vector<RawCard> cards;
  for (std::size_t i = start; i < lines.size(); ++i) {
    const int ln = static_cast<int>(i) + 1;
    std::string l = lines[i];
    if (const auto d = l.find('$'); d != std::string::npos) l.resize(d);  // comment
    if (trim(l).empty()) continue;
    const bool free = l.find(',') != std::string::npos;
    std::vector<std::string> toks;  // [0] = name or continuation field, then data
    bool large = false;
    if (free) {
      std::stringstream ss(l);
      for (std::string t; std::getline(ss, t, ',');) toks.push_back(trim(t));
      if (l.back() == ',') toks.push_back("");
      large = !toks[0].empty() && (toks[0].back() == '*' || toks[0][0] == '*');
      const std::size_t per = large ? 4 : 8;
      // toks: field 1, `per` data fields, then the continuation field.
      if (toks.size() > per + 2)
        throw InputError(src, ln, "free-field line", "at most " + std::to_string(per) + " data fields and a continuation field",
                         std::to_string(toks.size() - 1) + " fields");
      toks.resize(per + 1);
    } else {
      l = expand_tabs(l);
      if (l.size() < 80) l.resize(80, ' ');
      const std::string f1 = l.substr(0, 8);
      large = trim(f1).size() > 0 && (trim(f1).back() == '*' || f1[0] == '*');
      toks.push_back(trim(f1));
      if (large)
        for (int k = 0; k < 4; ++k) toks.push_back(trim(l.substr(8 + 16 * k, 16)));
      else
        for (int k = 0; k < 8; ++k) toks.push_back(trim(l.substr(8 + 8 * k, 8)));
    }
    const std::string head = toks[0];
    const bool continuation = head.empty() || head[0] == '+' || head[0] == '*';
    if (!continuation) {
      std::string name = upper(head);
      if (!name.empty() && name.back() == '*') name.pop_back();
      if (name == "ENDDATA") break;
      if (name == "INCLUDE")
        throw InputError(src, ln, "INCLUDE", "one bulk-data file (INCLUDE is not read: concatenate the files)", "INCLUDE");
      if (name == "BEGIN") continue;  // a second BEGIN BULK / BEGIN SUPER: nothing to read
      cards.push_back({name, {}, {}, ln});
    } else if (cards.empty()) {
      throw InputError(src, ln, "continuation line", "a parent card before it", "'" + trim(lines[i]) + "'");
    }
    RawCard& c = cards.back();
    for (std::size_t k = 1; k < toks.size(); ++k) {
      c.fields.push_back(upper(toks[k]));
      c.lines.push_back(ln);
    }
  }
  return cards;
}

// Field access with messages naming file, line, card, id and field.
class Card {
 public:
  Card(const RawCard& r, const std::string& src) : r_(r), src_(src) {}
  const std::string& name() const { return r_.name; }
  int line() const { return r_.line; }
  int size() const { return static_cast<int>(r_.fields.size()); }
  bool blank(int k) const { return k >= size() || r_.fields[k].empty(); }
  std::string text(int k) const { return blank(k) ? "" : r_.fields[k]; }
  int line_of(int k) const { return k < size() ? r_.lines[k] : r_.lines.empty() ? r_.line : r_.lines.back(); }
  std::string where(const std::string& field) const {
    const std::string id = blank(0) ? "" : " " + r_.fields[0];
    return r_.name + id + " " + field;
  }
  [[noreturn]] void fail(int k, const std::string& field, const std::string& expected, const std::string& found) const {
    throw InputError(src_, line_of(k), where(field), expected, found);
  }
  [[noreturn]] void fail_card(const std::string& field, const std::string& expected, const std::string& found) const {
    throw InputError(src_, r_.line, where(field), expected, found);
  }
  int integer(int k, const std::string& field, std::optional<int> dflt = std::nullopt) const {
    if (blank(k)) {
      if (dflt) return *dflt;
      fail(k, field, "an integer", "blank");
    }
    const auto v = parse_integer(r_.fields[k]);
    if (!v || std::abs(*v) > 2147483647LL) fail(k, field, "an integer", "'" + r_.fields[k] + "'");
    return static_cast<int>(*v);
  }
  double real(int k, const std::string& field, std::optional<double> dflt = std::nullopt) const {
    if (blank(k)) {
      if (dflt) return *dflt;
      fail(k, field, "a real number", "blank");
    }
    const auto v = parse_real(r_.fields[k]);
    if (!v) fail(k, field, "a real number", "'" + r_.fields[k] + "'");
    return *v;
  }
  /// Refuses a non-blank, non-zero field that the reader does not model.
  void zero_or_blank(int k, const std::string& field, const std::string& why) const {
    if (blank(k)) return;
    const auto v = parse_real(r_.fields[k]);
    if (v && *v == 0.0) return;
    fail(k, field, "blank or 0 (" + why + ")", "'" + r_.fields[k] + "'");
  }

 private:
  const RawCard& r_;
  const std::string& src_;
};

// NASTRAN component digits: a non-empty subset of 1..6, each once.
std::string components(const Card& c, int k, const std::string& field) {
  const std::string t = c.text(k);
  if (t.empty()) c.fail(k, field, "component digits 1..6", "blank");
  std::set<char> seen;
  for (char ch : t)
    if (ch < '1' || ch > '6' || !seen.insert(ch).second) c.fail(k, field, "distinct component digits 1..6", "'" + t + "'");
  return t;
}

// ---------------------------------------------------------------------------------------
struct Frame {
  Vec3 origin = Vec3::Zero();
  Mat3 R = Mat3::Identity();  // rows: local axes in basic (local = R (x - origin))
};
struct CoordCard {
  int rid = 0;
  Vec3 a, b, c;
  int line = 0;
};
struct GridCard {
  int cp = 0;
  Vec3 x;
  int line = 0;
};
struct Mat1 {
  double E = 0, G = 0, nu = 0, rho = 0;
  int line = 0;
};
struct Section {
  int mid = 0;
  double A = 0, I1 = 0, I2 = 0, J = 0, nsm = 0, nsi = 0;
  bool beam = false;  // PBEAM (else PBAR)
  int line = 0;
};
struct Element {
  int eid = 0, pid = 0, ga = 0, gb = 0;
  bool beam = false;
  std::optional<int> g0;
  Vec3 v = Vec3::Zero();
  bool default_pid = false, default_orientation = false;  // blank: BAROR/BEAMOR's (QRG)
  int line = 0;
};
// BAROR / BEAMOR: the defaults of blank CBAR / CBEAM fields (QRG).
struct Orientation {
  std::optional<int> pid, g0;
  std::optional<Vec3> v;
  int line = 0;
};
struct Conm2 {
  int eid = 0, g = 0, cid = 0;
  double m = 0;
  Vec3 x = Vec3::Zero();
  Mat3 I = Mat3::Zero();
  int line = 0;
};
struct Rigid {
  int eid = 0, independent = 0;
  std::vector<int> dependent;
  std::string card;
  int line = 0;
};

struct Deck {
  std::string src;
  std::map<int, CoordCard> coords;
  std::map<int, std::string> other_coords;  // id -> card name (not supported)
  std::map<int, GridCard> grids;
  std::map<int, Mat1> mats;
  std::map<int, std::string> other_mats;
  std::map<int, Section> sections;
  std::map<int, std::string> other_props;
  std::vector<Element> elements;
  std::optional<Orientation> baror, beamor;
  std::vector<Conm2> masses;
  std::vector<Rigid> rigids;
  std::vector<BulkConstraint> spcs, suports;
  std::set<std::size_t> spc_thru;  // indices of spcs generated by THRU
  std::map<std::string, int> unsupported;
  std::vector<std::string> order;  // first appearance of unsupported names
  double wtmass = 1.0;
  bool pbeam_shear = false, pbar_shear = false, pbeam_warping = false;
  std::set<int> element_ids, mass_ids;
  BulkAero aero;
};

void note_unsupported(Deck& d, const std::string& what) {
  if (d.unsupported[what]++ == 0) d.order.push_back(what);
}

template <class Map>
void unique_id(const Card& c, const Map& m, int id, const std::string& what) {
  if (m.count(id)) c.fail(0, "ID", "a unique " + what + " id", std::to_string(id) + " defined twice");
}

// Field 1 (EID) of an element card: an id no other element of its family has. Masses
// (CONM2) have their own ids: NX Nastran runs decks whose CONM2 and RBAR share ids (the
// HA200AD/aerobeam FSW example: CONM2 111 on the grid of RBAR 111), so only bars, beams
// and rigid elements share one id space.
int element_id(Deck& d, const Card& c, bool mass = false) {
  const int eid = c.integer(0, "EID");
  if (!(mass ? d.mass_ids : d.element_ids).insert(eid).second)
    c.fail(0, "EID", mass ? "a unique mass element id" : "a unique element id", std::to_string(eid) + " twice");
  return eid;
}

// The data fields of each fixed-length card read (QRG, MSC Nastran 2021: GRID 8; CORD2R 11;
// MAT1 12; PBAR 19; CBAR 16; CBEAM 18; CONM2 14; RBAR 9). A value past them came from a line
// the reader joined to the card: in free field, a line whose first field is empty continues
// the card before it, so a card name left out (",101,,0.,0.,0.") would otherwise vanish into
// the previous card and be missed only where it is used, far below (issue 11).
int data_fields(const std::string& card) {
  static const std::map<std::string, int> n = {{"GRID", 8},   {"CORD2R", 11}, {"MAT1", 12},   {"PBAR", 19},
                                               {"CBAR", 16},   {"CBEAM", 18},  {"CONM2", 14},  {"RBAR", 9},
                                               {"CAERO1", 16}, {"PAERO1", 7},  {"AEROS", 7},   {"SPLINE1", 10},
                                               {"AESURF", 16}, {"BAROR", 8},   {"BEAMOR", 8},  {"AESTAT", 2},   {"SPLINE2", 12}};
  const auto it = n.find(card);
  return it == n.end() ? -1 : it->second;
}

void refuse_extra_fields(const Card& c) {
  const int n = data_fields(c.name());
  if (n < 0) return;
  for (int k = n; k < c.size(); ++k)
    if (!c.blank(k))
      c.fail(k, "data value " + std::to_string(k + 1),
             "nothing past the card's " + std::to_string(n) +
                 " data fields (a line whose first field is empty continues the card before it: is a card name missing?)",
             "'" + c.text(k) + "'");
}

// A THRU range expands id by id: more than a million ids in one range is no deck's (and an
// end near INT_MAX would overflow the loop), so it is refused before anything is allocated.
constexpr long long kMaxThruIds = 1000000;
void check_thru(const Card& c, int k, const std::string& field, long long from, long long to) {
  if (to - from > kMaxThruIds)
    c.fail(k, field, "a THRU range of at most " + std::to_string(kMaxThruIds) + " ids",
           std::to_string(from) + " THRU " + std::to_string(to));
}

// The ids of a SET1 or AELIST after its SID (fields 1 ...): integers, "A THRU B" ranges
// expanded (QRG SET1, AELIST); `letter` names the fields (G1, E2 ...) in messages.
std::vector<int> id_list(const Card& c, const std::string& letter, const std::string& what) {
  std::vector<int> ids;
  for (int k = 1; k < c.size(); ++k) {
    if (c.blank(k)) continue;
    if (c.text(k) == "THRU") {
      if (ids.empty() || k + 1 >= c.size()) c.fail(k, "THRU", letter + "i THRU " + letter + "j", "a dangling THRU");
      const int to = c.integer(k + 1, letter + " (after THRU)");
      if (to < ids.back()) c.fail(k + 1, letter + " (after THRU)", ">= " + std::to_string(ids.back()), std::to_string(to));
      check_thru(c, k + 1, letter + " (after THRU)", ids.back(), to);
      for (int x = ids.back() + 1; x <= to; ++x) ids.push_back(x);
      ++k;
      continue;
    }
    ids.push_back(c.integer(k, letter + std::to_string(ids.size() + 1)));
  }
  if (ids.empty()) c.fail(1, letter + "1", "at least one " + what, "none");
  return ids;
}

void read_card(Deck& d, const Card& c) {
  const std::string& n = c.name();
  if (n == "GRID") {
    const int id = c.integer(0, "ID");
    if (id <= 0) c.fail(0, "ID", "> 0", std::to_string(id));
    unique_id(c, d.grids, id, "GRID");
    const int cd = c.integer(5, "CD", 0);
    if (cd != 0) c.fail(5, "CD", "0 or blank (displacements in basic axes; other CD frames are not read)", std::to_string(cd));
    if (!c.blank(7)) c.fail(7, "SEG", "blank (superelements are not read)", c.text(7));
    GridCard g{c.integer(1, "CP", 0), Vec3(c.real(2, "X1", 0.0), c.real(3, "X2", 0.0), c.real(4, "X3", 0.0)), c.line()};
    d.grids[id] = g;
    if (!c.blank(6)) d.spcs.push_back({0, id, components(c, 6, "PS"), c.line()});
  } else if (n == "CORD2R") {
    const int id = c.integer(0, "CID");
    if (id <= 0) c.fail(0, "CID", "> 0", std::to_string(id));
    if (d.coords.count(id) || d.other_coords.count(id)) c.fail(0, "CID", "a unique coordinate system id", std::to_string(id) + " twice");
    d.coords[id] = {c.integer(1, "RID", 0), Vec3(c.real(2, "A1"), c.real(3, "A2"), c.real(4, "A3")),
                    Vec3(c.real(5, "B1"), c.real(6, "B2"), c.real(7, "B3")), Vec3(c.real(8, "C1"), c.real(9, "C2"), c.real(10, "C3")),
                    c.line()};
  } else if (n == "CORD1R" || n == "CORD2C" || n == "CORD2S" || n == "CORD1C" || n == "CORD1S" || n == "CORD3G") {
    if (!c.blank(0)) d.other_coords[c.integer(0, "CID")] = n;
    note_unsupported(d, n);
  } else if (n == "MAT1") {
    const int id = c.integer(0, "MID");
    unique_id(c, d.mats, id, "material");
    const bool hasE = !c.blank(1), hasG = !c.blank(2), hasNu = !c.blank(3);
    double E = c.real(1, "E", 0.0), G = c.real(2, "G", 0.0), nu = c.real(3, "NU", 0.0);
    if (!hasE && !hasG) c.fail(1, "E, G", "at least one of E and G (QRG MAT1)", "both blank");
    // QRG MAT1 remarks: a blank one of E, G, NU follows from E = 2 (1 + NU) G; if two of
    // them are blank, those two are 0.
    if (hasE && hasG && !hasNu) nu = E / (2.0 * G) - 1.0;
    else if (hasE && hasNu && !hasG) G = E / (2.0 * (1.0 + nu));
    else if (hasG && hasNu && !hasE) E = 2.0 * (1.0 + nu) * G;
    // An isotropic material is stable only for -1 < nu <= 0.5 (positive definite elasticity;
    // 0.5 incompressible). Given, or implied by E and G.
    if (!(nu > -1.0 && nu <= 0.5)) {
      if (hasNu) c.fail(3, "NU", "Poisson's ratio in (-1, 0.5]", detail::number_text(nu, 6));
      c.fail(1, "E, G", "E / (2 G) - 1 (Poisson's ratio) in (-1, 0.5]",
             "E " + detail::number_text(E, 6) + " and G " + detail::number_text(G, 6) + ": nu = " + detail::number_text(nu, 6));
    }
    d.mats[id] = {E, G, nu, c.real(4, "RHO", 0.0), c.line()};
  } else if (n == "MAT2" || n == "MAT8" || n == "MAT9" || n == "MAT3") {
    if (!c.blank(0)) d.other_mats[c.integer(0, "MID")] = n;
    note_unsupported(d, n);
  } else if (n == "PBAR") {
    const int id = c.integer(0, "PID");
    unique_id(c, d.sections, id, "property");
    Section s{c.integer(1, "MID"), c.real(2, "A", 0.0), c.real(3, "I1", 0.0), c.real(4, "I2", 0.0), c.real(5, "J", 0.0),
              c.real(6, "NSM", 0.0), 0.0, false, c.line()};
    // Fields 8..15 are stress-recovery points (no effect on K or M).
    // K1, K2 blank (or 0): no shear flexibility (QRG PBAR); a value asks for some.
    if (c.real(16, "K1", 0.0) != 0.0 || c.real(17, "K2", 0.0) != 0.0) d.pbar_shear = true;
    c.zero_or_blank(18, "I12", "principal section axes along the element y and z are required");
    d.sections[id] = s;
  } else if (n == "PBEAM") {
    const int id = c.integer(0, "PID");
    unique_id(c, d.sections, id, "property");
    Section s{c.integer(1, "MID"), c.real(2, "A(A)", 0.0), c.real(3, "I1(A)", 0.0), c.real(4, "I2(A)", 0.0), c.real(6, "J(A)", 0.0),
              c.real(7, "NSM(A)", 0.0), 0.0, true, c.line()};
    c.zero_or_blank(5, "I12(A)", "principal section axes along the element y and z are required");
    // QRG PBEAM: 16-field blocks after the first (line 1 + stress points at end A): a
    // station block (SO = YES/YESA/NO, X/XB, A, I1, I2, I12, J, NSM + stress points), then
    // at most one block K1 K2 S1 S2 NSI(A) NSI(B) CW(A) CW(B), M1(A) M2(A) M1(B) M2(B)
    // N1(A) N2(A) N1(B) N2(B). Only a constant section is read.
    int k = 16;
    const double endA[6] = {s.A, s.I1, s.I2, 0.0, s.J, s.nsm};
    const char* names[6] = {"A", "I1", "I2", "I12", "J", "NSM"};
    while (k < c.size() && (c.text(k) == "YES" || c.text(k) == "YESA" || c.text(k) == "NO")) {
      for (int q = 0; q < 6; ++q) {
        if (c.blank(k + 2 + q)) continue;  // blank: the end-A value
        const double v = c.real(k + 2 + q, std::string(names[q]) + " (station)");
        if (std::abs(v - endA[q]) > 1e-12 * std::max(1.0, std::abs(endA[q])))
          c.fail(k + 2 + q, std::string(names[q]) + " (station)",
                 "the end-A value " + num(endA[q]) + " (only constant-section PBEAM is read)", num(v));
      }
      k += 16;
    }
    for (int q = 0; q < 8 && k < c.size(); ++q) {
      // Odd layouts (a station line at a position other than a block start) land here.
      const std::string t = c.text(k + q);
      if (t == "YES" || t == "YESA" || t == "NO")
        c.fail(k + q, "SO", "a station line at the start of a 16-field block (after a stress-point line)", t);
    }
    // QRG PBEAM: K1, K2 default 1.0 (shear flexibility on); 0.0 turns it off.
    if (k >= c.size() || c.real(k, "K1", 1.0) != 0.0 || c.real(k + 1, "K2", 1.0) != 0.0) d.pbeam_shear = true;
    if (k < c.size()) {
      const double nsiA = c.real(k + 4, "NSI(A)", 0.0), nsiB = c.real(k + 5, "NSI(B)", nsiA);
      if (nsiA != nsiB) c.fail(k + 5, "NSI(B)", "NSI(A) = " + num(nsiA) + " (constant section)", num(nsiB));
      s.nsi = nsiA;
      if (!c.blank(k + 6) || !c.blank(k + 7)) d.pbeam_warping = true;
      for (int q = 8; q < 16; ++q)
        c.zero_or_blank(k + q, "M/N offset (field " + std::to_string(q - 7) + ")",
                        "the mass centre and neutral axis on the shear centre");
      if (c.size() > k + 16) c.fail(k + 16, "continuation", "no data after the M/N line", c.text(k + 16));
    }
    d.sections[id] = s;
  } else if (n == "PBARL" || n == "PBEAML" || n == "PROD" || n == "PSHELL" || n == "PSOLID" || n == "PBUSH" ||
             n == "PELAS" || n == "PCOMP" || n == "PSHEAR" || n == "PTUBE") {
    if (!c.blank(0) && parse_integer(c.text(0))) d.other_props[c.integer(0, "PID")] = n;
    note_unsupported(d, n);
  } else if (n == "CBAR" || n == "CBEAM") {
    Element e;
    e.beam = n == "CBEAM";
    e.eid = element_id(d, c);
    e.pid = c.integer(1, "PID", e.eid);  // QRG: PID defaults to EID (or to BAROR/BEAMOR's PID)
    e.default_pid = c.blank(1);
    e.ga = c.integer(2, "GA");
    e.gb = c.integer(3, "GB");
    if (e.ga == e.gb) c.fail(3, "GB", "a grid other than GA", std::to_string(e.gb));
    if (c.blank(4) && c.blank(5) && c.blank(6)) {
      e.default_orientation = true;  // BAROR/BEAMOR's, resolved when the deck is read
    } else if (c.blank(4)) {
      c.fail(4, "X1/G0", "an orientation vector X1 X2 X3 or a grid G0", "blank");
    } else if (parse_integer(c.text(4)) && c.blank(5) && c.blank(6)) {
      e.g0 = c.integer(4, "G0");
    } else {
      e.v = Vec3(c.real(4, "X1"), c.real(5, "X2", 0.0), c.real(6, "X3", 0.0));
    }
    if (e.beam) c.zero_or_blank(7, "BIT", "no built-in twist");  // OFFT/BIT: only BIT if real
    else if (!c.blank(7) && c.text(7) != "GGG" && c.text(7) != "BGG")
      c.fail(7, "OFFT", "GGG, BGG or blank (offsets are not read, and v is in basic axes since CD = 0)", c.text(7));
    if (!c.blank(8) || !c.blank(9))
      c.fail(c.blank(8) ? 9 : 8, "PA/PB", "blank (pin flags are not read)", c.text(8) + " " + c.text(9));
    for (int k = 10; k < 16; ++k) c.zero_or_blank(k, "W" + std::to_string((k - 10) % 3 + 1) + (k < 13 ? "A" : "B"), "offsets are not read");
    if (e.beam && (!c.blank(16) || !c.blank(17))) c.fail(16, "SA/SB", "blank (warping scalar points are not read)", c.text(16) + " " + c.text(17));
    e.line = c.line();
    d.elements.push_back(e);
  } else if (n == "BAROR" || n == "BEAMOR") {
    auto& slot = n == "BAROR" ? d.baror : d.beamor;
    if (slot) c.fail_card(n, "one " + n + " entry (QRG)", "a second one");
    Orientation o;
    if (!c.blank(1)) o.pid = c.integer(1, "PID");
    if (!c.blank(4)) {
      if (parse_integer(c.text(4)) && c.blank(5) && c.blank(6)) o.g0 = c.integer(4, "G0");
      else o.v = Vec3(c.real(4, "X1"), c.real(5, "X2", 0.0), c.real(6, "X3", 0.0));
    }
    if (n == "BAROR" && !c.blank(7) && c.text(7) != "GGG" && c.text(7) != "BGG")
      c.fail(7, "OFFT", "GGG, BGG or blank (offsets are not read)", c.text(7));
    o.line = c.line();
    slot = o;
  } else if (n == "CONM2") {
    Conm2 m;
    m.eid = element_id(d, c, true);
    m.g = c.integer(1, "G");
    m.cid = c.integer(2, "CID", 0);
    if (m.cid < -1) c.fail(2, "CID", ">= -1", std::to_string(m.cid));
    m.m = c.real(3, "M");
    if (m.m < 0.0) c.fail(3, "M", ">= 0", num(m.m));
    m.x = Vec3(c.real(4, "X1", 0.0), c.real(5, "X2", 0.0), c.real(6, "X3", 0.0));
    const double I11 = c.real(8, "I11", 0.0), I21 = c.real(9, "I21", 0.0), I22 = c.real(10, "I22", 0.0);
    const double I31 = c.real(11, "I31", 0.0), I32 = c.real(12, "I32", 0.0), I33 = c.real(13, "I33", 0.0);
    // QRG CONM2 remark: the off-diagonal terms are the products x_i x_j dm, entered with
    // the tensor's minus sign supplied by the program.
    m.I << I11, -I21, -I31, -I21, I22, -I32, -I31, -I32, I33;
    m.line = c.line();
    d.masses.push_back(m);
  } else if (n == "RBAR") {
    Rigid r;
    r.card = n;
    r.eid = element_id(d, c);
    const int ga = c.integer(1, "GA"), gb = c.integer(2, "GB");
    const std::string cna = c.text(3), cnb = c.text(4);
    std::string cma = c.text(5), cmb = c.text(6);
    auto none = [](const std::string& s) { return s.empty() || s == "0"; };
    // QRG RBAR, remark: with CMA and CMB both zero or blank, every DOF not in CNA and CNB is
    // dependent (so RBAR EID GA GB 123456 makes GB's six DOFs dependent on GA).
    if (none(cma) && none(cmb)) {
      auto complement = [](const std::string& s) {
        std::string t;
        for (char d : std::string("123456"))
          if (s.find(d) == std::string::npos) t += d;
        return t;
      };
      cma = complement(cna == "0" ? "" : cna), cmb = complement(cnb == "0" ? "" : cnb);
    }
    auto all = [](const std::string& s) {
      std::string t = s;
      std::sort(t.begin(), t.end());
      return t == "123456";
    };
    if (all(cna) && none(cnb) && none(cma) && all(cmb)) r.independent = ga, r.dependent = {gb};
    else if (none(cna) && all(cnb) && all(cma) && none(cmb)) r.independent = gb, r.dependent = {ga};
    else
      c.fail(3, "CNA CNB CMA CMB", "all six DOFs independent at one end and dependent at the other (123456)",
             "'" + cna + "' '" + cnb + "' '" + cma + "' '" + cmb + "'");
    r.line = c.line();
    d.rigids.push_back(r);
  } else if (n == "RBE2") {
    Rigid r;
    r.card = n;
    r.eid = element_id(d, c);
    r.independent = c.integer(1, "GN");
    std::string cm = c.text(2);
    std::sort(cm.begin(), cm.end());
    if (cm != "123456") c.fail(2, "CM", "123456 (all DOFs rigid; partial RBE2 is not read)", c.text(2));
    for (int k = 3; k < c.size(); ++k) {
      if (c.blank(k)) continue;
      if (c.text(k) == "THRU") {
        if (r.dependent.empty() || k + 1 >= c.size()) c.fail(k, "THRU", "GMi THRU GMj", "a dangling THRU");
        const int to = c.integer(k + 1, "GM (after THRU)");
        check_thru(c, k + 1, "GM (after THRU)", r.dependent.back(), to);
        for (int g = r.dependent.back() + 1; g <= to; ++g) r.dependent.push_back(g);
        ++k;
        continue;
      }
      if (!parse_integer(c.text(k))) break;  // ALPHA (and TREF): thermal, not used
      r.dependent.push_back(c.integer(k, "GM"));
    }
    if (r.dependent.empty()) c.fail(3, "GM1", "at least one dependent grid", "none");
    r.line = c.line();
    d.rigids.push_back(r);
  } else if (n == "SPC1") {
    const int sid = c.integer(0, "SID");
    const std::string comp = components(c, 1, "C");
    if (c.text(3) == "THRU") {
      const int a = c.integer(2, "G1"), b = c.integer(4, "G2");
      if (b < a) c.fail(4, "G2", ">= G1", std::to_string(b));
      check_thru(c, 4, "G2", a, b);
      // QRG SPC1: grids inside a THRU range need not all exist; absent ones are dropped
      // when the model is built.
      for (int g = a; g <= b; ++g) {
        d.spcs.push_back({sid, g, comp, c.line()});
        d.spc_thru.insert(d.spcs.size() - 1);
      }
    } else {
      for (int k = 2; k < c.size(); ++k)
        if (!c.blank(k)) d.spcs.push_back({sid, c.integer(k, "G"), comp, c.line_of(k)});
    }
  } else if (n == "SUPORT") {
    for (int k = 0; k + 1 < c.size(); k += 2)
      if (!c.blank(k)) {
        d.suports.push_back({0, c.integer(k, "ID"), components(c, k + 1, "C"), c.line_of(k)});
        d.aero.suport_components += static_cast<int>(d.suports.back().components.size());
        if (d.aero.suport_line == 0) d.aero.suport_line = c.line();
      }
  } else if (n == "CAERO1") {
    BulkCaero1 a;
    a.eid = c.integer(0, "EID");
    if (a.eid <= 0) c.fail(0, "EID", "> 0", std::to_string(a.eid));
    if (d.aero.caero1.count(a.eid)) c.fail(0, "EID", "a unique CAERO1 id", std::to_string(a.eid) + " twice");
    a.pid = c.integer(1, "PID");
    a.cp = c.integer(2, "CP", 0);
    if (a.cp != 0) c.fail(2, "CP", "0 or blank (points in basic coordinates)", std::to_string(a.cp));
    a.nspan = c.integer(3, "NSPAN", 0), a.nchord = c.integer(4, "NCHORD", 0);
    a.lspan = c.integer(5, "LSPAN", 0), a.lchord = c.integer(6, "LCHORD", 0);
    // At most 10000 boxes each way (a DLM/VLM panel of more is no deck's; the memory
    // estimate of the panels comes later, this keeps the reader itself bounded).
    if (a.nspan < 0 || a.nspan > 10000) c.fail(3, "NSPAN", "0 .. 10000", std::to_string(a.nspan));
    if (a.nchord < 0 || a.nchord > 10000) c.fail(4, "NCHORD", "0 .. 10000", std::to_string(a.nchord));
    // QRG CAERO1: NSPAN (NCHORD) 0 means "the AEFACT list LSPAN (LCHORD)".
    if (a.nspan == 0 && a.lspan == 0) c.fail(3, "NSPAN, LSPAN", "NSPAN > 0 or an AEFACT id LSPAN", "neither");
    if (a.nchord == 0 && a.lchord == 0) c.fail(4, "NCHORD, LCHORD", "NCHORD > 0 or an AEFACT id LCHORD", "neither");
    a.igid = c.integer(7, "IGID", 0);
    a.p1 = Vec3(c.real(8, "X1", 0.0), c.real(9, "Y1", 0.0), c.real(10, "Z1", 0.0));
    a.x12 = c.real(11, "X12");
    a.p4 = Vec3(c.real(12, "X4", 0.0), c.real(13, "Y4", 0.0), c.real(14, "Z4", 0.0));
    a.x43 = c.real(15, "X43", 0.0);
    if (!(a.x12 > 0.0)) c.fail(11, "X12", "> 0 (the chord at point 1)", num(a.x12));
    if (!(a.x43 >= 0.0)) c.fail(15, "X43", ">= 0 (the chord at point 4; 0: a pointed tip)", num(a.x43));
    if (std::hypot(a.p4.y() - a.p1.y(), a.p4.z() - a.p1.z()) <= 0.0)
      c.fail(12, "X4 Y4 Z4", "a point 4 off point 1 in the y-z plane (the panel's span)", "no span");
    a.line = c.line();
    d.aero.caero1[a.eid] = a;
  } else if (n == "PAERO1") {
    const int pid = c.integer(0, "PID");
    for (int k = 1; k < c.size(); ++k)
      if (!c.blank(k)) c.fail(k, "B" + std::to_string(k), "blank (interference bodies are not read)", c.text(k));
    d.aero.paero1[pid] = c.line();
  } else if (n == "AEFACT") {
    const int sid = c.integer(0, "SID");
    if (d.aero.aefact.count(sid)) c.fail(0, "SID", "a unique AEFACT id", std::to_string(sid) + " twice");
    std::vector<double> v;
    for (int k = 1; k < c.size(); ++k)
      if (!c.blank(k)) v.push_back(c.real(k, "D" + std::to_string(k)));
    d.aero.aefact[sid] = v;
    d.aero.aefact_line[sid] = c.line();
  } else if (n == "AEROS") {
    if (d.aero.aeros) c.fail_card("AEROS", "one AEROS entry (QRG)", "a second one");
    BulkAeros a;
    // ACSID and RCSID are resolved with the other frames (resolve_aero_frames).
    a.acsid = c.integer(0, "ACSID", 0), a.rcsid = c.integer(1, "RCSID", 0);
    a.refc = c.real(2, "REFC"), a.refb = c.real(3, "REFB"), a.refs = c.real(4, "REFS");
    if (!(a.refc > 0)) c.fail(2, "REFC", "> 0", num(a.refc));
    if (!(a.refb > 0)) c.fail(3, "REFB", "> 0", num(a.refb));
    if (!(a.refs > 0)) c.fail(4, "REFS", "> 0", num(a.refs));
    a.symxz = c.integer(5, "SYMXZ", 0), a.symxy = c.integer(6, "SYMXY", 0);
    if (a.symxz != 0 && a.symxz != 1)
      c.fail(5, "SYMXZ", "0 (the whole airplane) or 1 (a symmetric half model; flexstab builds both halves and "
             "solves the symmetric and antisymmetric parts itself)", std::to_string(a.symxz));
    if (a.symxy != 0) c.fail(6, "SYMXY", "0 or blank (ground effect is not modelled)", std::to_string(a.symxy));
    a.line = c.line();
    d.aero.aeros = a;
  } else if (n == "SET1") {
    const int sid = c.integer(0, "SID");
    if (d.aero.set1.count(sid)) c.fail(0, "SID", "a unique SET1 id", std::to_string(sid) + " twice");
    const std::vector<int> g = id_list(c, "G", "grid");
    d.aero.set1[sid] = g;
    d.aero.set1_line[sid] = c.line();
  } else if (n == "AELIST") {
    const int sid = c.integer(0, "SID");
    if (d.aero.aelist.count(sid)) c.fail(0, "SID", "a unique AELIST id", std::to_string(sid) + " twice");
    const std::vector<int> e = id_list(c, "E", "aerodynamic box");
    d.aero.aelist[sid] = e;
    d.aero.aelist_line[sid] = c.line();
  } else if (n == "AESURF") {
    BulkAesurf a;
    a.id = c.integer(0, "ID");
    a.label = c.text(1);
    if (a.label.empty()) c.fail(1, "LABEL", "the control's name", "blank");
    for (const auto& o : d.aero.aesurf)
      if (o.label == a.label || o.id == a.id) c.fail(0, "ID, LABEL", "a control id and label no other AESURF has", a.label);
    a.cid1 = c.integer(2, "CID1");
    a.alid1 = c.integer(3, "ALID1");
    if (!c.blank(4) || !c.blank(5)) c.fail(4, "CID2, ALID2", "blank (one box list per control is read)", c.text(4) + " " + c.text(5));
    const double eff = c.real(6, "EFF", 1.0);
    if (eff != 1.0) c.fail(6, "EFF", "1.0 or blank (use corrections.coefficients for an effectiveness)", num(eff));
    if (!c.blank(7) && c.text(7) != "LDW") c.fail(7, "LDW", "LDW or blank (the deflection's downwash is always modelled)", c.text(7));
    a.line = c.line();
    d.aero.aesurf.push_back(a);
  } else if (n == "SPLINE1") {
    BulkSpline1 sp;
    sp.eid = c.integer(0, "EID");
    sp.caero = c.integer(1, "CAERO"), sp.box1 = c.integer(2, "BOX1"), sp.box2 = c.integer(3, "BOX2");
    sp.setg = c.integer(4, "SETG");
    sp.dz = c.real(5, "DZ", 0.0);
    if (sp.dz != 0.0) c.fail(5, "DZ", "0 or blank (an attachment flexibility in deck units is not read: use smoothing)", num(sp.dz));
    const std::string meth = c.text(6), usage = c.text(7);
    if (!meth.empty() && meth != "IPS") c.fail(6, "METH", "IPS or blank (the infinite plate spline)", meth);
    if (!usage.empty() && usage != "BOTH") c.fail(7, "USAGE", "BOTH or blank (one spline for forces and displacements)", usage);
    if (sp.box2 < sp.box1) c.fail(3, "BOX2", ">= BOX1", std::to_string(sp.box2));
    sp.line = c.line();
    d.aero.spline1.push_back(sp);
  } else if (n == "SPLINE2") {
    BulkSpline2 sp;
    sp.eid = c.integer(0, "EID");
    sp.caero = c.integer(1, "CAERO"), sp.box1 = c.integer(2, "ID1"), sp.box2 = c.integer(3, "ID2");
    sp.setg = c.integer(4, "SETG");
    sp.dz = c.real(5, "DZ", 0.0);
    if (sp.dz != 0.0) c.fail(5, "DZ", "0 or blank (the spline passes through the grids' deflections)", num(sp.dz));
    // QRG SPLINE2: DTOR = EI/GJ of the spline beam, default 1.0; DTHX, DTHY blank = 0.0
    // (rigid attachment), negative = that rotation not attached.
    sp.dtor = c.real(6, "DTOR", 1.0);
    if (!(sp.dtor > 0.0)) c.fail(6, "DTOR", "> 0 (the spline's EI/GJ)", num(sp.dtor));
    sp.cid = c.integer(7, "CID", 0);
    sp.dthx = c.real(8, "DTHX", 0.0), sp.dthy = c.real(9, "DTHY", 0.0);
    for (int k : {10, 11})
      if (!c.blank(k) && c.text(k) != "BOTH") c.fail(k, "USAGE", "BOTH or blank (one spline for forces and displacements)", c.text(k));
    if (sp.box2 < sp.box1) c.fail(3, "ID2", ">= ID1", std::to_string(sp.box2));
    sp.line = c.line();
    d.aero.spline2.push_back(sp);
  } else if (n == "AESTAT") {
    const std::string label = c.text(1);
    static const std::set<std::string> known = {"ANGLEA", "SIDES", "ROLL", "PITCH", "YAW", "URDD1",
                                                "URDD2",  "URDD3", "URDD4", "URDD5", "URDD6"};
    if (!known.count(label))
      c.fail(1, "LABEL", "a rigid-body trim variable ANGLEA SIDES ROLL PITCH YAW URDD1 .. URDD6 (QRG AESTAT)",
             "'" + label + "'");
    if (d.aero.aestat.count(label)) c.fail(1, "LABEL", "a label no other AESTAT has", label);
    d.aero.aestat[label] = c.line();
  } else if (n == "TRIM") {
    BulkTrim t;
    t.id = c.integer(0, "SID");
    if (d.aero.trims.count(t.id)) c.fail(0, "SID", "a TRIM id no other TRIM has", std::to_string(t.id));
    t.mach = c.real(1, "MACH");
    t.q = c.real(2, "Q");
    if (!(t.mach >= 0.0)) c.fail(1, "MACH", ">= 0", num(t.mach));
    if (!(t.q > 0.0)) c.fail(2, "Q", "> 0 (the dynamic pressure)", num(t.q));
    t.aeqr = c.real(7, "AEQR", 1.0);
    if (!(t.aeqr >= 0.0 && t.aeqr <= 1.0)) c.fail(7, "AEQR", "0.0 .. 1.0", num(t.aeqr));
    // LABEL1 UX1 LABEL2 UX2 on the first line (fields 3..6), then pairs from field 8 on.
    std::vector<int> at = {3, 5};
    for (int k = 8; k < c.size(); k += 2) at.push_back(k);
    for (const int k : at) {
      if (c.blank(k) && c.blank(k + 1)) continue;
      const std::string label = c.text(k);
      if (label.empty()) c.fail(k, "LABEL", "a trim variable's label before its value", "blank");
      for (const auto& [l, v] : t.fixed)
        if (l == label) c.fail(k, "LABEL", "each trim variable once", label + " twice");
      t.fixed.emplace_back(label, c.real(k + 1, "UX (" + label + ")"));
    }
    t.line = c.line();
    d.aero.trims[t.id] = t;
  } else if (n == "PARAM") {
    const std::string p = c.text(0);
    if (p == "WTMASS") {
      d.wtmass = c.real(1, "WTMASS value");
      if (!(d.wtmass > 0.0)) c.fail(1, "WTMASS value", "> 0", num(d.wtmass));
    } else if (p == "AUNITS") {
      // QRG PARAM AUNITS: the TRIM's accelerations are divided by it (1/g: given in g).
      d.aero.aunits = c.real(1, "AUNITS value");
      if (!(d.aero.aunits > 0.0)) c.fail(1, "AUNITS value", "> 0", num(d.aero.aunits));
    } else {
      note_unsupported(d, "PARAM," + p);
    }
  } else {
    note_unsupported(d, n);
  }
}

// ---------------------------------------------------------------------------------------
class Builder {
 public:
  explicit Builder(Deck& d) : d_(d) {}

  Frame frame(int cid, int line, std::set<int> visiting = {}) {
    if (cid == 0) return {};
    if (auto it = frames_.find(cid); it != frames_.end()) return it->second;
    if (d_.other_coords.count(cid))
      throw InputError(d_.src, line, "coordinate system " + std::to_string(cid),
                       "a CORD2R (only rectangular systems defined by points are read)", d_.other_coords[cid]);
    const auto it = d_.coords.find(cid);
    if (it == d_.coords.end()) throw InputError(d_.src, line, "coordinate system " + std::to_string(cid), "a CORD2R card", "none");
    if (!visiting.insert(cid).second)
      throw InputError(d_.src, it->second.line, "CORD2R " + std::to_string(cid) + " RID", "a chain ending in basic", "a loop");
    const CoordCard& cc = it->second;
    const Frame ref = frame(cc.rid, cc.line, visiting);
    auto basic = [&](const Vec3& p) -> Vec3 { return ref.origin + ref.R.transpose() * p; };
    const Vec3 A = basic(cc.a), B = basic(cc.b), C = basic(cc.c);
    // QRG CORD2R: A the origin, B on the z axis, C in the x-z plane.
    const Vec3 z = B - A, xc = C - A;
    const Vec3 y = z.cross(xc);
    if (!(z.norm() > 0.0) || !(y.norm() > 1e-12 * z.norm() * xc.norm()))
      throw InputError(d_.src, cc.line, "CORD2R " + std::to_string(cid) + " A, B, C", "three points not on one line", "collinear");
    Frame f;
    f.origin = A;
    f.R.row(2) = z.normalized().transpose();
    f.R.row(1) = y.normalized().transpose();
    f.R.row(0) = f.R.row(1).cross(f.R.row(2));
    frames_[cid] = f;
    return f;
  }

  const Vec3& position(int gid, int line, const std::string& who) {
    if (auto it = pos_.find(gid); it != pos_.end()) return it->second;
    const auto g = d_.grids.find(gid);
    if (g == d_.grids.end()) throw InputError(d_.src, line, who, "a defined GRID", "GRID " + std::to_string(gid) + " is not defined");
    const Frame f = frame(g->second.cp, g->second.line);
    return pos_[gid] = f.origin + f.R.transpose() * g->second.x;
  }

  BulkModel build() {
    BulkModel out;
    out.wtmass = d_.wtmass;
    for (const auto& [id, g] : d_.grids) {
      BulkGrid bg;
      bg.id = id;
      bg.position = position(id, g.line, "GRID");
      out.grids[id] = bg;
    }
    const int ne = static_cast<int>(d_.elements.size());
    std::vector<BeamProperties> props(ne);
    std::vector<Vec3> normal(ne);
    std::map<int, std::vector<int>> at_grid;  // grid -> elements
    for (int i = 0; i < ne; ++i) {
      const Element& e = d_.elements[i];
      const std::string card = e.beam ? "CBEAM " : "CBAR ";
      const std::string who = card + std::to_string(e.eid);
      const Vec3 a = position(e.ga, e.line, who + " GA"), b = position(e.gb, e.line, who + " GB");
      const double L = (b - a).norm();
      if (!(L > 0.0)) throw InputError(d_.src, e.line, who + " GA, GB", "grids at different points", "coincident grids");
      const Vec3 v = e.g0 ? Vec3(position(*e.g0, e.line, who + " G0") - a) : e.v;
      const Vec3 x = (b - a) / L;
      const Vec3 z = x.cross(v);
      if (!(z.norm() > 1e-8 * std::max(v.norm(), 1e-300)) || !(v.norm() > 0.0))
        throw InputError(d_.src, e.line, who + " orientation vector", "not parallel to GA->GB", "parallel or zero");
      normal[i] = z.normalized();
      props[i] = properties(e, who, L);
      at_grid[e.ga].push_back(i);
      at_grid[e.gb].push_back(i);
    }
    // Chains (see the header): grow from each unused element in deck order.
    std::vector<bool> used(ne, false);
    std::map<int, std::vector<NodeRef>> copies;  // grid -> its nodes, in axis order
    auto parallel = [](const Vec3& p, const Vec3& q) { return p.cross(q).norm() < 1e-9; };
    auto other = [&](int el, int g) { return d_.elements[el].ga == g ? d_.elements[el].gb : d_.elements[el].ga; };
    for (int s = 0; s < ne; ++s) {
      if (used[s]) continue;
      used[s] = true;
      std::deque<int> els = {s};
      std::deque<int> gs = {d_.elements[s].ga, d_.elements[s].gb};
      auto grow = [&](bool back) {
        while (true) {
          const int g = back ? gs.back() : gs.front();
          const auto& list = at_grid[g];
          if (list.size() != 2) return;
          const int f = list[0] == (back ? els.back() : els.front()) ? list[1] : list[0];
          if (used[f] || !parallel(normal[f], normal[s])) return;
          const int next = other(f, g);
          if (std::find(gs.begin(), gs.end(), next) != gs.end()) return;  // a ring: close it by a joint
          used[f] = true;
          if (back) els.push_back(f), gs.push_back(next);
          else els.push_front(f), gs.push_front(next);
        }
      };
      grow(true);
      grow(false);
      ElasticAxis ax;
      const Element& first = d_.elements[els.front()];
      ax.name = std::string(first.beam ? "CBEAM" : "CBAR") + " chain from element " + std::to_string(first.eid);
      for (int g : gs) ax.nodes.push_back(pos_.at(g));
      for (int el : els) ax.elements.push_back(props[el]);
      ax.plane_normal = normal[s];
      const int axis = out.beam.add_axis(std::move(ax));
      for (std::size_t k = 0; k < gs.size(); ++k) copies[gs[k]].push_back({axis, static_cast<int>(k)});
    }
    // Copies of one grid on several axes: zero-length rigid joints to the first copy.
    for (const auto& [g, refs] : copies)
      for (std::size_t k = 1; k < refs.size(); ++k) out.beam.add_joint(refs[0], refs[k]);
    // Rigid elements: union-find over grids; a link inside one cluster closes a loop.
    std::map<int, int> parent;
    std::function<int(int)> root = [&](int g) {
      if (!parent.count(g)) parent[g] = g;
      return parent[g] == g ? g : parent[g] = root(parent[g]);
    };
    for (const Rigid& r : d_.rigids) {
      const std::string who = r.card + " " + std::to_string(r.eid);
      position(r.independent, r.line, who + " independent grid");
      for (int g : r.dependent) {
        position(g, r.line, who + " dependent grid");
        const int a = root(r.independent), b = root(g);
        if (a == b)
          throw InputError(d_.src, r.line, who, "rigid elements forming a tree",
                           "grid " + std::to_string(g) + " already tied rigidly to grid " + std::to_string(r.independent));
        parent[b] = a;
      }
    }
    std::map<int, int> cluster_root;  // cluster id -> grid chosen as master (on an element)
    std::map<int, int> cluster_line;
    for (const Rigid& r : d_.rigids) {
      const int cl = root(r.independent);
      if (!cluster_line.count(cl)) cluster_line[cl] = r.line;
      if (cluster_root.count(cl)) continue;
      if (copies.count(r.independent)) {
        cluster_root[cl] = r.independent;
        continue;
      }
      for (int g : r.dependent)
        if (copies.count(g)) {
          cluster_root[cl] = g;
          break;
        }
    }
    for (auto& [g, p] : parent) {
      (void)p;
      const int cl = root(g);
      if (!cluster_root.count(cl))
        throw InputError(d_.src, cluster_line[cl], "rigid elements through grid " + std::to_string(g),
                         "a rigid group holding at least one grid on a CBAR/CBEAM", "none of its grids is on an element");
      const int master = cluster_root[cl];
      if (g == master) continue;
      if (copies.count(g)) out.beam.add_joint(copies[master][0], copies[g][0]);
    }
    for (auto& [id, bg] : out.grids) {
      if (copies.count(id)) bg.node = out.beam.global_node(copies[id][0]);
      else if (parent.count(id)) bg.attached_to = out.beam.global_node(copies[cluster_root[root(id)]][0]);
    }
    // Concentrated masses, WTMASS applied.
    for (const Conm2& m : d_.masses) {
      const std::string who = "CONM2 " + std::to_string(m.eid);
      const Vec3 xg = position(m.g, m.line, who + " G");
      const BulkGrid& bg = out.grids.at(m.g);
      if (bg.node < 0 && bg.attached_to < 0)
        throw InputError(d_.src, m.line, who + " G", "a grid on a CBAR/CBEAM or tied to one by RBAR/RBE2",
                         "GRID " + std::to_string(m.g) + " on no element");
      const int node = bg.node >= 0 ? bg.node : bg.attached_to;
      Vec3 cg;  // basic
      Mat3 I = m.I;
      if (m.cid == -1) {
        cg = m.x;
      } else {
        const Frame f = frame(m.cid, m.line);
        cg = xg + f.R.transpose() * m.x;  // QRG: offsets in CID's (Cartesian) axes
        I = f.R.transpose() * m.I * f.R;
      }
      const Vec3& xn = out.beam.position(node);
      NodeRef ref = node_ref(out.beam, node);
      out.beam.add_mass(ref, d_.wtmass * m.m, cg - xn, d_.wtmass * I);
    }
    // Constraints: grids must exist (except inside an SPC1 THRU range).
    for (std::size_t k = 0; k < d_.spcs.size(); ++k) {
      const BulkConstraint& c = d_.spcs[k];
      if (d_.grids.count(c.grid)) out.spcs.push_back(c);
      else if (!d_.spc_thru.count(k))
        throw InputError(d_.src, c.line, "SPC1 grid", "a defined GRID", std::to_string(c.grid));
    }
    for (const BulkConstraint& c : d_.suports)
      if (!d_.grids.count(c.grid)) throw InputError(d_.src, c.line, "SUPORT grid", "a defined GRID", std::to_string(c.grid));
    out.suports = d_.suports;
    if (!d_.order.empty()) {
      std::string w = "NASTRAN bulk data " + d_.src + ": cards not read (ignored):";
      for (std::size_t k = 0; k < d_.order.size(); ++k)
        w += (k ? ", " : " ") + d_.order[k] + " (" + std::to_string(d_.unsupported[d_.order[k]]) + ")";
      out.warnings.push_back(w);
    }
    if (d_.pbar_shear || d_.pbeam_shear)
      out.warnings.push_back("NASTRAN bulk data " + d_.src +
                             ": transverse shear flexibility (PBAR K1, K2 given; PBEAM K1, K2 not both 0.0, "
                             "default 1.0) is not modelled: ISIC elements are Euler-Bernoulli beams");
    if (d_.pbeam_warping)
      out.warnings.push_back("NASTRAN bulk data " + d_.src + ": PBEAM warping coefficients CW are not modelled");
    return out;
  }

 private:
  static NodeRef node_ref(const BeamModel& b, int global) {
    int first = 0;
    for (int a = 0; a < b.axis_count(); ++a) {
      const int n = static_cast<int>(b.axis(a).nodes.size());
      if (global < first + n) return {a, global - first};
      first += n;
    }
    throw std::logic_error("node_ref: node out of range");
  }

  BeamProperties properties(const Element& e, const std::string& who, double L) {
    (void)L;
    const auto sit = d_.sections.find(e.pid);
    const std::string want = e.beam ? "PBEAM" : "PBAR";
    if (sit == d_.sections.end() || sit->second.beam != e.beam) {
      std::string found = "none";
      if (sit != d_.sections.end()) found = sit->second.beam ? "a PBEAM" : "a PBAR";
      else if (auto o = d_.other_props.find(e.pid); o != d_.other_props.end()) found = "a " + o->second + " (not read)";
      throw InputError(d_.src, e.line, who + " PID " + std::to_string(e.pid), "a " + want + " with that id", found);
    }
    const Section& s = sit->second;
    const std::string pwho = want + " " + std::to_string(e.pid);
    const auto mit = d_.mats.find(s.mid);
    if (mit == d_.mats.end()) {
      std::string found = "none";
      if (auto o = d_.other_mats.find(s.mid); o != d_.other_mats.end()) found = "a " + o->second + " (not read)";
      throw InputError(d_.src, s.line, pwho + " MID " + std::to_string(s.mid), "a MAT1 with that id", found);
    }
    const Mat1& m = mit->second;
    auto positive = [&](double v, const std::string& field, const std::string& why) {
      if (!(v > 0.0)) throw InputError(d_.src, s.line, pwho + " " + field, "> 0 (" + why + ")", num(v));
    };
    positive(s.A, "A", "axial stiffness E A");
    positive(s.I1, "I1", "bending in plane 1");
    positive(s.I2, "I2", "bending in plane 2");
    positive(s.J, "J", "torsion G J");
    if (!(m.E > 0.0)) throw InputError(d_.src, m.line, "MAT1 " + std::to_string(s.mid) + " E", "> 0", num(m.E));
    if (!(m.G > 0.0))
      throw InputError(d_.src, m.line, "MAT1 " + std::to_string(s.mid) + " G", "> 0 (give G or NU)", num(m.G));
    if (m.rho < 0.0 || s.nsm < 0.0 || s.nsi < 0.0)
      throw InputError(d_.src, s.line, pwho + " RHO/NSM/NSI", ">= 0", num(m.rho) + "/" + num(s.nsm) + "/" + num(s.nsi));
    BeamProperties p;
    // Plane convention: see the header. I1 resists deflection along element y (= e2).
    p.EI2 = m.E * s.I1;
    p.EI1 = m.E * s.I2;
    p.GJ = m.G * s.J;
    p.EA = m.E * s.A;
    p.mass_per_length = d_.wtmass * (m.rho * s.A + s.nsm);
    // The material's polar mass moment per length, rho (I1 + I2), plus PBEAM NSI; the ISIC
    // dumbbell section also applies it about the element z axis (docs: an O((r/L)^2)
    // rotary-inertia term that NASTRAN's lumped CBAR mass does not have).
    p.pitch_inertia = d_.wtmass * (m.rho * (s.I1 + s.I2) + s.nsi);
    return p;
  }

  Deck& d_;
  std::map<int, Frame> frames_;
  std::map<int, Vec3> pos_;
};

}  // namespace

int BulkModel::node_of(int grid_id) const {
  const auto it = grids.find(grid_id);
  if (it == grids.end()) throw InputError("NASTRAN bulk data", 0, "grid", "a defined GRID", std::to_string(grid_id));
  if (it->second.node < 0)
    throw InputError("NASTRAN bulk data", 0, "grid " + std::to_string(grid_id), "a grid on a CBAR/CBEAM", "on no element");
  return it->second.node;
}

namespace {
bool is_aero_card(const std::string& n) {
  return n == "CAERO1" || n == "PAERO1" || n == "AEFACT" || n == "AEROS" || n == "SET1" || n == "SPLINE1" ||
         n == "SPLINE2" || n == "AESURF" || n == "AELIST" || n == "AESTAT" || n == "TRIM";
}

// Cross-references of the aerodynamic cards: each CAERO1's PAERO1 and AEFACT lists, box ids
// unique across panels, each SPLINE1's CAERO1, boxes and SET1.
void check_aero(const BulkAero& a, const std::string& src) {
  std::map<int, long long> boxes;  // CAERO1 -> its box count
  for (const auto& [eid, c] : a.caero1) {
    if (!a.paero1.count(c.pid))
      throw InputError(src, c.line, "CAERO1 " + std::to_string(eid) + " PID", "a PAERO1 with that id", "none");
    boxes[eid] = static_cast<long long>(a.span_divisions(c, src).size() - 1) *
                 static_cast<long long>(a.chord_divisions(c, src).size() - 1);
  }
  // Ids in order: each panel's boxes must end before the next panel's EID.
  for (auto it = a.caero1.begin(); it != a.caero1.end(); ++it) {
    const auto next = std::next(it);
    if (next == a.caero1.end()) break;
    const long long n = boxes[it->first];
    if (static_cast<long long>(it->first) + n > next->first)
      throw InputError(src, it->second.line, "CAERO1 " + std::to_string(it->first) + " EID",
                       "box ids EID .. EID + " + std::to_string(n - 1) + " used by no other CAERO1",
                       "they overlap CAERO1 " + std::to_string(next->first) + "'s");
  }
  for (const auto& sp : a.spline1) {
    const std::string who = "SPLINE1 " + std::to_string(sp.eid);
    const auto it = a.caero1.find(sp.caero);
    if (it == a.caero1.end()) throw InputError(src, sp.line, who + " CAERO", "a CAERO1 id", std::to_string(sp.caero));
    const BulkCaero1& c = it->second;
    const long long n = boxes[c.eid];
    if (sp.box1 < c.eid || sp.box2 > c.eid + n - 1)
      throw InputError(src, sp.line, who + " BOX1 BOX2",
                       "boxes of CAERO1 " + std::to_string(c.eid) + " (" + std::to_string(c.eid) + " .. " +
                           std::to_string(c.eid + n - 1) + ")",
                       std::to_string(sp.box1) + " .. " + std::to_string(sp.box2));
    if (!a.set1.count(sp.setg)) throw InputError(src, sp.line, who + " SETG", "a SET1 id", std::to_string(sp.setg));
  }
  for (const auto& sp : a.spline2) {
    const std::string who = "SPLINE2 " + std::to_string(sp.eid);
    const auto it = a.caero1.find(sp.caero);
    if (it == a.caero1.end()) throw InputError(src, sp.line, who + " CAERO", "a CAERO1 id", std::to_string(sp.caero));
    const long long n = boxes[sp.caero];
    if (sp.box1 < sp.caero || sp.box2 > sp.caero + n - 1)
      throw InputError(src, sp.line, who + " ID1 ID2",
                       "boxes of CAERO1 " + std::to_string(sp.caero) + " (" + std::to_string(sp.caero) + " .. " +
                           std::to_string(sp.caero + n - 1) + ")",
                       std::to_string(sp.box1) + " .. " + std::to_string(sp.box2));
    if (!a.set1.count(sp.setg)) throw InputError(src, sp.line, who + " SETG", "a SET1 id", std::to_string(sp.setg));
  }
  // QRG TRIM: each label is a trim variable of an AESTAT or an AESURF.
  for (const auto& [id, t] : a.trims)
    for (const auto& [label, v] : t.fixed) {
      bool known = a.aestat.count(label) > 0;
      for (const auto& s : a.aesurf) known = known || s.label == label;
      if (!known)
        throw InputError(src, t.line, "TRIM " + std::to_string(id) + " LABEL " + label,
                         "a trim variable of an AESTAT or AESURF entry", "'" + label + "' defined by neither");
      (void)v;
    }
}
}  // namespace

std::vector<double> BulkAero::span_divisions(const BulkCaero1& c, const std::string& src) const {
  auto list = [&](int n, int id, const char* field) {
    std::vector<double> d;
    if (n > 0) {
      for (int k = 0; k <= n; ++k) d.push_back(double(k) / n);
      return d;
    }
    const auto it = aefact.find(id);
    const std::string who = "CAERO1 " + std::to_string(c.eid) + " " + field;
    if (it == aefact.end()) throw InputError(src, c.line, who, "an AEFACT with that id", std::to_string(id));
    d = it->second;
    // QRG CAERO1 remark: the list runs from 0 to 1 (fractions of the span or chord).
    bool ok = d.size() >= 2 && d.front() == 0.0 && d.back() == 1.0;
    for (std::size_t k = 1; ok && k < d.size(); ++k) ok = d[k] > d[k - 1];
    if (!ok)
      throw InputError(src, aefact_line.at(id), "AEFACT " + std::to_string(id) + " (" + who + ")",
                       "increasing fractions from 0.0 to 1.0", std::to_string(d.size()) + " values");
    return d;
  };
  return list(c.nspan, c.lspan, "LSPAN");
}

std::vector<double> BulkAero::chord_divisions(const BulkCaero1& c, const std::string& src) const {
  BulkCaero1 t = c;
  t.nspan = c.nchord, t.lspan = c.lchord;
  try {
    return span_divisions(t, src);
  } catch (const InputError& e) {
    std::string m = e.what();
    throw InputError(src, c.line, "CAERO1 " + std::to_string(c.eid) + " LCHORD", "an AEFACT of chord fractions 0 .. 1", m);
  }
}

namespace {
// Each AESURF's hinge axis (its CID1's y axis, QRG AESURF) and its AELIST.
void resolve_aero_frames(Deck& d) {
  for (auto& a : d.aero.aesurf) {
    if (!d.aero.aelist.count(a.alid1))
      throw InputError(d.src, a.line, "AESURF " + std::to_string(a.id) + " ALID1", "an AELIST with that id (the control's boxes)",
                       std::to_string(a.alid1) + " not defined");
    if (a.cid1 == 0) {
      a.hinge_axis = Vec3::UnitY();
      continue;
    }
    const Frame f = Builder(d).frame(a.cid1, a.line);
    a.hinge_axis = f.R.row(1).transpose();
  }
  for (auto& sp : d.aero.spline2) {
    // QRG SPLINE2: the spline's axis is CID's y axis (projected onto the panel later).
    const Frame f = Builder(d).frame(sp.cid, sp.line);
    sp.axis_origin = f.origin;
    sp.axis_y = f.R.row(1).transpose();
  }
  if (d.aero.aeros) {
    BulkAeros& r = *d.aero.aeros;
    // ACSID: flexstab's aerodynamic axes are basic (x along the flow, z up); a frame turned
    // from them would change what alpha means, so only its origin may differ.
    const Frame ac = Builder(d).frame(r.acsid, r.line);
    if (!ac.R.isIdentity(1e-9))
      throw InputError(d.src, r.line, "AEROS ACSID", "a frame with the basic axes (x along the flow, z up; any origin)",
                       "coordinate system " + std::to_string(r.acsid) + " turned from basic");
    const Frame rc = Builder(d).frame(r.rcsid, r.line);
    r.reference_origin = rc.origin;
    r.reference_axes = rc.R;
  }
}
}  // namespace

BulkModel parse_nastran_bulk(const std::string& text, const std::string& source) {
  Deck d;
  d.src = source;
  const std::vector<RawCard> cards = split_cards(text, source);
  for (const RawCard& r : cards) {
    const Card c(r, source);
    refuse_extra_fields(c);
    read_card(d, c);
  }
  if (d.elements.empty()) throw InputError(source, 0, "elements", "at least one CBAR or CBEAM", "none");
  // Blank CBAR/CBEAM fields take the BAROR/BEAMOR values (QRG BAROR, BEAMOR).
  for (auto& e : d.elements) {
    const auto& o = e.beam ? d.beamor : d.baror;
    const std::string card = e.beam ? "CBEAM " : "CBAR ";
    if (e.default_pid && o && o->pid) e.pid = *o->pid;
    if (!e.default_orientation) continue;
    if (!o || (!o->g0 && !o->v))
      throw InputError(source, e.line, card + std::to_string(e.eid) + " X1/G0",
                       std::string("an orientation vector X1 X2 X3 or a grid G0, or a ") + (e.beam ? "BEAMOR" : "BAROR") +
                           " entry giving the default",
                       "blank");
    e.g0 = o->g0;
    if (o->v) e.v = *o->v;
  }
  check_aero(d.aero, source);
  resolve_aero_frames(d);
  BulkModel out = Builder(d).build();
  out.aero = d.aero;
  return out;
}

BulkAero read_nastran_aero(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, 0, "file", "a readable NASTRAN bulk-data file", "cannot open");
  core::note_input_file(path);
  std::stringstream ss;
  ss << f.rdbuf();
  Deck d;
  d.src = path;
  std::map<std::string, int> skipped;
  std::vector<std::string> order;
  for (const RawCard& r : split_cards(ss.str(), path)) {
    if (r.name == "CORD2R" || r.name == "SUPORT" || r.name == "PARAM") {  // frames, trim equations, AUNITS
      const Card c(r, path);
      refuse_extra_fields(c);
      read_card(d, c);
      continue;
    }
    if (!is_aero_card(r.name)) {
      // The aerodynamic family this reader leaves out is named (the structure's cards are
      // the structure reader's business).
      const std::string& n = r.name;
      const bool aero_family = n.rfind("AE", 0) == 0 || n.rfind("CAERO", 0) == 0 || n.rfind("PAERO", 0) == 0 ||
                               n.rfind("SPLINE", 0) == 0 || n == "TRIM" || n == "MKAERO1" || n == "MKAERO2" ||
                               n == "FLUTTER" || n == "FLFACT" || n == "DIVERG" || n == "CSSCHD" || n == "MONPNT1";
      if (aero_family && skipped[n]++ == 0) order.push_back(n);
      continue;
    }
    const Card c(r, path);
    refuse_extra_fields(c);
    read_card(d, c);
  }
  if (d.aero.caero1.empty()) throw InputError(path, 0, "CAERO1", "at least one CAERO1 panel", "none");
  check_aero(d.aero, path);
  resolve_aero_frames(d);
  for (const auto& n : order)
    d.aero.not_read += (d.aero.not_read.empty() ? "" : ", ") + n + " (" + std::to_string(skipped[n]) + ")";
  return d.aero;
}

BulkModel read_nastran_bulk(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, 0, "file", "a readable NASTRAN bulk-data file", "cannot open");
  core::note_input_file(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_nastran_bulk(ss.str(), path);
}

BulkModel to_si(const BulkModel& deck, const core::UnitSystem& units) {
  BulkModel out = deck;
  out.beam = to_si(deck.beam, units);
  for (auto& [id, g] : out.grids) g.position *= units.length;
  return out;
}

}  // namespace flexstab::structure
