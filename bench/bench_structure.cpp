// Timings of the [structure] stage's parts on SWATH-B: ccx's free-free modes of the frame
// studies/swath_b_structure.inp (309 nodes, 112 elements, 10 distortion modes), their mapping onto
// the panels of the default study's 1600-panel hull, and a cut's modal section loads.
// Run: build/bench/bench_structure
#include <benchmark/benchmark.h>

#include <filesystem>

#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/operations.hpp"
#include "seaload/structure/calculix.hpp"

using namespace seaload;

namespace {

const std::filesystem::path deck = std::filesystem::path(SEALOAD_SOURCE_DIR) / "studies" / "swath_b_structure.inp";
const std::filesystem::path run = std::filesystem::temp_directory_path() / "seaload-bench-structure";

ModeRequest ten_modes() {
  ModeRequest r;
  r.distortion_modes = 10;
  return r;
}

const DryModes& frame() {
  static const DryModes modes = run_calculix_modes(deck, ten_modes(), run);
  return modes;
}

}  // namespace

static void CcxFreeFreeModes(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(run_calculix_modes(deck, ten_modes(), run));
  state.counters["modes"] = 16;
}
BENCHMARK(CcxFreeFreeModes)->Unit(benchmark::kMillisecond);

static void MapTenModesOntoThePanels(benchmark::State& state) {
  SwathParameters p;
  MeshDensity d;
  d.target_panels = 1600;
  const Mesh hull = expand_symmetry(generate_swath(p, d).mesh);
  std::vector<Vec3> centroids;
  for (const PanelGeometry& g : panel_geometries(hull, hull.faces)) centroids.push_back(g.centroid);
  const DryModes& s = frame();
  for (auto _ : state)
    for (size_t m = 6; m < s.modes.size(); ++m) benchmark::DoNotOptimize(mode_displacement_at(s, m, centroids, 7.32));
  state.counters["panels"] = static_cast<double>(centroids.size());
}
BENCHMARK(MapTenModesOntoThePanels)->Unit(benchmark::kMillisecond);

static void CentreplaneSectionLoads(benchmark::State& state) {
  const DryModes& s = frame();
  for (auto _ : state) benchmark::DoNotOptimize(modal_section_loads(s, {Vec3::Zero(), Vec3::UnitY()}, {}, Vec3(0, 0, 7.4)));
}
BENCHMARK(CentreplaneSectionLoads)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
