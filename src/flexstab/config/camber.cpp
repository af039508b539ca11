#include "flexstab/config/camber.hpp"
#include "flexstab/config/list_directed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "flexstab/core/error.hpp"

namespace flexstab::config {

namespace {

// ---------------------------------------------------------------------------------
// Piecewise cubic Hermite helpers.

/// Slope at the first node of the quadratic through three points.
double quadratic_end_slope(double x0, double y0, double x1, double y1, double x2, double y2) {
  return y0 * (2.0 * x0 - x1 - x2) / ((x0 - x1) * (x0 - x2)) +
         y1 * (x0 - x2) / ((x1 - x0) * (x1 - x2)) + y2 * (x0 - x1) / ((x2 - x0) * (x2 - x1));
}

/// Node slopes of the C2 cubic spline through (x, y) (x strictly ascending), with the
/// end slopes clamped to those of the quadratics through the three end points (exact
/// for data that is quadratic near the ends, as a NACA mean line is).
std::vector<double> spline_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  if (n == 2) {
    m[0] = m[1] = (y[1] - y[0]) / (x[1] - x[0]);
    return m;
  }
  m[0] = quadratic_end_slope(x[0], y[0], x[1], y[1], x[2], y[2]);
  m[n - 1] = quadratic_end_slope(x[n - 1], y[n - 1], x[n - 2], y[n - 2], x[n - 3], y[n - 3]);
  if (n == 3) {
    // One interior unknown.
    const double h0 = x[1] - x[0], h1 = x[2] - x[1];
    const double rhs = 3.0 * ((y[1] - y[0]) / (h0 * h0) + (y[2] - y[1]) / (h1 * h1)) -
                       m[0] / h0 - m[2] / h1;
    m[1] = rhs / (2.0 * (1.0 / h0 + 1.0 / h1));
    return m;
  }
  // Tridiagonal system for m[1..n-2]:
  //   m[i-1]/h[i-1] + 2 (1/h[i-1] + 1/h[i]) m[i] + m[i+1]/h[i]
  //     = 3 ((y[i]-y[i-1])/h[i-1]^2 + (y[i+1]-y[i])/h[i]^2)
  const std::size_t k = n - 2;
  std::vector<double> a(k), b(k), c(k), d(k);
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t i = j + 1;
    const double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
    a[j] = 1.0 / hl;
    b[j] = 2.0 * (1.0 / hl + 1.0 / hr);
    c[j] = 1.0 / hr;
    d[j] = 3.0 * ((y[i] - y[i - 1]) / (hl * hl) + (y[i + 1] - y[i]) / (hr * hr));
  }
  d[0] -= a[0] * m[0];
  d[k - 1] -= c[k - 1] * m[n - 1];
  // Thomas algorithm (diagonally dominant, no pivoting needed).
  for (std::size_t j = 1; j < k; ++j) {
    const double w = a[j] / b[j - 1];
    b[j] -= w * c[j - 1];
    d[j] -= w * d[j - 1];
  }
  m[k] = d[k - 1] / b[k - 1];
  for (std::size_t j = k - 1; j-- > 0;) m[j + 1] = (d[j] - c[j] * m[j + 2]) / b[j];
  return m;
}

struct HermiteValue {
  double y, dydx;
};

/// Value and derivative of the piecewise cubic Hermite (x, y, m) at xq; linear
/// extrapolation with the end slope outside the nodes.
HermiteValue hermite(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& m, double xq) {
  const std::size_t n = x.size();
  if (n == 0) return {0.0, 0.0};
  if (n == 1) return {y[0], 0.0};
  if (xq <= x.front()) return {y.front() + m.front() * (xq - x.front()), m.front()};
  if (xq >= x.back()) return {y.back() + m.back() * (xq - x.back()), m.back()};
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  const std::size_t i = static_cast<std::size_t>(it - x.begin()) - 1;
  const double h = x[i + 1] - x[i];
  const double t = (xq - x[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  const double yv = (2 * t3 - 3 * t2 + 1) * y[i] + (t3 - 2 * t2 + t) * h * m[i] +
                    (-2 * t3 + 3 * t2) * y[i + 1] + (t3 - t2) * h * m[i + 1];
  const double dv = ((6 * t2 - 6 * t) * y[i] + (3 * t2 - 4 * t + 1) * h * m[i] +
                     (-6 * t2 + 6 * t) * y[i + 1] + (3 * t2 - 2 * t) * h * m[i + 1]) /
                    h;
  return {yv, dv};
}

void check_range(double x1, double x2) {
  if (!(std::isfinite(x1) && std::isfinite(x2) && x1 >= 0.0 && x2 <= 1.0 && x1 < x2)) {
    std::ostringstream s;
    s << "chord range X1 X2 must satisfy 0 <= X1 < X2 <= 1, found " << x1 << " " << x2;
    throw std::invalid_argument(s.str());
  }
}

double naca_z(double m, double p, double x) {
  if (m == 0.0) return 0.0;
  if (x < p) return m / (p * p) * (2.0 * p * x - x * x);
  return m / ((1.0 - p) * (1.0 - p)) * ((1.0 - 2.0 * p) + 2.0 * p * x - x * x);
}

double naca_slope(double m, double p, double x) {
  if (m == 0.0) return 0.0;
  if (x < p) return 2.0 * m / (p * p) * (p - x);
  return 2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x);
}

using Point = std::array<double, 2>;

std::string point_text(const Point& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ")";
  return s.str();
}

}  // namespace

