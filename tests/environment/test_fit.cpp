// Joint-model fitting: data generated from known parameters are fitted back to them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "seaload/environment/joint_model.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {
Real phi(Real x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
}  // namespace

TEST(JointModelFit, RecoversTheModelBehindAnExpectedScatterDiagram) {
  // A scatter diagram of expected counts (no sampling noise) from the VBG 2012 model, 0.5 m by
  // 0.5 s classes; cell probabilities by 200-point midpoint sums over Hs (independent of the fit).
  const JointModel truth = predefined_joint_model("vbg2012");
  ScatterDiagram d;
  d.period_kind = PeriodKind::zero_crossing;
  for (int i = 0; i < 40; ++i) d.hs.push_back(0.25 + 0.5 * i);
  for (int j = 0; j < 48; ++j) d.period.push_back(1.25 + 0.5 * j);
  d.counts = Eigen::MatrixXd::Zero(40, 48);
  const Real N = 1e6;
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 200; ++k) {
      const Real dh = 0.5 / 200, h = 0.5 * i + (k + 0.5) * dh;
      const Real w = truth.hs_pdf(h) * dh, mu = truth.log_t_mean(h), s = truth.log_t_sd(h);
      for (int j = 0; j < 48; ++j)
        d.counts(i, j) += N * w * (phi((std::log(d.period[j] + 0.25) - mu) / s) - phi((std::log(d.period[j] - 0.25) - mu) / s));
    }
  d.file = "generated";
  const JointModelFit fit = fit_joint_model(d);
  const JointModel& m = fit.model;
  // Expected counts maximise the expected binned likelihood at the true parameters (Gibbs'
  // inequality), so the Weibull comes back to the accuracy of the cell sums and the optimiser.
  EXPECT_NEAR(m.alpha / truth.alpha, 1.0, 1e-3);
  EXPECT_NEAR(m.beta / truth.beta, 1.0, 1e-3);
  EXPECT_NEAR(m.gamma, truth.gamma, 2e-3);
  // The conditional curves are fitted to per-class estimates; mixing Hs within a 0.5 m class
  // shifts them by about (d mu/dh * 0.5 m)^2 / 12 in variance, below 1e-3 here: 0.01 in ln T.
  for (Real h : {1.0, 2.0, 4.0, 6.0, 9.0, 12.0}) {
    EXPECT_NEAR(m.log_t_mean(h), truth.log_t_mean(h), 0.01) << "Hs " << h;
    EXPECT_NEAR(m.log_t_sd(h), truth.log_t_sd(h), 0.01) << "Hs " << h;
  }
  EXPECT_GT(fit.chi_square_cells, 100);
  // Sampled data from a fitting model give about 1 per cell; expected counts must do better.
  EXPECT_LT(fit.chi_square / fit.chi_square_cells, 1.0);
}

TEST(JointModelFit, RecoversTheModelBehindASampledSeries) {
  const JointModel truth = predefined_joint_model("vbg2012");
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(0, 1);
  std::normal_distribution<Real> z(0, 1);
  std::vector<Real> hs, tz;
  for (int k = 0; k < 20000; ++k) {
    const Real h = truth.hs_quantile(u(rng));
    hs.push_back(h);
    tz.push_back(std::exp(truth.log_t_mean(h) + truth.log_t_sd(h) * z(rng)));
  }
  const JointModel m = fit_joint_model(hs, tz, PeriodKind::zero_crossing).model;
  // Maximum-likelihood standard errors for 20 000 samples are about 1 % on alpha and beta.
  EXPECT_NEAR(m.alpha / truth.alpha, 1.0, 0.04);
  EXPECT_NEAR(m.beta / truth.beta, 1.0, 0.04);
  for (Real h : {1.0, 2.0, 4.0, 6.0}) EXPECT_NEAR(m.log_t_mean(h), truth.log_t_mean(h), 0.02) << "Hs " << h;
}

TEST(JointModelFit, ModelFilesRoundTripAndRejectBadKeys) {
  test::TempDir dir;
  const JointModel m = predefined_joint_model("dnv-world-wide");
  {
    std::ofstream out(dir / "m.toml");
    write_joint_model(m, out, "test model");
  }
  const JointModel back = read_joint_model(dir / "m.toml");
  EXPECT_DOUBLE_EQ(back.alpha, m.alpha);
  EXPECT_DOUBLE_EQ(back.b2, m.b2);
  test::write_text(dir / "bad.toml", "name = \"x\"\n[hs]\nalpha = 1\nbeta = 1\ngamma = 0\nscale = 2\n[log_period]\na0 = 1\na1 = 1\na2 = 1\nb0 = 0.1\nb1 = 0\nb2 = 0\n");
  test::expect_input_error([&] { read_joint_model(dir / "bad.toml"); }, {"bad.toml:6:", "unknown key 'scale'", "alpha, beta, gamma"});
  test::write_text(dir / "neg.toml", "[hs]\nalpha = -1\nbeta = 1\ngamma = 0\n[log_period]\na0 = 1\na1 = 1\na2 = 1\nb0 = 0.1\nb1 = 0\nb2 = 0\n");
  test::expect_input_error([&] { read_joint_model(dir / "neg.toml"); }, {"neg.toml", "alpha"});
}

TEST(JointModelFit, ShippedScatterDiagramsGiveTheDnvWeibullParameters) {
  // DNV-RP-C205 fitted its North Atlantic and world-wide Hs-Tz models to these same Global Wave
  // Statistics tables: fitting the tables again must land close to the published Weibull
  // parameters (a check of both the fit and the predefined values).
  for (const auto& [file, model] : {std::pair{"iacs_rec34_north_atlantic.csv", "dnv-north-atlantic"},
                                    std::pair{"dnv_worldwide_scatter.csv", "dnv-world-wide"}}) {
    const JointModel fitted = fit_joint_model(read_scatter_diagram(std::string(SEALOAD_TEST_DATA) + "/" + file)).model;
    const JointModel dnv = predefined_joint_model(model);
    EXPECT_NEAR(fitted.alpha / dnv.alpha, 1.0, 0.04) << file;
    EXPECT_NEAR(fitted.beta / dnv.beta, 1.0, 0.03) << file;
    EXPECT_NEAR(fitted.gamma, dnv.gamma, 0.1) << file;
    for (Real h : {1.0, 3.0, 6.0}) EXPECT_NEAR(fitted.log_t_mean(h), dnv.log_t_mean(h), 0.05) << file << " Hs " << h;
  }
}
