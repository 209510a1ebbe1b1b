#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "annsph/eos/annp_format.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {
// Replaces line `n` (1-based) of `t`.
std::string with_line(const std::string& t, int n, const std::string& repl) {
  std::istringstream in(t);
  std::ostringstream out;
  std::string l;
  for (int i = 1; std::getline(in, l); ++i) out << (i == n ? repl : l) << '\n';
  return out.str();
}
std::string first_lines(const std::string& t, int n) {
  std::istringstream in(t);
  std::ostringstream out;
  std::string l;
  for (int i = 1; i <= n && std::getline(in, l); ++i) out << l << '\n';
  return out.str();
}
// Expects an InputError whose message starts with "net.ANNp:LINE:" and contains `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  try {
    annp_from_text(text);
    FAIL() << "no error for a malformed file (expected line " << line << ")";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("net.ANNp:" + std::to_string(line) + ":", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}
}  // namespace

TEST(AnnpFormat, RoundTripIsBitExact) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto net = random_eos_net(seed);
    const std::string t1 = annp_text(net);
    const auto back = annp_from_text(t1);
    EXPECT_EQ(annp_text(back), t1);
    const Eigen::VectorXd p1 = net.parameters(), p2 = back.parameters();
    ASSERT_EQ(p1.size(), p2.size());
    for (int i = 0; i < p1.size(); ++i) EXPECT_EQ(std::memcmp(&p1[i], &p2[i], sizeof(double)), 0);
    for (int i = 0; i < 2; ++i) EXPECT_EQ(net.input_ranges()[i].max, back.input_ranges()[i].max);
  }
}

TEST(AnnpFormat, LayoutFollowsAppendixB) {
  const auto net = random_eos_net(1);
  const std::string t = annp_text(net);
  std::istringstream in(t);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  EXPECT_EQ(lines[0], "6");
  EXPECT_EQ(lines[1], "2 16 16 16 16 3");
  EXPECT_NE(lines[2].find("kg/m^3"), std::string::npos);  // units on line 3
  // weights: 16 lines of 2, blank, 3 x (16 lines of 16, blank), 3 lines of 16, blank
  const int wlines = 16 + 1 + 3 * 17 + 3 + 1;
  EXPECT_TRUE(lines[3 + 16].empty());
  EXPECT_TRUE(lines[3 + wlines - 1].empty());
  const std::string bias_label = lines[3 + wlines];
  EXPECT_NE(bias_label.find("biases"), std::string::npos);
  // 5 bias lines each followed by a blank, then label, then 5 min/max lines
  EXPECT_NE(lines[3 + wlines + 1 + 10].find("min max"), std::string::npos);
  EXPECT_EQ(lines.size(), static_cast<size_t>(3 + wlines + 1 + 10 + 1 + 5));
}

TEST(AnnpFormat, ReaderAcceptsOtherLayouts) {
  const auto net = random_eos_net(4, {2, 3, 2, 3});
  std::string t = annp_text(net);
  // biases one per line, tabs, CRLF, separator lines that are blank instead of labels
  std::ostringstream alt;
  alt << "4\r\n2\t3 2 3\r\nno units here\r\n";
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < net.weights(j).rows(); ++k) {
      for (int m = 0; m < net.weights(j).cols(); ++m) alt << (m ? "\t" : "  ") << fmt_double(net.weights(j)(k, m));
      alt << "\r\n";
    }
    alt << "\r\n";
  }
  alt << "\r\n";  // the "not read" line is blank
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < net.biases(j).size(); ++k) alt << fmt_double(net.biases(j)[k]) << "\r\n";
    alt << "\r\n";
  }
  alt << "MIN MAX\r\n";
  for (const auto* rs : {&net.input_ranges(), &net.output_ranges()})
    for (const auto& r : *rs) alt << fmt_double(r.min) << "   " << fmt_double(r.max) << "\r\n";
  const auto back = annp_from_text(alt.str());
  EXPECT_EQ(back.parameters(), net.parameters());
  EXPECT_EQ(back.output_ranges()[2].min, net.output_ranges()[2].min);
}

TEST(AnnpFormat, MalformedFilesNameTheLine) {
  const std::string t = annp_text(random_eos_net(5, {2, 3, 3}));
  // lines: 1 L, 2 sizes, 3 text, 4-6 weights L2, 7 blank, 8-10 weights L3, 11 blank, 12 label,
  //        13 biases L2, 14 blank, 15 biases L3, 16 blank, 17 label, 18-22 min max
  expect_error(with_line(t, 1, "three"), 1, "number of layers");
  expect_error(with_line(t, 2, "2 3"), 2, "expected 3 layer sizes");
  expect_error(with_line(t, 5, "0.1 0.2 0.3"), 5, "expected 2 values");
  expect_error(with_line(t, 9, "0.1 abc 0.3"), 9, "found 'abc'");
  expect_error(with_line(t, 9, "0.1 nan 0.3"), 9, "finite");
  expect_error(with_line(t, 13, "1 2 3 4"), 13, "biases of layer 2");
  expect_error(with_line(t, 19, "5 5"), 19, "min < max");
  expect_error(with_line(t, 20, "9 1"), 20, "min < max");
  expect_error(with_line(t, 21, "1e10"), 21, "two values");
  expect_error(first_lines(t, 9), 10, "end of file");
  expect_error(first_lines(t, 20), 21, "end of file");
  expect_error(t + "1 2\n", 23, "unexpected content");
  expect_error("", 1, "end of file");
}

TEST(AnnpFormat, FileWriteIsAtomicAndFileErrorsNameThePath) {
  const auto dir = temp_dir("annp");
  const std::string path = (dir / "Cu.EOS.ANNp").string();
  const auto net = random_eos_net(6);
  eos::write_annp_file(path, net);
  EXPECT_EQ(eos::read_annp_file(path).parameters(), net.parameters());
  EXPECT_THROW(eos::write_annp_file(path, net, "two\nlines"), InputError);
  EXPECT_EQ(eos::read_annp_file(path).parameters(), net.parameters());  // old file intact
  try {
    eos::read_annp_file((dir / "missing").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
}
