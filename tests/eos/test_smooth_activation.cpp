// The opt-in smooth hidden activation (model.md eq. (26s)) in every reader: scalar and batched
// values against an independent evaluation, input derivatives through the library (AnnEos) against
// finite differences, the parameter Jacobian against finite differences, and the file marker
// (round trip, old files unchanged, unknown marker refused with FILE:LINE).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "annsph/eos/ann_eos.hpp"
#include "annsph/eos/annp_format.hpp"
#include "test_nets.hpp"

using namespace annsph;
using namespace annsph::test;

namespace {
constexpr auto kSmooth = eos::HiddenActivation::kLeakySoftplus;

std::vector<std::vector<double>> states(const eos::AnnNet& net, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> x(net.inputs(), std::vector<double>(n));
  for (int i = 0; i < net.inputs(); ++i)
    for (int s = 0; s < n; ++s)
      x[i][s] = net.input_ranges()[i].min + net.input_ranges()[i].span() * ((rng() >> 11) * 0x1.0p-53);
  return x;
}

long line_count(const std::string& t) { return std::count(t.begin(), t.end(), '\n'); }
}  // namespace

TEST(SmoothActivation, NamesRoundTrip) {
  eos::HiddenActivation a{};
  for (auto h : {eos::HiddenActivation::kLeakyRelu, kSmooth}) {
    ASSERT_TRUE(eos::hidden_activation_from_name(eos::hidden_activation_name(h), a));
    EXPECT_EQ(a, h);
  }
  EXPECT_FALSE(eos::hidden_activation_from_name("softplus", a));
}

