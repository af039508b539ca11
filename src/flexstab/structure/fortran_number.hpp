// Numbers as Fortran and NASTRAN write them: "1.5E+03", "1.5D+03", "1.5+3" (the exponent
// letter dropped, as Fortran's Ew.d does for three-digit exponents and as NASTRAN's bulk
// data allows: MSC Nastran Quick Reference Guide, "Format of Bulk Data Entries", real
// numbers "7.0E+3, 7.+3, .7E4, 7000.").
// Shared by the OP4, bulk-data and external-model readers (structure/ ESIC import); not a
// public API.
#pragma once
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>

namespace flexstab::structure::detail {

inline std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

/// A number as an error message quotes it: `digits` significant digits, as iostream's
/// default (%g-like) format writes it.
inline std::string number_text(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

inline std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// An integer with optional sign and nothing else; nullopt otherwise.
inline std::optional<long long> parse_integer(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  std::size_t i = (t[0] == '+' || t[0] == '-') ? 1 : 0;
  if (i == t.size()) return std::nullopt;
  for (std::size_t k = i; k < t.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(t[k]))) return std::nullopt;
  errno = 0;
  const long long v = std::strtoll(t.c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return v;
}

/// A finite real in Fortran/NASTRAN notation (see above); nullopt if the text is not one
/// (NaN and Inf are refused: they are never valid input).
inline std::optional<double> parse_real(const std::string& text) {
  std::string t = upper(trim(text));
  if (t.empty()) return std::nullopt;
  for (char& c : t)
    if (c == 'D') c = 'E';
  if (t.find('E') == std::string::npos) {
    // A sign after the mantissa starts an exponent without its letter: "1.5-3".
    for (std::size_t k = 1; k < t.size(); ++k)
      if ((t[k] == '+' || t[k] == '-') && t[k - 1] != 'E') {
        t.insert(k, 1, 'E');
        break;
      }
  }
  for (char c : t)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'E' || c == '+' || c == '-'))
      return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);  // underflow to a denormal or 0 is accepted
  if (end != t.c_str() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace flexstab::structure::detail
