// The design products of a study timed: every stage's share of the run, the design stage's parts
// (short-term, long-term, contour-line, polars as summary.json gives them), each search's
// evaluations per second and its exact check, and the operability's sea states per second.
// Run: build/bench/bench_design [STUDY]   (default studies/swath_b.toml)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "seaload/core/progress.hpp"
#include "seaload/study/runner.hpp"
#include "seaload/study/study.hpp"

using namespace seaload;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  const fs::path file = argc > 1 ? argv[1] : fs::path(SEALOAD_SOURCE_DIR) / "studies/swath_b.toml";
  const fs::path out = fs::temp_directory_path() / "seaload_bench_design";
  Progress::set_quiet(true);
  const auto t0 = std::chrono::steady_clock::now();
  run_study(load_study(file), {out, {}});
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json r = nlohmann::json::parse(std::ifstream(out / "summary.json"))["results"];
  std::printf("%s: %.1f s end to end, no cache\n\n%-14s %8s %7s\n", file.string().c_str(), total, "stage", "s", "share");
  for (const auto& [stage, seconds] : r["stage_seconds"].items())
    std::printf("%-14s %8.1f %6.1f%%\n", stage.c_str(), seconds.get<double>(), 100 * seconds.get<double>() / total);
  if (r.contains("operability")) {
    const double seconds = r["stage_seconds"]["operability"];
    const int solved = r["operability"]["sea_states_solved"];
    std::printf("\noperability: %d sea states solved in %.1f s (%.0f per second), %zu speeds x %zu cells, %.4g %% operable\n", solved, seconds,
                solved / seconds, r["operability"]["by_speed"].size(), r["operability"]["cells"].size(), r["operability"]["percent"].get<double>());
  }
  if (r.contains("search"))
    for (const auto& s : r["search"])
      std::printf("\nsearch '%s': %d evaluations in %.1f s (%.1f per second), the exact check %.1f s; value %.6g, exact %.6g (%.2g relative)\n",
                  s["name"].get<std::string>().c_str(), s["evaluations"].get<int>(), s["seconds"]["search"].get<double>(),
                  s["evaluations_per_second"].get<double>(), s["seconds"]["exact_solve"].get<double>(), s["value"].get<double>(),
                  s["exact_value"].get<double>(), std::abs(s["value"].get<double>() / s["exact_value"].get<double>() - 1));
}
