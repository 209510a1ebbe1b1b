#include "annsph/eos/annp_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "annsph/common/atomic_file.hpp"
#include "annsph/common/error.hpp"

namespace annsph::eos {

const char* const kAnnpUnitsLine =
    "annsph Cu.EOS.ANNp v1; inputs: rho [kg/m^3], E [J/kg from the static 0 K zero-pressure "
    "crystal]; outputs: P [Pa], T [K], K [Pa]; hidden: leaky ReLU 0.01, output: sigmoid";
const char* const kAnnpUnitsLineSmooth =
    "annsph Cu.EOS.ANNp v1; inputs: rho [kg/m^3], E [J/kg from the static 0 K zero-pressure "
    "crystal]; outputs: P [Pa], T [K], K [Pa]; hidden: leaky softplus 0.01 (see the last line), output: sigmoid";
const char* const kAnnpActivationKey = "hidden_activation";

namespace {

class LineSource {
 public:
  LineSource(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  // Next line, or false at end of file.
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++lineno_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  void require(std::string& line, const std::string& what) {
    if (!next(line)) fail_eof(what);
  }
  // Skips blank lines; returns the first non-blank one.
  void require_nonblank(std::string& line, const std::string& what) {
    do require(line, what);
    while (is_blank(line));
  }
  [[noreturn]] void fail(const std::string& msg) const { throw InputError(located(name_, lineno_, msg)); }
  [[noreturn]] void fail_eof(const std::string& what) const {
    throw InputError(located(name_, lineno_ + 1, "unexpected end of file; expected " + what));
  }
  static bool is_blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }
  long lineno() const { return lineno_; }

  // Parses every whitespace-separated token of `line` as a finite double.
  std::vector<double> numbers(const std::string& line, const std::string& what) const {
    std::vector<double> out;
    size_t i = 0;
    while (true) {
      i = line.find_first_not_of(" \t", i);
      if (i == std::string::npos) break;
      size_t j = line.find_first_of(" \t", i);
      if (j == std::string::npos) j = line.size();
      double v = 0;
      const char* b = line.data() + i;
      const char* e = line.data() + j;
      if (*b == '+') ++b;  // from_chars rejects a leading '+', which some writers emit
      auto r = std::from_chars(b, e, v);
      const std::string tok = line.substr(i, j - i);
      if (r.ec != std::errc() || r.ptr != e)
        fail("expected a number in " + what + ", found '" + tok + "'");
      if (!std::isfinite(v)) fail("expected a finite number in " + what + ", found '" + tok + "'");
      out.push_back(v);
      i = j;
    }
    return out;
  }
  static bool all_numeric(const std::string& line) {
    std::istringstream ss(line);
    std::string tok;
    bool any = false;
    while (ss >> tok) {
      double v;
      const char* b = tok.data() + (tok[0] == '+');
      auto r = std::from_chars(b, tok.data() + tok.size(), v);
      if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) return false;
      any = true;
    }
    return any;
  }

 private:
  std::istream& in_;
  std::string name_;
  long lineno_ = 0;
};

long parse_count(LineSource& src, const std::string& tok, const std::string& what) {
  long v = 0;
  auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || v < 1)
    src.fail("expected " + what + " (a positive integer), found '" + tok + "'");
  return v;
}

// A section separator: the article says "one line is not read". Writers differ on whether
// that line is a label or the blank line itself, so: skip blank lines, then skip the next line
// if it is not numeric; a numeric line is already data and is handed back.
std::string skip_separator(LineSource& src, const std::string& next_what) {
  std::string line;
  src.require_nonblank(line, next_what);
  if (!LineSource::all_numeric(line)) src.require_nonblank(line, next_what);
  return line;
}

}  // namespace

