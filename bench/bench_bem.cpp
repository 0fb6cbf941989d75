// Time per frequency (steady state, the third of a run) of the panel solver on the floating hemisphere (one heading plus six
// radiation problems, no lid), on the full mesh and with both symmetry planes; the split into
// wave-term evaluation, assembly, factorisation and post-processing, the Rankine matrices (once
// per mesh), Green-function evaluations per second, and the memory estimate.
// Run: build/bench/bench_bem [--flat-panels] [panels ...]
#include <sys/resource.h>

#include <chrono>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/mesh/generators.hpp"

using namespace seaload;

extern "C" void zgemm_(const char*, const char*, const int*, const int*, const int*, const std::complex<double>*,
                       const std::complex<double>*, const int*, const std::complex<double>*, const int*,
                       const std::complex<double>*, std::complex<double>*, const int*);

namespace {

// The machine's complex matrix-multiply rate (LAPACK's zgemm, the second of two calls), GFLOP/s.
double zgemm_rate(int n) {
  const Eigen::MatrixXcd a = Eigen::MatrixXcd::Random(n, n), b = Eigen::MatrixXcd::Random(n, n);
  Eigen::MatrixXcd c(n, n);
  const std::complex<double> one(1), zero(0);
  double seconds = 0;
  for (int k = 0; k < 2; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    zgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return 8.0 * n * n * static_cast<double>(n) / seconds / 1e9;
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {576, 1296, 2304, 4096};
  bool flat_panels = false;  // --flat-panels: BemOptions::refine_waterline and mean_surface off
  std::vector<int> given;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--flat-panels") flat_panels = true;
    else given.push_back(std::atoi(argv[i]));
  }
  if (!given.empty()) sizes = given;
  std::printf("%7s %5s %9s | %9s %9s %9s %9s %9s | %10s %8s %9s %9s\n", "panels", "subpb", "rankine_s", "wave_s", "assembly", "lu_s",
              "post_s", "total_s", "Mevals/s", "LU_GF/s", "est_MiB", "rss_MiB");
  for (int n : sizes) {
    MeshDensity d;
    d.target_panels = n;
    const Mesh m = generate_sphere({}, d);
    for (bool symmetric : {false, true}) {
      BemOptions o;
      o.headings_rad = {0.0};
      o.remove_irregular_frequencies = false;
      o.use_symmetry = symmetric;
      o.refine_waterline = o.mean_surface = !flat_panels;
      const auto t0 = std::chrono::steady_clock::now();
      const BemSolver solver(m, o);
      const double rankine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // A run solves many frequencies: the second and later reuse the matrices' memory. Reported:
      // the third of omega = 2.5, 2.75, 3 rad/s.
      solver.solve(2.5);
      solver.solve(2.75);
      const FrequencyResult r = solver.solve(3.0);
      const SolveTiming& t = r.timing;
      const double total = t.wave_term + t.assembly + t.factorization + t.post_processing;
      const double unknowns = solver.unknowns_per_subproblem();
      const double lu_rate = solver.symmetry_subproblems() * 8.0 / 3 * unknowns * unknowns * unknowns / t.factorization / 1e9;
      std::printf("%7zu %5d %9.3f | %9.3f %9.3f %9.3f %9.3f %9.3f | %10.1f %8.1f %9.0f %9.0f   A33 = %.6g\n", m.faces.size(),
                  solver.symmetry_subproblems(), rankine, t.wave_term, t.assembly, t.factorization, t.post_processing, total,
                  t.green_evaluations / t.wave_term / 1e6, lu_rate, solver.memory_estimate_bytes() / (1024.0 * 1024), peak_rss_mib(),
                  r.added_mass(2, 2));
    }
  }
  const int n = sizes.back();
  std::printf("zgemm at n = %d: %.1f GFLOP/s (complex flops counted as 8 real)\n", n, zgemm_rate(n));
}
