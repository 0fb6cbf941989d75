// The forward-speed part of a study, exact (one panel solve per distinct encounter frequency)
// against the encounter-frequency grid: each run in its own process (its own peak memory), the
// time of each stage, the panel solves and where the response stage's time went, and the largest
// RAO difference between the two (complex, of each response's peak amplitude at each speed).
// Run: build/bench/bench_forward_speed [STUDY]   (default bench/studies/swath_b_speeds.toml)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "seaload/core/progress.hpp"
#include "seaload/study/runner.hpp"
#include "seaload/study/study.hpp"

using namespace seaload;
namespace fs = std::filesystem;

namespace {

// Runs the study with the grid method in a child process; its wall time and peak memory.
std::pair<double, double> run_in_child(const fs::path& file, EncounterGridMethod method, const fs::path& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    Study st = load_study(file);
    st.encounter_grid.method = method;
    Progress::set_quiet(true);
    run_study(st, {out, {}});
    _exit(0);
  }
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("the study run failed");
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), usage.ru_maxrss / 1024.0};
}

// A report's RAO tables: (response, speed) -> (omega, heading) -> complex value.
using Raos = std::map<std::pair<std::string, double>, std::map<std::pair<double, double>, std::complex<double>>>;
Raos read_raos(const fs::path& report) {
  Raos out;
  for (const auto& entry : fs::directory_iterator(report / "raos")) {
    if (entry.path().extension() != ".csv") continue;
    std::ifstream in(entry.path());
    std::string line;
    std::getline(in, line);  // omega,heading_deg,speed_kn,amplitude,phase_deg
    while (std::getline(in, line)) {
      double w, h, v, a, p;
      char c;
      std::istringstream row(line);
      row >> w >> c >> h >> c >> v >> c >> a >> c >> p;
      out[{entry.path().stem().string(), v}][{w, h}] = std::polar(a, p * M_PI / 180);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path file = argc > 1 ? argv[1] : fs::path(SEALOAD_SOURCE_DIR) / "bench/studies/swath_b_speeds.toml";
  const fs::path dir = fs::temp_directory_path() / "seaload_bench_forward_speed";
  std::printf("%s\n\n%-13s %8s %8s | %7s %8s %8s %8s | %8s %8s %8s\n", file.string().c_str(), "method", "total_s", "peak_MiB",
              "solves", "panel_s", "interp_s", "eom_s", "hydro_s", "resp_s", "stats_s");
  for (EncounterGridMethod method : {EncounterGridMethod::exact, EncounterGridMethod::interpolated}) {
    const fs::path out = dir / enum_name(method);
    const auto [seconds, mib] = run_in_child(file, method, out);
    const nlohmann::json r = nlohmann::json::parse(std::ifstream(out / "summary.json"))["results"];
    const nlohmann::json& g = r["responses"]["encounter_grid"];
    const nlohmann::json& t = r["stage_seconds"];
    std::printf("%-13s %8.1f %8.0f | %7d %8.1f %8.2f %8.2f | %8.1f %8.1f %8.1f\n", enum_name(method).c_str(), seconds, mib,
                g["panel_solves"].get<int>(), g["seconds"]["panel_solves"].get<double>(), g["seconds"]["interpolation"].get<double>(),
                g["seconds"]["equations_of_motion"].get<double>(), t.value("hydrodynamics", 0.0), t.value("responses", 0.0),
                t.value("statistics", 0.0));
    if (method == EncounterGridMethod::interpolated)
      std::printf("grid: %zu nodes (%d of them the database's solves) for %d distinct encounter frequencies (%d waves), %d refinements, "
                  "%zu poles\n",
                  g["nodes_rad_s"].size(), g.value("database_nodes", 0), g["encounter_frequencies"].get<int>(), g["waves"].get<int>(),
                  g["refinements"].get<int>(), g["poles_rad_s"].size());
  }
  const Raos exact = read_raos(dir / "exact"), grid = read_raos(dir / "interpolated");
  std::tuple<double, std::string, double> worst{0, "", 0};
  for (const auto& [key, values] : exact) {
    if (key.second == 0) continue;
    double peak = 0, difference = 0;
    for (const auto& [point, value] : values) {
      peak = std::max(peak, std::abs(value));
      difference = std::max(difference, std::abs(value - grid.at(key).at(point)));
    }
    if (peak > 0 && difference / peak > std::get<0>(worst)) worst = {difference / peak, key.first, key.second};
  }
  std::printf("largest RAO difference, grid vs exact: %.4f %% of the peak (%s at %.4g kn)\n", 100 * std::get<0>(worst),
              std::get<1>(worst).c_str(), std::get<2>(worst));
}
