// The translating-pulsating forward-speed solve (BemSolver::solve_translating_pulsating, the
// double-body flow's m-terms) on Wu & Eatock Taylor's (1988) submerged sphere: radius 1, centre 2
// deep, Froude number U / sqrt(g r) = 0.4; surge and heave added mass and damping and their
// couplings against the reference at each tabulated k_e r, the worst relative error of each
// coefficient over the rows where the reference exceeds 5 % of its largest value, and the time per
// (U, omega_e) solve against the zero-speed solve of the mesh; then the exciting forces in head
// seas (Froude-Krylov + diffraction at speed) against the reference's moduli.
// Run: build/bench/bench_neumann_kelvin [--panels N] (default 400)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "hulme_table.hpp"
#include "seaload/bem/solver.hpp"
#include "seaload/mesh/generators.hpp"

using namespace seaload;

int main(int argc, char** argv) {
  int panels = 400;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--panels")) panels = std::atoi(argv[i + 1]);
  const Mesh mesh = generate_sphere({1.0, -2.0, false, 0.0}, {panels, 0});
  BemOptions options;
  options.remove_irregular_frequencies = false;
  options.use_fore_aft_symmetry = false;
  const BemSolver solver(mesh, options);
  const Real g = options.water.gravity, U = 0.4 * std::sqrt(g), scale = pi * options.water.density;
  std::printf("sphere %zu panels, %d unknowns per sub-problem, %d sub-problems\n", mesh.faces.size(), solver.unknowns_per_subproblem(),
              solver.symmetry_subproblems());
  std::printf("%5s | %8s %8s %8s %8s %8s %8s %8s %8s | %6s %6s\n", "ker", "A11", "B11", "A33", "B33", "A13", "A31", "B13", "B31", "s",
              "s(U=0)");
  const auto table = test::reference_table("wu_eatock_taylor1988_sphere_Fr04_radiation.csv");
  Real largest[8] = {}, worst[8] = {}, beyond_rounding[8] = {};  // the reference has 4 decimals: +-0.5e-4
  for (const auto& [ker, row] : table)
    for (int k = 0; k < 8; ++k) largest[k] = std::max(largest[k], std::abs(row[1 + k]));
  for (const auto& [ker, row] : table) {
    const Real omega = std::sqrt(ker * g);
    auto t0 = std::chrono::steady_clock::now();
    const FrequencyResult r = solver.solve_translating_pulsating(omega, U, {}, BemSolver::SteadyFlow::double_body);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    solver.solve(omega, {});
    const double zero_speed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Real ours[8] = {r.added_mass(0, 0) / scale, r.radiation_damping(0, 0) / (scale * omega), r.added_mass(2, 2) / scale,
                          r.radiation_damping(2, 2) / (scale * omega), r.added_mass(0, 2) / scale, r.added_mass(2, 0) / scale,
                          r.radiation_damping(0, 2) / (scale * omega), r.radiation_damping(2, 0) / (scale * omega)};
    std::printf("%5.2f |", ker);
    for (int k = 0; k < 8; ++k) std::printf(" %8.4f", ours[k]);
    std::printf(" | %6.2f %6.2f\n      |", seconds, zero_speed);
    for (int k = 0; k < 8; ++k) std::printf(" %8.4f", row[1 + k]);
    std::printf("   (reference)\n");
    for (int k = 0; k < 8; ++k)
      if (std::abs(row[1 + k]) > 0.05 * largest[k]) {
        worst[k] = std::max(worst[k], std::abs(ours[k] / row[1 + k] - 1));
        beyond_rounding[k] = std::max(beyond_rounding[k], std::max(0.0, std::abs(ours[k] - row[1 + k]) - 0.5e-4) / std::abs(row[1 + k]));
      }
  }
  std::printf("worst  |");
  for (int k = 0; k < 8; ++k) std::printf(" %7.2f%%", 100 * worst[k]);
  std::printf("   (rows above 5 %% of the coefficient's largest)\n");
  std::printf("beyond |");
  for (int k = 0; k < 8; ++k) std::printf(" %7.2f%%", 100 * beyond_rounding[k]);
  std::printf("   (the same, beyond the reference's rounding to 4 decimals)\n");
  // Head seas (heading 180 deg): omega_e = omega0 + k0 U; |f_j| / (rho g pi r^3 k_e), with the
  // double-body flow's m-terms and, for the errors of the last two columns, the uniform stream's.
  std::printf("\n%5s | %8s %8s | %8s %8s | %6s %6s | %6s %6s (uniform stream)\n", "kr", "|f1|", "ref", "|f3|", "ref", "err1 %", "err3 %",
              "err1 %", "err3 %");
  for (const auto& [kr, row] : test::reference_table("wu_eatock_taylor1988_sphere_Fr04_excitation.csv")) {
    const Real omega0 = std::sqrt(kr * g), omega_e = omega0 + kr * U, ke = omega_e * omega_e / g;
    const FrequencyResult r = solver.solve_translating_pulsating(omega_e, U, {IncidentWave{kr, pi, omega0}}, BemSolver::SteadyFlow::double_body);
    const Real f1 = std::abs(r.excitation[0](0)) / (scale * g * ke), f3 = std::abs(r.excitation[0](2)) / (scale * g * ke);
    const Real ref1 = std::hypot(row[1], row[2]), ref3 = std::hypot(row[3], row[4]);
    const FrequencyResult u = solver.solve_translating_pulsating(omega_e, U, {IncidentWave{kr, pi, omega0}}, BemSolver::SteadyFlow::uniform_stream);
    const Real u1 = std::abs(u.excitation[0](0)) / (scale * g * ke), u3 = std::abs(u.excitation[0](2)) / (scale * g * ke);
    std::printf("%5.2f | %8.4f %8.4f | %8.4f %8.4f | %6.2f %6.2f | %6.2f %6.2f\n", kr, f1, ref1, f3, ref3, 100 * (f1 / ref1 - 1), 100 * (f3 / ref3 - 1),
                100 * (u1 / ref1 - 1), 100 * (u3 / ref3 - 1));
  }
}
