#include "flexstab/structure/op4_reader.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "flexstab/core/error.hpp"
#include "flexstab/core/input_files.hpp"
#include "flexstab/core/memory.hpp"
#include "flexstab/structure/fortran_number.hpp"

namespace flexstab::structure {
namespace {

using detail::parse_integer;
using detail::parse_real;
using detail::trim;
using detail::upper;

// The file as numbered lines, consumed in order.
class Lines {
 public:
  Lines(std::string file, std::vector<std::string> lines) : file_(std::move(file)), lines_(std::move(lines)) {}
  bool done() const { return next_ >= lines_.size(); }
  /// The next line (1-based number in `number`); InputError at the end of the file.
  const std::string& take(const std::string& what) {
    if (done()) throw InputError(file_, static_cast<int>(lines_.size()), what, "another record", "end of file");
    return lines_[next_++];
  }
  int number() const { return static_cast<int>(next_); }  // of the line last taken
  void skip_blank() {
    while (!done() && trim(lines_[next_]).empty()) ++next_;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

// n integers: blank-separated if the line splits into exactly n, else fixed I8 fields (the
// layout OUTPUT4 writes; adjacent full-width fields run together). OUTPUT4 writes 32-bit
// words, so a larger magnitude is refused here: the row, column and count arithmetic below
// then cannot overflow a long long.
std::vector<long long> integers(Lines& in, const std::string& line, int n, const std::string& what) {
  constexpr long long kWordMax = 2147483647;
  auto checked = [&](std::vector<long long> v) {
    for (const long long x : v)
      if (x > kWordMax || x < -kWordMax)
        throw InputError(in.file(), in.number(), what, "integers within +-2147483647 (OUTPUT4 writes 32-bit words)",
                         std::to_string(x));
    return v;
  };
  std::vector<long long> v;
  std::istringstream ss(line);
  std::string tok;
  std::vector<std::string> toks;
  while (ss >> tok) toks.push_back(tok);
  if (static_cast<int>(toks.size()) == n) {
    for (const auto& t : toks) {
      const auto x = parse_integer(t);
      if (!x) break;
      v.push_back(*x);
    }
    if (static_cast<int>(v.size()) == n) return checked(std::move(v));
  }
  v.clear();
  for (int k = 0; k < n; ++k) {
    const auto x = parse_integer(line.size() > std::size_t(8 * k) ? line.substr(8 * k, 8) : "");
    if (!x) throw InputError(in.file(), in.number(), what, std::to_string(n) + " integers (I8 fields)", "'" + trim(line) + "'");
    v.push_back(*x);
  }
  return checked(std::move(v));
}

struct NumberFormat {
  int per_line = 0, width = 0;
};

// "1P,3E23.16", "1P,5E16.9", "3D23.16", "(1P,5E16.9)": values per line and field width,
// each at most three digits (so that they convert without overflow).
NumberFormat number_format(Lines& in, const std::string& text) {
  static const std::regex re(R"(^\(?\s*(?:1P\s*,\s*)?(\d{1,3})\s*[ED]\s*(\d{1,3})\s*\.\s*\d+\s*\)?$)");
  std::smatch m;
  const std::string t = upper(trim(text));
  if (!std::regex_match(t, m, re))
    throw InputError(in.file(), in.number(), "header FORMAT (columns 41-)", "a Fortran format such as 1P,3E23.16",
                     t.empty() ? "nothing" : "'" + t + "'");
  NumberFormat f{std::stoi(m[1]), std::stoi(m[2])};
  if (f.per_line < 1 || f.width < 2)
    throw InputError(in.file(), in.number(), "header FORMAT", "count >= 1 and width >= 2", "'" + t + "'");
  return f;
}

// `count` values, `per_line` to a line, each in `width` columns; sink(k, value).
template <class Sink>
void read_values(Lines& in, const NumberFormat& f, long long count, const std::string& what, Sink sink) {
  long long k = 0;
  while (k < count) {
    const std::string& line = in.take(what);
    const long long on_line = std::min<long long>(f.per_line, count - k);
    for (long long j = 0; j < on_line; ++j, ++k) {
      const std::size_t at = static_cast<std::size_t>(j * f.width);
      const std::string field = line.size() > at ? line.substr(at, f.width) : "";
      const auto v = parse_real(field);
      if (!v)
        throw InputError(in.file(), in.number(), what + " value " + std::to_string(k + 1),
                         "a finite number in columns " + std::to_string(at + 1) + "-" + std::to_string(at + f.width),
                         field.empty() ? "end of line" : "'" + trim(field) + "'");
      sink(k, *v);
    }
  }
}

Op4Matrix read_one(Lines& in) {
  const std::string& head = in.take("header");
  const int head_line = in.number();
  const auto h = integers(in, head.substr(0, std::min<std::size_t>(head.size(), 32)), 4, "header NCOL NROW NF NTYPE");
  const long long ncol = h[0], nrow_signed = h[1], form = h[2], type = h[3];
  const bool bigmat = nrow_signed < 0;
  const long long nrow = bigmat ? -nrow_signed : nrow_signed;
  Op4Matrix m;
  m.name = upper(trim(head.size() > 32 ? head.substr(32, 8) : ""));
  const std::string where = "matrix '" + m.name + "'";
  if (m.name.empty()) throw InputError(in.file(), head_line, "header NAME (columns 33-40)", "a matrix name", "blank");
  if (ncol < 1 || nrow < 1)
    throw InputError(in.file(), head_line, where + " NCOL, NROW", ">= 1", std::to_string(ncol) + ", " + std::to_string(nrow_signed));
  if (type < 1 || type > 4)
    throw InputError(in.file(), head_line, where + " NTYPE",
                     "1 (real single), 2 (real double), 3 (complex single) or 4 (complex double)", std::to_string(type));
  // Forms 3 (diagonal), 8 (identity), 9 (pseudo-identity) may be stored compressed:
  // refused rather than guessed.
  if (!(form == 1 || form == 2 || form == 4 || form == 5 || form == 6))
    throw InputError(in.file(), head_line, where + " NF (form)",
                     "1 square, 2 rectangular, 4/5 triangular or 6 symmetric", std::to_string(form));
  if ((form == 1 || form == 6) && nrow != ncol)
    throw InputError(in.file(), head_line, where + " NROW x NCOL", "square for form " + std::to_string(form),
                     std::to_string(nrow) + " x " + std::to_string(ncol));
  const NumberFormat fmt = number_format(in, head.size() > 40 ? head.substr(40) : "");
  m.form = static_cast<int>(form), m.type = static_cast<int>(type);
  const bool complex = type == 3 || type == 4;
  // A complex value is written as two numbers (real, imaginary). Dense NW counts numbers;
  // sparse string lengths count words, a double number being 2 words (the files MSC Nastran
  // writes: tests/data/structure/README.md).
  const long long numbers_per_value = complex ? 2 : 1;
  const long long words_per_value = numbers_per_value * (type == 2 || type == 4 ? 2 : 1);
  // Held dense: a header asking for more than fits is refused before the allocation.
  core::require_memory(in.file() + ":" + std::to_string(head_line) + ": " + where + " (" + std::to_string(nrow) + " x " +
                           std::to_string(ncol) + (complex ? ", complex" : "") + ", held dense)",
                       core::bytes_of(8.0 * static_cast<double>(numbers_per_value) * static_cast<double>(nrow) *
                                      static_cast<double>(ncol)),
                       "write a smaller matrix (a reduced model: flexibility or modes at the grids the splines use)");
  Eigen::MatrixXd re = Eigen::MatrixXd::Zero(nrow, ncol);
  Eigen::MatrixXd im = complex ? Eigen::MatrixXd::Zero(nrow, ncol) : Eigen::MatrixXd();

  while (true) {
    const std::string& rec = in.take(where + " column record");
    const int rec_line = in.number();
    const auto c = integers(in, rec, 3, where + " column record ICOL IROW NW");
    const long long icol = c[0], irow = c[1], nw = c[2];
    const bool last = icol == ncol + 1;
    const std::string col = where + " column " + std::to_string(icol);
    if (!last && (icol < 1 || icol > ncol))
      throw InputError(in.file(), rec_line, where + " ICOL", "1.." + std::to_string(ncol) + " (or NCOL+1 to end)", std::to_string(icol));
    if (nw < 0) throw InputError(in.file(), rec_line, col + " NW", ">= 0", std::to_string(nw));
    auto store = [&](long long row0, long long count, int line) {
      // row0 is 0-based; the whole string must lie inside the matrix.
      if (!last && (row0 < 0 || row0 + count > nrow))
        throw InputError(in.file(), line, col + " rows", "within 1.." + std::to_string(nrow),
                         std::to_string(row0 + 1) + ".." + std::to_string(row0 + count));
      read_values(in, fmt, count * numbers_per_value, col, [&](long long k, double v) {
        if (last) return;
        const long long row = row0 + k / numbers_per_value;
        (k % numbers_per_value == 0 ? re : im)(row, icol - 1) = v;
      });
    };
    if (last) {
      // The closing record's NW dummy numbers (one, for complex types too), discarded.
      read_values(in, fmt, nw, col, [](long long, double) {});
    } else if (irow > 0) {
      // Dense: NW numbers from row IROW.
      if (nw % numbers_per_value != 0)
        throw InputError(in.file(), rec_line, col + " NW", "an even count (real, imaginary pairs)", std::to_string(nw));
      store(irow - 1, nw / numbers_per_value, rec_line);
    } else if (irow == 0) {
      // Sparse: NW words of strings, each a header then its values. Non-bigmat header
      // IS = IROW + 65536 (L + 1) (one word); bigmat header "L+1 IROW" (two words).
      long long words = nw;
      while (words > 0) {
        const std::string& sh = in.take(col + " string header");
        const int sl = in.number();
        long long L = 0, row = 0;
        if (bigmat) {
          const auto s = integers(in, sh, 2, col + " string header L+1 IROW");
          L = s[0] - 1, row = s[1];
          words -= L + 2;
        } else {
          const auto s = integers(in, sh, 1, col + " string header IS");
          L = s[0] / 65536 - 1, row = s[0] - 65536 * (L + 1);
          words -= L + 1;
        }
        if (L < words_per_value || L % words_per_value != 0 || row < 1 || words < 0)
          throw InputError(in.file(), sl, col + " string header", "a positive whole number of values from row >= 1 within NW",
                           "'" + trim(sh) + "'");
        store(row - 1, L / words_per_value, sl);
      }
    } else {
      throw InputError(in.file(), rec_line, col + " IROW", ">= 0", std::to_string(irow));
    }
    if (last) break;
  }
  if (complex) m.complex_values = re.cast<std::complex<double>>() + std::complex<double>(0.0, 1.0) * im.cast<std::complex<double>>();
  else m.values = std::move(re);
  if (m.form == 6) {
    // Symmetric (not Hermitian) for complex forms too: NASTRAN form 6 is A = A^T.
    const Eigen::MatrixXd skew = complex ? (m.complex_values - m.complex_values.transpose()).cwiseAbs().eval()
                                         : (m.values - m.values.transpose()).cwiseAbs().eval();
    const double scale = complex ? m.complex_values.cwiseAbs().maxCoeff() : m.values.cwiseAbs().maxCoeff();
    Eigen::Index i = 0, j = 0;
    const double worst = skew.maxCoeff(&i, &j);
    if (worst > 1e-8 * scale)
      throw InputError(in.file(), head_line, where + " (form 6, symmetric)",
                       "A(i,j) = A(j,i) to 1e-8 of max |A|",
                       "|A(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") - A(" + std::to_string(j + 1) + "," +
                           std::to_string(i + 1) + ")| = " + std::to_string(worst));
  }
  return m;
}

}  // namespace

std::vector<Op4Matrix> read_op4(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "file", "a readable OP4 file", "cannot open");
  core::note_input_file(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_op4(ss.str(), path);
}

std::vector<Op4Matrix> parse_op4(const std::string& text, const std::string& path) {
  // Binary OUTPUT4 starts with a Fortran record length (24) and holds NUL bytes.
  if (text.find('\0') != std::string::npos)
    throw InputError(path, 0, "file", "a formatted (ASCII) OP4 file (OUTPUT4 with ITAPE < 0); binary OP4 is not read",
                     "binary data");
  std::vector<std::string> lines;
  std::istringstream ls(text);
  for (std::string line; std::getline(ls, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  Lines in(path, std::move(lines));
  std::vector<Op4Matrix> out;
  for (in.skip_blank(); !in.done(); in.skip_blank()) out.push_back(read_one(in));
  if (out.empty()) throw InputError(path, 0, "file", "at least one matrix", "an empty file");
  return out;
}

Eigen::MatrixXd read_op4_matrix(const std::string& path, const std::string& name) {
  const std::string want = upper(trim(name));
  std::string present;
  for (auto& m : read_op4(path)) {
    if (m.name == want) {
      if (m.is_complex())
        throw InputError(path, 0, "matrix '" + want + "' NTYPE", "a real matrix (1 or 2)", "complex (" + std::to_string(m.type) + ")");
      return std::move(m.values);
    }
    present += (present.empty() ? "" : ", ") + m.name;
  }
  throw InputError(path, 0, "matrix name", "'" + want + "'", "only " + present);
}

}  // namespace flexstab::structure
