// The translating-pulsating solve's cost per encounter frequency on SWATH-B (the default hull,
// `seaload mesh generate swath --panels 800`: 796 panels) at 5.8 and 11.6 kn against the
// zero-speed solve of the same mesh in the same run (the study's: potential formulation, lid,
// both symmetry planes). The translating-pulsating solve as a study makes it: source formulation,
// no lid, the centreplane symmetry only, uniform-stream m-terms; the radiation problems and the
// waves met in head and bow-quartering seas at wave frequencies 0.6 and 0.9 rad/s. Prints each
// solve's table nodes and the time of its table and panel integrals, its factorisation and the
// rest, and the ratio to the zero-speed solve (wall-clock, best of two for the latter).
// Run: build/bench/bench_translating_pulsating_swath [--panels N]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "seaload/bem/solver.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/forward_speed.hpp"

using namespace seaload;

namespace {
double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each line as it is measured
  int panels = 800;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--panels")) panels = std::atoi(argv[i + 1]);
  const Mesh mesh = generate_swath(SwathParameters{}, {panels, 0}).mesh;
  BemOptions zero;
  const BemSolver zero_speed(mesh, zero);
  BemOptions speed;
  speed.formulation = BemFormulation::source;
  speed.remove_irregular_frequencies = false;
  speed.use_fore_aft_symmetry = false;
  const BemSolver at_speed(mesh, speed);
  const Real g = speed.water.gravity, knot = 1852.0 / 3600;
  std::printf("SWATH-B %zu panels; translating-pulsating: %d unknowns x %d sub-problems\n", mesh.faces.size(), at_speed.unknowns_per_subproblem(),
              at_speed.symmetry_subproblems());
  std::printf("%5s %6s %8s | %8s %8s %8s %8s %8s | %8s %6s\n", "kn", "w0", "w_e", "nodes", "table s", "LU s", "rest s", "total s", "U=0 s", "ratio");
  for (Real knots : {5.8, 11.6})
    for (Real omega0 : {0.6, 0.9}) {
      const Real U = knots * knot;
      std::vector<IncidentWave> waves;
      Real omega_e = 0;
      for (Real heading : {180.0, 135.0}) {
        const Encounter e = encounter(omega0, heading * pi / 180, U, g, speed.water.depth);
        if (heading == 180.0) omega_e = e.solve_omega;
        if (std::abs(e.solve_omega - omega_e) < 1e-12) waves.push_back(e.wave);  // head seas' frequency only
      }
      double zero_seconds = 1e300;
      for (int repeat = 0; repeat < 2; ++repeat) {
        const auto t0 = std::chrono::steady_clock::now();
        zero_speed.solve(omega_e, waves);
        zero_seconds = std::min(zero_seconds, seconds(t0));
      }
      const auto t0 = std::chrono::steady_clock::now();
      const FrequencyResult r = at_speed.solve_translating_pulsating(omega_e, U, waves, BemSolver::SteadyFlow::uniform_stream);
      const double total = seconds(t0);
      std::printf("%5.1f %6.2f %8.4f | %8lld %8.2f %8.2f %8.2f %8.2f | %8.3f %6.1f\n", knots, omega0, omega_e, r.timing.green_evaluations, r.timing.wave_term,
                  r.timing.factorization, total - r.timing.wave_term - r.timing.factorization, total, zero_seconds, total / zero_seconds);
    }
}
