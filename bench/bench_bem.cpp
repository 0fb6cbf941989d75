// Time per frequency of the panel solver on the floating hemisphere (one heading plus six
// radiation problems, no lid), on the full mesh and with both symmetry planes; the split into
// wave-term evaluation, assembly, factorisation and post-processing, the Rankine matrices (once
// per mesh), Green-function evaluations per second, and the memory estimate.
// Run: build/bench/bench_bem [panels ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/mesh/generators.hpp"

using namespace seaload;

int main(int argc, char** argv) {
  std::vector<int> sizes = {576, 1296, 2304};
  if (argc > 1) {
    sizes.clear();
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  }
  std::printf("%7s %5s %9s | %9s %9s %9s %9s %9s | %10s %9s\n", "panels", "subpb", "rankine_s", "wave_s", "assembly", "lu_s", "post_s",
              "total_s", "Mevals/s", "mem_MiB");
  for (int n : sizes) {
    MeshDensity d;
    d.target_panels = n;
    const Mesh m = generate_sphere({}, d);
    for (bool symmetric : {false, true}) {
      BemOptions o;
      o.headings_rad = {0.0};
      o.remove_irregular_frequencies = false;
      o.use_symmetry = symmetric;
      const auto t0 = std::chrono::steady_clock::now();
      const BemSolver solver(m, o);
      const double rankine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const FrequencyResult r = solver.solve(3.0);
      const SolveTiming& t = r.timing;
      const double total = t.wave_term + t.assembly + t.factorization + t.post_processing;
      std::printf("%7zu %5d %9.3f | %9.3f %9.3f %9.3f %9.3f %9.3f | %10.1f %9.0f   A33 = %.6g\n", m.faces.size(),
                  solver.symmetry_subproblems(), rankine, t.wave_term, t.assembly, t.factorization, t.post_processing, total,
                  t.green_evaluations / t.wave_term / 1e6, solver.memory_estimate_bytes() / (1024.0 * 1024), r.added_mass(2, 2));
    }
  }
}
