// Motions at forward speed from the translating-pulsating panel solves (see forward_speed.hpp).
#include <chrono>
#include <map>
#include <memory>

#include "response/cases.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/response/forward_speed.hpp"

namespace seaload {

namespace {

// The solver's panel of each of `centroids` (its panel order differs from a solver's with the
// fore-aft symmetry); InputError when one has no panel within 1e-9 of its size.
std::vector<long> panel_rows(const BemSolver& solver, const std::vector<Vec3>& centroids) {
  const std::vector<Vec3>& mine = solver.panel_centroids();
  if (centroids.size() != mine.size())
    throw InputError("the translating-pulsating solver has " + std::to_string(mine.size()) + " panels, the database " + std::to_string(centroids.size()));
  std::vector<long> rows;
  for (const Vec3& c : centroids) {
    long found = -1;
    for (size_t i = 0; i < mine.size() && found < 0; ++i)
      if ((mine[i] - c).norm() <= 1e-9 * (1 + c.norm())) found = static_cast<long>(i);
    if (found < 0) throw InputError("the translating-pulsating solver's panels differ from the database's");
    rows.push_back(found);
  }
  return rows;
}

}  // namespace

MotionRaos solve_motions_translating_pulsating(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings,
                                               Real U, const MotionModel& model, TranslatingPulsatingReport* report,
                                               const std::vector<Vec3>& panel_centroids) {
  const BemOptions& o = solver.options();
  const long D = static_cast<long>(solver.dof_names().size());
  if (model.mass.rows() != D || model.stiffness.rows() != D || (model.damping.size() && model.damping.rows() != D))
    throw InputError("the motion model's matrices do not match the solver's " + std::to_string(D) + " dofs");
  if (omega0.empty() || headings.empty()) throw InputError("the translating-pulsating motions need waves");
  const detail::MetWaves met = detail::collect_waves(o.water, omega0, headings, U);
  std::map<Real, std::vector<size_t>> by_frequency;  // solve frequency -> the waves met there
  for (size_t k = 0; k < met.waves.size(); ++k) by_frequency[met.waves[k].solve_omega].push_back(k);
  // Per wave: its solve's radiation (shared by the waves met at one frequency) and its own
  // excitation, scattered potential and pressure.
  struct Solved {
    std::shared_ptr<const FrequencyResult> result;
    size_t column = 0;  // the wave's among the solve's
  };
  std::vector<Solved> solved(met.waves.size());
  std::vector<long> rows(solver.panel_centroids().size());
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<long>(i);
  if (!panel_centroids.empty()) rows = panel_rows(solver, panel_centroids);
  const auto reordered = [&](const Eigen::MatrixXcd& m) { return Eigen::MatrixXcd(m(rows, Eigen::all)); };
  std::vector<std::shared_ptr<const Eigen::MatrixXcd>> radiation_potential(met.waves.size()), radiation_pressure(met.waves.size());
  Progress progress("encounter frequencies solved (translating-pulsating)", static_cast<int>(by_frequency.size()));
  auto t0 = std::chrono::steady_clock::now();
  for (const auto& [w, members] : by_frequency) {
    std::vector<IncidentWave> waves;
    for (size_t k : members) waves.push_back(met.waves[k].wave);
    auto r = std::make_shared<FrequencyResult>(solver.solve_translating_pulsating(w, U, waves));
    for (Eigen::MatrixXcd* m : {&r->incident_potential, &r->incident_moment, &r->diffraction_potential, &r->diffraction_pressure}) *m = reordered(*m);
    const auto potential = std::make_shared<const Eigen::MatrixXcd>(reordered(r->radiation_potential));
    const auto pressure = std::make_shared<const Eigen::MatrixXcd>(reordered(r->radiation_pressure));
    for (size_t c = 0; c < members.size(); ++c) {
      solved[members[c]] = {r, c};
      radiation_potential[members[c]] = potential;
      radiation_pressure[members[c]] = pressure;
    }
    progress.step();
  }
  progress.finish();
  if (report) {
    report->panel_solves += static_cast<int>(by_frequency.size());
    report->panel_seconds += seconds_since(t0);
  }
  t0 = std::chrono::steady_clock::now();
  MotionRaos out;
  out.omega = omega0;
  out.wave_direction = headings;
  out.dofs = solver.dof_names();
  out.reference_point = o.reference_point;
  out.speed = U;
  out.encounter_frequency.assign(omega0.size(), Eigen::VectorXd::Zero(static_cast<long>(headings.size())));
  std::vector<std::vector<detail::MotionCase>> cases(omega0.size(), std::vector<detail::MotionCase>(headings.size()));
  for (size_t f = 0; f < omega0.size(); ++f)
    for (size_t h = 0; h < headings.size(); ++h) {
      const size_t k = met.index[f][h];
      const Encounter& e = met.waves[k];
      const FrequencyResult& r = *solved[k].result;
      const long c = static_cast<long>(solved[k].column);
      detail::CasePotentials potentials;
      potentials.radiation = radiation_potential[k];
      potentials.incident = r.incident_potential.col(c);
      potentials.incident_moment = r.incident_moment.middleCols(3 * c, 3);
      potentials.diffraction = r.diffraction_potential.col(c);
      potentials.radiation_pressure = radiation_pressure[k];
      potentials.diffraction_pressure = r.diffraction_pressure.col(c);
      cases[f][h] = {e.solve_omega, e.omega_e, e.wave, e.conjugated, r.added_mass, r.radiation_damping, r.excitation[c], potentials};
      out.encounter_frequency[f][static_cast<long>(h)] = e.omega_e;
    }
  solved.clear();  // the results' potentials are in the cases now
  detail::solve_motion_cases(std::move(cases), model, {U, o.water}, out);
  if (report) report->motion_seconds += seconds_since(t0);
  return out;
}

}  // namespace seaload
