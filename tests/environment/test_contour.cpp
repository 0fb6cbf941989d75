// Environmental contours against the published 25-year, 3-hour contours of the Vanem &
// Bitner-Gregersen (2012) model (Haselsteiner et al. 2017), and IFORM's closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/core/numerics.hpp"
#include "seaload/environment/contour.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(Contour, ReproducesThePublishedVanemBitnerGregersenContours) {
  const JointModel m = predefined_joint_model("vbg2012");
  struct Published {
    ContourMethod method;
    Real max_hs, max_t;
  };
  for (const Published& p : {Published{ContourMethod::iform, 15.23, 13.96}, Published{ContourMethod::isorm, 17.4, 14.9},
                             Published{ContourMethod::highest_density, 16.79, 14.64}}) {
    const EnvironmentalContour c = environmental_contour(m, 25, 3, p.method);
    EXPECT_NEAR(c.max_hs / p.max_hs, 1.0, 0.005);
    EXPECT_NEAR(c.max_t / p.max_t, 1.0, 0.005);
    EXPECT_EQ(c.points.size(), 360u);
  }
}

TEST(Contour, IformClosedFormAndReturnPeriodOrder) {
  const JointModel m = predefined_joint_model("dnv-north-atlantic");
  const Real years = 100, hours = 3;
  const EnvironmentalContour c = environmental_contour(m, years, hours, ContourMethod::iform);
  // p = 3 h / 100 years; beta = Phi^-1(1 - p); max Hs = F^-1(Phi(beta)) at u2 = 0.
  const Real p = hours / (years * 365.25 * 24);
  const Real beta = -normal_quantile(p);
  EXPECT_NEAR(c.beta, beta, 1e-9);
  const Real h = m.gamma + m.alpha * std::pow(-std::log(p), 1 / m.beta);
  EXPECT_NEAR(c.max_hs, h, 1e-6 * h);
  EXPECT_NEAR(c.t_at_max_hs, std::exp(m.log_t_mean(h)), 1e-3);
  // Every contour point lies at distance beta in standard normal space.
  for (const auto& [hs, t] : c.points) {
    const Real u1 = normal_quantile(m.hs_cdf(hs)), u2 = (std::log(t) - m.log_t_mean(hs)) / m.log_t_sd(hs);
    if (std::abs(u1) < 5) {
      EXPECT_NEAR(std::hypot(u1, u2), beta, 1e-5);
    }
  }
  EXPECT_GT(environmental_contour(m, 100, 3, ContourMethod::iform).max_hs, environmental_contour(m, 1, 3, ContourMethod::iform).max_hs);
  test::expect_input_error([&] { environmental_contour(m, 1e-4, 3, ContourMethod::iform); }, {"longer than the sea-state duration"});
  test::expect_input_error([] { predefined_joint_model("mars"); }, {"unknown joint model 'mars'", "vbg2012"});
}

TEST(Contour, PredefinedDnvNorthAtlanticModelAgreesWithTheIacsTable) {
  // The DNV North Atlantic model was fitted to the same Global Wave Statistics data as IACS Rec. 34:
  // its Hs marginal should hold the table's class probabilities to within a few percent of the total.
  const JointModel m = predefined_joint_model("dnv-north-atlantic");
  const ScatterDiagram d = read_scatter_diagram(std::string(SEALOAD_TEST_DATA) + "/iacs_rec34_north_atlantic.csv");
  const auto e = d.hs_edges();
  const auto p = d.hs_marginal();
  for (size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(m.hs_cdf(e[i + 1]) - m.hs_cdf(e[i]), p[i], 0.03) << "Hs " << d.hs[i];
}
