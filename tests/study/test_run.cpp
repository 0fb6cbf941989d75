// `run_study` writes a complete report folder, or nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "seaload/core/files.hpp"
#include "seaload/study/runner.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(RunStudy, WritesTheReportFolderWithHashesAndResults) {
  test::TempDir dir;
  test::write_text(dir / "cyl.toml", R"(seaload_study = 1
name = "cyl"
description = "vertical cylinder"
[vessel]
name = "<b>&"
[vessel.generator]
shape = "cylinder"
radius = 5.0
draft = 10.0
panels = 800
lid = true
[vessel.mass]
cog = [0.0, 0.0, -6.0]
)");
  const Study s = load_study(dir / "cyl.toml");
  const RunSummary r = run_study(s, {dir / "out", {}});
  for (const char* f : {"summary.json", "hydrostatics.csv", "mesh.png", "mesh.vtk", "index.html"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / f)) << f;
  EXPECT_EQ(dir.entries(), 2);  // the study and the report: no temporary folder left
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["inputs"][0]["sha256"], sha256_of_file(dir / "cyl.toml"));
  EXPECT_EQ(summary["settings"]["vessel"]["generator"]["radius"], 5.0);
  const Real V = summary["results"]["hydrostatics"]["volume"];
  EXPECT_NEAR(V / (pi * 25 * 10), 1.0, 0.01);
  // Mass from displacement: no imbalance; GM = KB + BM - KG = 5 + (pi 5^4/4)/V - 4.
  EXPECT_NEAR(summary["results"]["stability"]["mass_imbalance"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(summary["results"]["stability"]["gm_transverse"].get<double>(), 5 + 0.625 - 4, 0.02);
  EXPECT_TRUE(summary["results"]["mesh"]["symmetry"]["about_y0"]);
  EXPECT_NE(read_file(dir / "out" / "hydrostatics.csv").find("gm_transverse,"), std::string::npos);
  const std::string png = read_file(dir / "out" / "mesh.png", true);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(read_file(dir / "out" / "index.html").find("<img src=\"mesh.png\""), std::string::npos);
  EXPECT_EQ(r.panels, summary["results"]["mesh"]["panels"].get<int>());
  // The page shows the vessel's name literally and units as the page writes them, not as the plots do.
  const std::string page = read_file(dir / "out" / "index.html");
  EXPECT_NE(page.find("<h1>&lt;b&gt;&amp; — cyl</h1>"), std::string::npos);
  EXPECT_EQ(page.find("<b>&"), std::string::npos);
  EXPECT_NE(page.find("<td>m³</td>"), std::string::npos);
  EXPECT_EQ(page.find("#u"), std::string::npos);
}

TEST(RunStudy, FailingStudyLeavesNoReport) {
  test::TempDir dir;
  test::write_text(dir / "bad.toml", R"(seaload_study = 1
name = "bad"
[vessel]
[vessel.generator]
shape = "swath"
target_displacement = 1e6
panels = 800
)");
  const Study s = load_study(dir / "bad.toml");
  test::expect_input_error([&] { run_study(s, {dir / "out", {}}); }, {"cannot be met"});
  EXPECT_EQ(dir.entries(), 1);
}
