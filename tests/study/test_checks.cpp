// [[checks]]: paths into the results, the conditions' evaluation, and what a run does with them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/study/runner.hpp"
#include "study/result_path.hpp"
#include "test_util.hpp"

using namespace seaload;
using detail::resolve_result_path;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* cylinder = R"(seaload_study = 1
name = "cyl"
[vessel]
name = "cylinder"
[vessel.generator]
shape = "cylinder"
radius = 5.0
draft = 10.0
panels = 400
)";

}  // namespace

TEST(ResultPath, ChoosesEntriesAndReachesEveryNumberOfAList) {
  const auto r = nlohmann::json::parse(R"({"a": {"b": 2}, "d": {"11.6 kn": 4},
    "rows": [{"r": "x", "v": 1, "h": 0, "unit": "m"}, {"r": "x", "v": 3, "h": 180.0, "unit": "m"}, {"r": "y", "v": 5, "h": 180}]})");
  auto values = [&](const std::string& path) { return resolve_result_path(r, path).values; };
  EXPECT_EQ(values("a.b"), std::vector<Real>({2}));
  EXPECT_EQ(values("rows[r=x].v"), std::vector<Real>({1, 3}));
  EXPECT_EQ(values("rows[r = x][h=180].v"), std::vector<Real>({3}));
  EXPECT_EQ(values("rows[r=\"y\"].v"), std::vector<Real>({5}));
  EXPECT_EQ(values("rows.v"), std::vector<Real>({1, 3, 5}));
  EXPECT_EQ(values("rows[2].v"), std::vector<Real>({5}));
  EXPECT_EQ(values("d.\"11.6 kn\""), std::vector<Real>({4}));
  EXPECT_EQ(resolve_result_path(r, "rows[r=x].v").unit, "m");  // every table holding v says so
  EXPECT_EQ(resolve_result_path(r, "rows.v").unit, "");        // not the third
  EXPECT_NE(message_of([&] { resolve_result_path(r, "a.c"); }).find("results.a has no 'c' (it has: b)"), std::string::npos);
  EXPECT_NE(message_of([&] { resolve_result_path(r, "rows[r=z].v"); }).find("no entry of results.rows has r = z"), std::string::npos);
  EXPECT_NE(message_of([&] { resolve_result_path(r, "rows[r=x].r"); }).find("not a number"), std::string::npos);
  EXPECT_NE(message_of([&] { resolve_result_path(r, "rows[7].v"); }).find("has 3 entries"), std::string::npos);
  for (const char* bad : {"", "a..b", "a.", "a[", "a[x]", "a[=1]", "a]b", "\"a", "a[12345678901234567890]"})
    EXPECT_THROW(detail::parse_result_path(bad), InputError) << bad;
}

TEST(Checks, PassAndFailWithTheirMarginsAndTheReportIsWritten) {
  test::TempDir dir;
  test::write_text(dir / "cyl.toml", std::string(cylinder) + R"(
[[checks]]
name = "displacement"
result = "hydrostatics.volume"
above = 700.0

[[checks]]
name = "draft of a small boat"
result = "hydrostatics.volume"
below = 100.0
)");
  const RunSummary r = run_study(load_study(dir / "cyl.toml"), {dir / "out", {}});
  EXPECT_EQ(r.checks, 2);
  EXPECT_EQ(r.failed_checks, 1);
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  const auto& checks = summary["results"]["checks"];
  const Real volume = summary["results"]["hydrostatics"]["volume"];
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_TRUE(checks[0]["pass"].get<bool>());
  EXPECT_NEAR(checks[0]["margin"].get<Real>(), (volume - 700) / 700, 1e-12);
  EXPECT_FALSE(checks[1]["pass"].get<bool>());
  EXPECT_NEAR(checks[1]["margin"].get<Real>(), (100 - volume) / 100, 1e-12);
  EXPECT_EQ(checks[1]["governing_value"].get<Real>(), volume);
  EXPECT_NE(read_file(dir / "out" / "checks.csv").find("\"draft of a small boat\",\"hydrostatics.volume\",1,"), std::string::npos);
  EXPECT_NE(read_file(dir / "out" / "index.html").find("FAIL"), std::string::npos);
  EXPECT_EQ(summary["settings"]["checks"][1]["below"], 100.0);
}

TEST(Checks, AResultPathNotInTheResultsFailsTheRunNamingTheCheck) {
  test::TempDir dir;
  test::write_text(dir / "cyl.toml", std::string(cylinder) + R"(
[[checks]]
name = "volume"
result = "hydrostatics.volum"
above = 1.0
)");
  const Study s = load_study(dir / "cyl.toml");
  const std::string m = message_of([&] { run_study(s, {dir / "out", {}}); });
  EXPECT_NE(m.find("cyl.toml:11"), std::string::npos) << m;
  EXPECT_NE(m.find("check 'volume'"), std::string::npos) << m;
  EXPECT_NE(m.find("results.hydrostatics has no 'volum'"), std::string::npos) << m;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Checks, StudyFileErrors) {
  test::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name = \"v\"\nresult = \"hydrostatics.volume\"\n", "exactly one of 'below' and 'above'"},
      {"name = \"v\"\nresult = \"hydrostatics.volume\"\nbelow = 1.0\nabove = 0.0\n", "exactly one of 'below' and 'above'"},
      {"result = \"hydrostatics.volume\"\nbelow = 1.0\n", "must name the check"},
      {"name = \"v\"\nresult = \"hydrostatics..volume\"\nbelow = 1.0\n", "an empty key"},
      {"name = \"v\"\nresult = \"a\"\nbelow = 1.0\nlimit = 2.0\n", "limit"},
  };
  for (const auto& [body, expected] : cases) {
    test::write_text(dir / "c.toml", std::string(cylinder) + "\n[[checks]]\n" + body);
    const std::string m = message_of([&] { load_study(dir / "c.toml"); });
    EXPECT_NE(m.find(expected), std::string::npos) << body << " -> " << m;
  }
  test::write_text(dir / "c.toml", std::string(cylinder) +
                                       "\n[[checks]]\nname = \"v\"\nresult = \"a\"\nbelow = 1.0\n[[checks]]\nname = \"v\"\nresult = \"b\"\nbelow = 1.0\n");
  EXPECT_NE(message_of([&] { load_study(dir / "c.toml"); }).find("names another check too"), std::string::npos);
}