TEST(SmoothActivation, ScalarAndBatchedMatchIndependentEvaluation) {
  for (const std::vector<int>& sizes : {std::vector<int>{2, 16, 16, 16, 16, 3}, std::vector<int>{2, 5, 3},
                                        std::vector<int>{3, 7, 9, 2}}) {
    const auto net = random_eos_net(7, sizes, kSmooth);
    const int n = 300;
    const auto x = states(net, n, 3);
    const auto yb = evaluate_columns(net, x);
    double worst = 0, differs_from_leaky = 0;
    eos::AnnNet leaky = net;
    leaky.set_hidden_activation(eos::HiddenActivation::kLeakyRelu);
    for (int s = 0; s < n; ++s) {
      std::vector<double> xs(net.inputs()), ys(net.outputs()), yl(net.outputs());
      for (int i = 0; i < net.inputs(); ++i) xs[i] = x[i][s];
      net.evaluate(xs.data(), ys.data());
      leaky.evaluate(xs.data(), yl.data());
      const auto ref = reference_eval(net, xs);
      for (int o = 0; o < net.outputs(); ++o) {
        const double sc = net.output_ranges()[o].span();
        worst = std::max({worst, std::fabs(ys[o] - (double)ref[o]) / sc, std::fabs(yb[o][s] - (double)ref[o]) / sc});
        differs_from_leaky = std::max(differs_from_leaky, std::fabs(ys[o] - yl[o]) / sc);
      }
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(differs_from_leaky, 1e-3);  // the marker is not decoration: the function differs
  }
}

// dP/drho, dP/dE (and T, K) from AnnEos, scalar and batched, against central differences of the
// independent evaluation. No kinks: the tolerance is the finite difference's own error.
TEST(SmoothActivation, LibraryDerivativesMatchFiniteDifferences) {
  const eos::AnnEos eos(random_eos_net(11, {2, 16, 16, 16, 16, 3}, kSmooth));
  const int n = 130;
  const auto x = states(eos.net(), n, 5);
  std::vector<double> P(n), T(n), K(n), d[6];
  for (auto& v : d) v.assign(n, 0.0);
  eos::EosBatchOut out{P, T, K, {}, d[0], d[1], d[2], d[3], d[4], d[5]};
  eos.evaluate(x[0], x[1], out);
  for (int s = 0; s < n; ++s) {
    eos::EosDerivatives dd;
    const eos::EosState st = eos.evaluate(x[0][s], x[1][s], &dd);
    const double an[6] = {dd.dP_drho, dd.dP_dE, dd.dT_drho, dd.dT_dE, dd.dK_drho, dd.dK_dE};
    const double v[3] = {st.P, st.T, st.K}, vb[3] = {P[s], T[s], K[s]};
    for (int i = 0; i < 2; ++i) {
      const double h = 1e-5 * eos.net().input_ranges()[i].span();
      std::vector<double> xp = {x[0][s], x[1][s]}, xm = xp;
      xp[i] += h, xm[i] -= h;
      const auto fp = reference_eval(eos.net(), xp), fm = reference_eval(eos.net(), xm);
      for (int o = 0; o < 3; ++o) {
        const double fd = (double)((fp[o] - fm[o]) / (2 * h));
        const double sc = eos.net().output_ranges()[o].span() / eos.net().input_ranges()[i].span();
        EXPECT_NEAR(an[2 * o + i], fd, 1e-7 * sc) << "state " << s << " d y" << o << "/d x" << i;
        EXPECT_NEAR(d[2 * o + i][s], an[2 * o + i], 1e-12 * sc);
        EXPECT_NEAR(vb[o], v[o], 1e-12 * eos.net().output_ranges()[o].span());
      }
    }
  }
}

// The existing Jacobian test's pattern, with no kink to skip: every entry is checked.
TEST(SmoothActivation, ParameterJacobianMatchesFiniteDifferencesEverywhere) {
  for (const std::vector<int>& sizes : {std::vector<int>{2, 6, 5, 3}, std::vector<int>{2, 16, 16, 16, 16, 3}}) {
    const eos::AnnNet net = random_eos_net(11, sizes, kSmooth);
    const int n = 70, Q = net.jacobian_rows_per_state(), P = net.parameter_count();
    const auto x = states(net, n, 4);
    std::vector<std::vector<double>> y(3, std::vector<double>(n)), jac(6, std::vector<double>(n));
    const double* xp[2] = {x[0].data(), x[1].data()};
    double* yp[3];
    double* jp[6];
    for (int o = 0; o < 3; ++o) yp[o] = y[o].data();
    for (int k = 0; k < 6; ++k) jp[k] = jac[k].data();
    std::vector<double> G(static_cast<size_t>(n) * Q * P);
    net.parameter_jacobian(n, xp, yp, jp, G.data());
    const Eigen::VectorXd p0 = net.parameters();
    auto quantities = [&](const eos::AnnNet& m, const double* xs) {
      std::vector<double> q(Q);
      m.evaluate(xs, q.data(), q.data() + 3);
      return q;
    };
    long checked = 0;
    for (int s : {0, 33, 69}) {
      const double xs[2] = {x[0][s], x[1][s]};
      const std::vector<double> q0 = quantities(net, xs);
      for (int o = 0; o < 3; ++o) EXPECT_NEAR(y[o][s], q0[o], 1e-12 * net.output_ranges()[o].span());
      for (int k = 0; k < 6; ++k) EXPECT_NEAR(jac[k][s], q0[3 + k], 1e-9 * std::fabs(q0[3 + k]) + 1e-6);
      for (int p = 0; p < P; ++p) {
        const double h = 1e-5;
        eos::AnnNet np = net, nm = net;
        Eigen::VectorXd pp = p0, pm = p0;
        pp[p] += h, pm[p] -= h;
        np.set_parameters(pp), nm.set_parameters(pm);
        const std::vector<double> qp = quantities(np, xs), qm = quantities(nm, xs);
        for (int q = 0; q < Q; ++q) {
          const double fd = (qp[q] - qm[q]) / (2 * h);
          const double an = G[(static_cast<size_t>(s) * Q + q) * P + p];
          // tolerance: the central difference's truncation (h^2 f''') and rounding, relative
          // to the quantity's scale
          const int o = q < 3 ? q : (q - 3) / 2;
          const double scale =
              net.output_ranges()[o].span() / (q < 3 ? 1.0 : net.input_ranges()[(q - 3) % 2].span());
          EXPECT_NEAR(an, fd, 1e-5 * std::fabs(fd) + 1e-8 * scale)
              << "sizes " << sizes.size() << " state " << s << " quantity " << q << " parameter " << p;
          ++checked;
        }
      }
    }
    EXPECT_EQ(checked, 3L * P * Q);
  }
}

TEST(SmoothActivation, FileMarkerRoundTripIsBitExact) {
  const auto net = random_eos_net(3, {2, 16, 16, 16, 16, 3}, kSmooth);
  const std::string t = annp_text(net);
  // the marker is the last line, after the article's layout, and line 3 names the function
  EXPECT_NE(t.find("\nhidden_activation leaky_softplus\n"), std::string::npos);
  EXPECT_EQ(t.substr(t.size() - std::strlen("hidden_activation leaky_softplus\n")), "hidden_activation leaky_softplus\n");
  EXPECT_NE(t.find("leaky softplus"), std::string::npos);
  const auto back = annp_from_text(t);
  EXPECT_EQ(back.hidden_activation(), kSmooth);
  EXPECT_EQ(annp_text(back), t);
  const Eigen::VectorXd p1 = net.parameters(), p2 = back.parameters();
  for (int i = 0; i < p1.size(); ++i) EXPECT_EQ(std::memcmp(&p1[i], &p2[i], sizeof(double)), 0);

  // through the library's file path (AnnEos::load: what the C API, Python, Fortran and the solver use)
  const auto dir = temp_dir("smooth_marker");
  const std::string path = (dir / "smooth.ANNp").string();
  eos::write_annp_file(path, net);
  const eos::AnnEos loaded = eos::AnnEos::load(path);
  EXPECT_EQ(loaded.net().hidden_activation(), kSmooth);
  const double x[2] = {8500, 4e5};
  double y1[3], y2[3];
  net.evaluate(x, y1);
  loaded.net().evaluate(x, y2);
  for (int o = 0; o < 3; ++o) EXPECT_EQ(y1[o], y2[o]);
  std::filesystem::remove_all(dir);
}

TEST(SmoothActivation, FilesWithoutMarkerAreLeakyReluAndUnchanged) {
  const auto net = random_eos_net(3);
  const std::string t = annp_text(net);
  EXPECT_EQ(t.find("hidden_activation"), std::string::npos);  // the article's layout, nothing added
  EXPECT_NE(t.find(eos::kAnnpUnitsLine), std::string::npos);
  EXPECT_EQ(annp_from_text(t).hidden_activation(), eos::HiddenActivation::kLeakyRelu);
  // an explicit marker for the article's function reads the same net
  const auto marked = annp_from_text(t + "hidden_activation leaky_relu\n");
  EXPECT_EQ(marked.hidden_activation(), eos::HiddenActivation::kLeakyRelu);
  EXPECT_EQ(annp_text(marked), t);
  // blank lines around the marker are accepted
  EXPECT_EQ(annp_from_text(t + "\n  hidden_activation   leaky_softplus  \n\n").hidden_activation(), kSmooth);
}

TEST(SmoothActivation, BadMarkersNameFileAndLine) {
  const std::string t = annp_text(random_eos_net(3));
  const long last = line_count(t);
  auto expect_error = [](const std::string& text, long line, const std::string& what) {
    try {
      annp_from_text(text);
      FAIL() << "no error (expected line " << line << ", '" << what << "')";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("net.ANNp:" + std::to_string(line) + ":", 0), 0u) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  };
  expect_error(t + "hidden_activation swish\n", last + 1, "unknown hidden activation 'swish'");
  expect_error(t + "hidden_activation swish\n", last + 1, "known: leaky_relu, leaky_softplus");
  expect_error(t + "hidden_activation\n", last + 1, "expected 'hidden_activation NAME'");
  expect_error(t + "hidden_activation leaky_softplus extra\n", last + 1, "expected 'hidden_activation NAME'");
  expect_error(t + "hidden_activation leaky_softplus\nhidden_activation leaky_softplus\n", last + 2,
               "a second 'hidden_activation' line");
  expect_error(t + "activation leaky_softplus\n", last + 1, "unexpected content after the last min/max line");
}