// ---------------------------------------------------------------------------------

namespace {

// The source mean line at x/c of a section (the section carries the source's chord range
// [x1, x2]): z/c of the source chord and dz/dx.
HermiteValue source_shape(const CamberLine& c, double x_over_c) {
  const double xs = c.x1 + std::clamp(x_over_c, 0.0, 1.0) * (c.x2 - c.x1);
  switch (c.kind) {
    case CamberLine::Kind::flat:
      return {0.0, 0.0};
    case CamberLine::Kind::naca4: {
      const double m = (c.naca / 1000) / 100.0;
      const double p = ((c.naca / 100) % 10) / 10.0;
      return {naca_z(m, p, xs), naca_slope(m, p, xs)};
    }
    case CamberLine::Kind::tabulated:
      return hermite(c.node_x, c.node_z, c.node_dzdx, xs);
  }
  return {0.0, 0.0};
}

}  // namespace

double CamberLine::slope(double x_over_c) const { return source_shape(*this, x_over_c).dydx; }

double CamberLine::z(double x_over_c) const { return source_shape(*this, x_over_c).y / (x2 - x1); }

CamberLine flat_camber() { return CamberLine{}; }

CamberLine naca4_camber(int digits, double x1, double x2) {
  if (digits < 0 || digits > 9999)
    throw std::invalid_argument("NACA designation must be 4 digits (0000..9999), found " +
                                std::to_string(digits));
  check_range(x1, x2);
  const int icam = digits / 1000;
  const int ipos = (digits / 100) % 10;
  if (icam > 0 && ipos == 0)
    throw std::invalid_argument("NACA " + std::to_string(digits) +
                                ": a cambered 4-digit mean line needs a nonzero position "
                                "of maximum camber (second digit)");
  CamberLine c;
  c.kind = CamberLine::Kind::naca4;
  c.naca = digits;
  char buf[16];
  std::snprintf(buf, sizeof buf, "NACA %04d", digits);
  c.source = buf;
  c.x1 = x1;
  c.x2 = x2;
  return c;
}

