#include <gtest/gtest.h>

#include "seaload/environment/scatter.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(Scatter, IacsNorthAtlanticMarginalsMatchThePublishedOnes) {
  const ScatterDiagram d = read_scatter_diagram(std::string(SEALOAD_TEST_DATA) + "/iacs_rec34_north_atlantic.csv");
  EXPECT_EQ(d.period_kind, PeriodKind::zero_crossing);
  EXPECT_EQ(d.hs.size(), 17u);
  EXPECT_EQ(d.period.size(), 18u);
  EXPECT_NEAR(d.total(), 99999.8, 0.05);  // as the file's header says
  // Row sums round to the published Hs marginals (IACS Rec. 34 Table 1).
  const Real published[] = {3050, 22575, 23810, 19128, 13289, 8328, 4806, 2586, 1309, 626, 285, 124, 51, 21, 8, 3, 1};
  const auto p = d.hs_marginal();
  for (size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(p[i] * d.total(), published[i], 0.51) << "Hs " << d.hs[i];
  EXPECT_EQ(d.duration_hours, 3.0);
  // The mean period of all wave cycles is below the mean of the sea states' periods (harmonic vs arithmetic mean).
  EXPECT_LT(d.cycle_mean_period(), d.mean_period());
  // Mean Tz from the published column sums (file header): sum n_j T_j / sum n_j.
  const Real columns[] = {0, 0, 1, 165, 2091, 9280, 19922, 24879, 20870, 12898, 6245, 2479, 837, 247, 66, 16, 3, 1};
  Real n = 0, nt = 0;
  for (int j = 0; j < 18; ++j) n += columns[j], nt += columns[j] * (1.5 + j);
  EXPECT_NEAR(d.mean_period(), nt / n, 1e-3);
  const auto e = d.hs_edges();
  EXPECT_EQ(e.front(), 0.0);
  EXPECT_EQ(e[1], 1.0);
}

TEST(Scatter, BadInputNamesFileAndLine) {
  test::TempDir dir;
  const std::string head = "# source: test\n# duration_hours: 1\nHs_m\\Tz_s,5.5,6.5\n";
  auto expect_error = [&](const std::string& name, const std::string& text, std::initializer_list<std::string> parts) {
    test::write_text(dir / name, text);
    test::expect_input_error([&] { read_scatter_diagram(dir / name); }, parts);
  };
  expect_error("ragged.csv", head + "0.5,1,2\n1.5,3\n", {"ragged.csv:5", "1 counts", "2 period classes"});
  expect_error("negative.csv", head + "0.5,1,-2\n", {"negative.csv:4", "negative count -2"});
  expect_error("text.csv", head + "0.5,1,many\n", {"text.csv:4", "not a number", "'many'"});
  expect_error("noheader.csv", "0.5,1,2\n", {"noheader.csv:1", "expected the header"});
  expect_error("hs.csv", head + "-0.5,1,2\n", {"hs.csv:4", "Hs class mid-points must be positive"});
  expect_error("t.csv", "Hs_m\\Tz_s,0,6.5\n0.5,1,2\n", {"t.csv:1", "period class mid-points must be positive"});
  test::write_text(dir / "ok.csv", head + "0.5,1,2\n1.5,3,4\n");
  const ScatterDiagram d = read_scatter_diagram(dir / "ok.csv");
  EXPECT_EQ(d.source, "test");
  EXPECT_EQ(d.duration_hours, 1.0);
  EXPECT_EQ(d.counts(1, 0), 3.0);
}
