// Time per frequency of the panel solver on the floating hemisphere (one heading plus six
// radiation problems, full mesh). Run: build/bench/bench_bem [panels ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/mesh/generators.hpp"

using namespace seaload;

int main(int argc, char** argv) {
  std::vector<int> sizes = {576, 1296};
  if (argc > 1) {
    sizes.clear();
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  }
  std::printf("%8s %12s\n", "panels", "s/frequency");
  for (int n : sizes) {
    MeshDensity d;
    d.target_panels = n;
    const Mesh m = generate_sphere({}, d);
    BemOptions o;
    o.headings_rad = {0.0};
    const auto t0 = std::chrono::steady_clock::now();
    const FrequencyResult r = solve_frequency(m, 3.0, o);
    const auto t1 = std::chrono::steady_clock::now();
    std::printf("%8zu %12.3f   (A33 = %.6g)\n", m.faces.size(), std::chrono::duration<double>(t1 - t0).count(), r.added_mass(2, 2));
  }
}