CamberLine mean_line_from_coordinates(const AirfoilCoordinates& coords, double x1, double x2,
                                      const std::string& source) {
  check_range(x1, x2);

  // Drop consecutive duplicate points (a doubled leading-edge point is common).
  std::vector<Point> pts;
  for (const Point& p : coords.xy) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw std::invalid_argument("airfoil coordinates contain a non-finite value");
    if (!pts.empty() && pts.back()[0] == p[0] && pts.back()[1] == p[1]) continue;
    pts.push_back(p);
  }
  if (pts.size() < 5)
    throw std::invalid_argument("airfoil coordinates: expected at least 5 distinct points, found " +
                                std::to_string(pts.size()));

  // Split into two surfaces, each ordered leading edge -> trailing edge.
  std::vector<Point> sa, sb;
  auto orient = [](std::vector<Point>& s) {
    if (s.size() >= 2 && s.front()[0] > s.back()[0]) std::reverse(s.begin(), s.end());
  };
  double xmin = pts[0][0], xmax = pts[0][0];
  std::size_t ile = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i][0] < xmin) xmin = pts[i][0], ile = i;
    xmax = std::max(xmax, pts[i][0]);
  }
  if (!(xmax > xmin)) throw std::invalid_argument("airfoil coordinates have zero chord");

  if (coords.n_first > 0) {
    // Lednicer with counts (n_first refers to the points as given; recount after de-duplication
    // is not needed because duplicates only occur within a surface's leading-edge point pair,
    // which Lednicer files do not repeat consecutively within one surface).
    const std::size_t nf = std::min<std::size_t>(static_cast<std::size_t>(coords.n_first),
                                                 coords.xy.size());
    std::vector<Point> a(coords.xy.begin(), coords.xy.begin() + static_cast<long>(nf));
    std::vector<Point> b(coords.xy.begin() + static_cast<long>(nf), coords.xy.end());
    auto dedupe = [](std::vector<Point>& s) {
      s.erase(std::unique(s.begin(), s.end()), s.end());
    };
    dedupe(a);
    dedupe(b);
    sa = std::move(a);
    sb = std::move(b);
    orient(sa);
    orient(sb);
  } else if (std::abs(pts.front()[0] - xmin) < std::abs(pts.front()[0] - xmax)) {
    // Starts at the leading edge: Lednicer order without counts.  The second surface
    // begins where x drops back towards the leading edge.
    std::size_t k = 1;
    while (k < pts.size() && pts[k][0] >= pts[k - 1][0]) ++k;
    if (k >= pts.size())
      throw std::invalid_argument(
          "airfoil coordinates run from the leading edge to the trailing edge only once; "
          "expected two surfaces (Selig TE->LE->TE or Lednicer LE->TE, LE->TE)");
    sa.assign(pts.begin(), pts.begin() + static_cast<long>(k));
    sb.assign(pts.begin() + static_cast<long>(k), pts.end());
    orient(sb);
  } else {
    // Selig order: TE -> LE -> TE; the leading edge is the point of least x.
    if (ile == 0 || ile + 1 >= pts.size())
      throw std::invalid_argument(
          "airfoil coordinates: the leading edge (least x) is an end point; expected the "
          "points to run trailing edge -> leading edge -> trailing edge");
    sa.assign(pts.begin(), pts.begin() + static_cast<long>(ile) + 1);
    std::reverse(sa.begin(), sa.end());
    sb.assign(pts.begin() + static_cast<long>(ile), pts.end());
  }

  for (const auto* s : {&sa, &sb}) {
    if (s->size() < 3)
      throw std::invalid_argument(
          "airfoil coordinates: expected at least 3 points on each surface, found " +
          std::to_string(s->size()));
    for (std::size_t i = 1; i < s->size(); ++i)
      if (!((*s)[i][0] > (*s)[i - 1][0]))
        throw std::invalid_argument("airfoil coordinates: x is not monotone along a surface at " +
                                    point_text((*s)[i - 1]) + " -> " + point_text((*s)[i]));
  }

  // Normalise: leading edge at 0, unit chord, z from the leading edge.
  const double chord = xmax - xmin;
  const double zle = 0.5 * (sa.front()[1] + sb.front()[1]);
  auto surface_spline = [&](const std::vector<Point>& s) {
    std::vector<double> t(s.size()), y(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      t[i] = std::sqrt(std::max(0.0, (s[i][0] - xmin) / chord));
      y[i] = (s[i][1] - zle) / chord;
    }
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1]))
        throw std::invalid_argument("airfoil coordinates: two points on a surface share x");
    std::vector<double> m = spline_slopes(t, y);
    return std::array<std::vector<double>, 3>{std::move(t), std::move(y), std::move(m)};
  };
  const auto A = surface_spline(sa);
  const auto B = surface_spline(sb);

  // Mean line at cosine-spaced stations, then a spline in x through it.
  constexpr int kStations = 101;
  CamberLine c;
  c.kind = CamberLine::Kind::tabulated;
  c.source = source;
  c.x1 = x1;
  c.x2 = x2;
  c.node_x.resize(kStations);
  c.node_z.resize(kStations);
  for (int k = 0; k < kStations; ++k) {
    const double x =
        k == kStations - 1 ? 1.0
                           : 0.5 * (1.0 - std::cos(std::numbers::pi * k / (kStations - 1)));
    const double t = std::sqrt(x);
    const double za = hermite(A[0], A[1], A[2], t).y;
    const double zb = hermite(B[0], B[1], B[2], t).y;
    c.node_x[k] = x;
    c.node_z[k] = 0.5 * (za + zb);
  }
  c.node_dzdx = spline_slopes(c.node_x, c.node_z);
  return c;
}

AirfoilCoordinates read_airfoil_coordinates(std::istream& in, const std::string& file_name) {
  AirfoilCoordinates out;
  std::string line;
  int lineno = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.size() >= 3 && static_cast<unsigned char>(line[0]) == 0xEF &&
        static_cast<unsigned char>(line[1]) == 0xBB && static_cast<unsigned char>(line[2]) == 0xBF)
      line.erase(0, 3);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto toks = split_fields(line);
    if (toks.empty()) continue;
    if (toks[0][0] == '#' || toks[0][0] == '!') continue;
    double x = 0, y = 0;
    const bool is_pair = toks.size() == 2 && parse_number(toks[0], x) && parse_number(toks[1], y);
    if (first) {
      first = false;
      if (!is_pair) {
        // Name line.
        std::size_t b = line.find_first_not_of(" \t");
        std::size_t e = line.find_last_not_of(" \t");
        out.name = line.substr(b, e - b + 1);
        continue;
      }
    }
    if (!is_pair)
      throw InputError(file_name, lineno, "airfoil coordinates", "two numbers 'x/c y/c'",
                       "'" + line + "'");
    out.xy.push_back({x, y});
  }
  // Lednicer: the first "point" is the count line "NU NL" (integers >= 2 whose sum is the
  // number of points that follow).
  if (out.xy.size() >= 3) {
    const double nu = out.xy[0][0], nl = out.xy[0][1];
    const bool integral = nu == std::floor(nu) && nl == std::floor(nl);
    if (integral && nu >= 2 && nl >= 2 &&
        static_cast<std::size_t>(nu + nl) == out.xy.size() - 1) {
      out.xy.erase(out.xy.begin());
      out.n_first = static_cast<int>(nu);
    }
  }
  if (out.xy.empty())
    throw InputError(file_name, lineno, "airfoil coordinates", "'x/c y/c' lines", "none");
  return out;
}

}  // namespace flexstab::config