AnnNet read_annp(std::istream& in, const std::string& name) {
  LineSource src(in, name);
  std::string line;

  src.require(line, "the number of layers L on line 1");
  std::istringstream l1(line);
  std::string tok, extra;
  if (!(l1 >> tok)) src.fail("expected the number of layers L on line 1");
  const long L = parse_count(src, tok, "the number of layers L");
  if (l1 >> extra) src.fail("expected only the number of layers on line 1, found also '" + extra + "'");
  if (L < 2 || L > 64) src.fail("expected a number of layers between 2 and 64, found " + std::to_string(L));

  src.require(line, "the " + std::to_string(L) + " layer sizes on line 2");
  std::vector<int> sizes;
  std::istringstream l2(line);
  while (l2 >> tok) {
    const long n = parse_count(src, tok, "a layer size");
    if (n > 100000) src.fail("layer size " + tok + " is implausibly large");
    sizes.push_back(static_cast<int>(n));
  }
  if (static_cast<long>(sizes.size()) != L)
    src.fail("expected " + std::to_string(L) + " layer sizes on line 2, found " + std::to_string(sizes.size()));

  src.require(line, "the free-text line 3");

  // Bound what the header makes us allocate before the numbers that would fill it are read.
  constexpr double kMaxWeights = 1 << 24;
  for (long j = 1; j < L; ++j)
    if (static_cast<double>(sizes[j]) * sizes[j - 1] > kMaxWeights)
      src.fail("layers " + std::to_string(j) + " and " + std::to_string(j + 1) + " (" + std::to_string(sizes[j - 1]) +
               " x " + std::to_string(sizes[j]) + ") imply more than 16,777,216 weights: implausibly large");

  std::vector<Eigen::MatrixXd> weights;
  for (long j = 1; j < L; ++j) {
    Eigen::MatrixXd w(sizes[j], sizes[j - 1]);
    for (int k = 0; k < sizes[j]; ++k) {
      const std::string what = "weights of layer " + std::to_string(j + 1) + ", neuron " + std::to_string(k + 1);
      src.require_nonblank(line, what);
      const auto v = src.numbers(line, what);
      if (static_cast<int>(v.size()) != sizes[j - 1])
        src.fail("expected " + std::to_string(sizes[j - 1]) + " values for " + what + ", found " +
                 std::to_string(v.size()));
      for (int m = 0; m < sizes[j - 1]; ++m) w(k, m) = v[m];
    }
    weights.push_back(std::move(w));
  }

  std::vector<Eigen::VectorXd> biases;
  line = skip_separator(src, "the biases of layer 2");
  bool have_line = true;
  for (long j = 1; j < L; ++j) {
    Eigen::VectorXd b(sizes[j]);
    int got = 0;
    const std::string what = "biases of layer " + std::to_string(j + 1);
    while (got < sizes[j]) {
      if (!have_line) src.require_nonblank(line, what);
      have_line = false;
      const auto v = src.numbers(line, what);
      if (got + static_cast<int>(v.size()) > sizes[j])
        src.fail("expected " + std::to_string(sizes[j]) + " values for " + what + ", this line brings the count to " +
                 std::to_string(got + v.size()));
      for (double x : v) b[got++] = x;
    }
    biases.push_back(std::move(b));
  }

  std::vector<Range> in_r, out_r;
  line = skip_separator(src, "the min/max lines");
  have_line = true;
  for (long i = 0; i < sizes.front() + sizes.back(); ++i) {
    const bool is_in = i < sizes.front();
    const long idx = is_in ? i + 1 : i - sizes.front() + 1;
    const std::string what = std::string("'min max' of ") + (is_in ? "input " : "output ") + std::to_string(idx);
    if (!have_line) src.require_nonblank(line, what);
    have_line = false;
    const auto v = src.numbers(line, what);
    if (v.size() != 2) src.fail("expected two values (min max) for " + what + ", found " + std::to_string(v.size()));
    if (!(v[0] < v[1])) src.fail("expected min < max for " + what + ", found " + line);
    (is_in ? in_r : out_r).push_back({v[0], v[1]});
  }
  // annsph's extension (model.md §7.4): an optional marker line "hidden_activation NAME" after the
  // min/max lines. No marker: the article's Leaky ReLU. A reader without the extension stops at
  // the marker with an error instead of evaluating the wrong function.
  HiddenActivation hidden = HiddenActivation::kLeakyRelu;
  bool marked = false;
  while (src.next(line)) {
    if (LineSource::is_blank(line)) continue;
    std::istringstream ls(line);
    std::string key, value, more;
    ls >> key;
    if (key != kAnnpActivationKey) src.fail("unexpected content after the last min/max line: '" + line + "'");
    if (marked) src.fail(std::string("a second '") + kAnnpActivationKey + "' line");
    if (!(ls >> value) || (ls >> more))
      src.fail(std::string("expected '") + kAnnpActivationKey + " NAME' (one name), found '" + line + "'");
    if (!hidden_activation_from_name(value, hidden))
      src.fail("unknown hidden activation '" + value + "' (known: " + hidden_activation_name(HiddenActivation::kLeakyRelu) +
               ", " + hidden_activation_name(HiddenActivation::kLeakySoftplus) + ")");
    marked = true;
  }

  return AnnNet(std::move(sizes), std::move(weights), std::move(biases), std::move(in_r), std::move(out_r), hidden);
}

AnnNet read_annp_file(const std::string& path) {
  std::istringstream in(read_text_file(path, std::size_t(64) << 20));  // a regular file: /dev/zero would never end
  if (!in) throw InputError(path + ": cannot open EOS file");
  return read_annp(in, path);
}

namespace {
void put(std::ostream& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out << buf;
}
}  // namespace

void write_annp(std::ostream& out, const AnnNet& net, const std::string& line3_in) {
  const bool leaky = net.hidden_activation() == HiddenActivation::kLeakyRelu;
  const std::string line3 = !line3_in.empty() ? line3_in : leaky ? kAnnpUnitsLine : kAnnpUnitsLineSmooth;
  if (line3.find('\n') != std::string::npos) throw InputError("ANNp line 3 must be a single line");
  out << net.layers() << '\n';
  for (int j = 0; j < net.layers(); ++j) out << (j ? " " : "") << net.sizes()[j];
  out << '\n' << line3 << '\n';
  for (int j = 0; j + 1 < net.layers(); ++j) {
    const auto& w = net.weights(j);
    for (int k = 0; k < w.rows(); ++k) {
      for (int m = 0; m < w.cols(); ++m) {
        if (m) out << ' ';
        put(out, w(k, m));
      }
      out << '\n';
    }
    out << '\n';
  }
  out << "biases, layer by layer (layers 2.." << net.layers() << "), one line per layer\n";
  for (int j = 0; j + 1 < net.layers(); ++j) {
    const auto& b = net.biases(j);
    for (int k = 0; k < b.size(); ++k) {
      if (k) out << ' ';
      put(out, b[k]);
    }
    out << "\n\n";
  }
  out << "min max: inputs then outputs, in the units of line 3\n";
  for (const auto* rs : {&net.input_ranges(), &net.output_ranges()})
    for (const Range& r : *rs) {
      put(out, r.min);
      out << ' ';
      put(out, r.max);
      out << '\n';
    }
  // the article's function is written as the article's file, byte for byte; any other is marked
  if (!leaky) out << kAnnpActivationKey << ' ' << hidden_activation_name(net.hidden_activation()) << '\n';
}

void write_annp_file(const std::string& path, const AnnNet& net, const std::string& line3) {
  write_text_atomically(path, [&](std::ostream& out) { write_annp(out, net, line3); });
}

}  // namespace annsph::eos
