#include "flexstab/config/list_directed.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace flexstab::config {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (std::isspace(static_cast<unsigned char>(ch)) || ch == ',') {
      if (!cur.empty()) out.push_back(cur), cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool parse_number(std::string field, double& value) {
  if (field.empty()) return false;
  for (char& ch : field)
    if (ch == 'd' || ch == 'D') ch = 'e';
  const char* b = field.data();
  const char* e = field.data() + field.size();
  if (*b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, value);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(value);
}

}  // namespace flexstab::config
