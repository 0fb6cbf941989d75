// Motions at forward speed from panel solves on a grid of encounter frequencies (see
// forward_speed.hpp for the method and the options).
#include "response/encounter_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include "response/cases.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/response/forward_speed.hpp"

namespace seaload {

namespace detail {

namespace {

// Up to four consecutive entries of `candidates` around position `at`, shifted inwards at the ends.
std::vector<size_t> window(const std::vector<size_t>& candidates, long at) {
  const long count = std::min<long>(4, static_cast<long>(candidates.size()));
  const long start = std::clamp<long>(at - 2, 0, static_cast<long>(candidates.size()) - count);
  return {candidates.begin() + start, candidates.begin() + start + count};
}

// Lagrange's weights at w over the nodes idx, prod_{m != j} (w - x_m) / (x_j - x_m), times
// q(x_j) / q(w) = prod (x_j - p) / (w - p) over the poles p within twice the stencil's width of it
// (the ones that shape the function there).
Stencil deflated_weights(const std::vector<Real>& x, const std::vector<size_t>& idx, Real w, const std::vector<Complex>& poles) {
  const Real lo = std::min(w, x[idx.front()]), hi = std::max(w, x[idx.back()]), width = hi - lo;
  std::vector<Complex> near;
  for (Complex p : poles) {
    const Real outside = std::max<Real>({lo - p.real(), p.real() - hi, 0});
    if (std::hypot(outside, p.imag()) < 2 * width) near.push_back(p);
  }
  Stencil out;
  for (size_t j : idx) {
    Complex weight = 1;
    for (size_t m : idx)
      if (m != j) weight *= (w - x[m]) / (x[j] - x[m]);
    for (Complex p : near) weight *= (x[j] - p) / (w - p);
    out.push_back({j, weight});
  }
  return out;
}

}  // namespace

Stencil interpolation_stencil(const std::vector<Real>& nodes, Real w, const std::vector<Complex>& poles) {
  const size_t j = std::upper_bound(nodes.begin(), nodes.end(), w) - nodes.begin();  // first node above w
  for (size_t c : {j - 1, j})
    if (c < nodes.size() && std::abs(nodes[c] - w) <= 1e-12 * std::max<Real>(1, std::abs(w))) return {{c, 1.0}};
  std::vector<size_t> all(nodes.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  return deflated_weights(nodes, window(all, static_cast<long>(j)), w, poles);
}

Stencil leave_one_out_stencil(const std::vector<Real>& nodes, size_t i, const std::vector<Complex>& poles) {
  std::vector<size_t> others;
  for (size_t m = 0; m < nodes.size(); ++m)
    if (m != i) others.push_back(m);
  return deflated_weights(nodes, window(others, static_cast<long>(i)), nodes[i], poles);
}

std::vector<Complex> rational_poles(const std::vector<Real>& z, const Eigen::MatrixXcd& f_in, Real tolerance) {
  const long N = static_cast<long>(z.size());
  if (N < 4 || f_in.rows() != N) return {};
  Eigen::MatrixXcd f = f_in;
  for (long c = 0; c < f.cols(); ++c) {
    const Real m = f.col(c).cwiseAbs().maxCoeff();
    if (m > 0) f.col(c) /= m;
  }
  const long M = f.cols();
  std::vector<long> support;
  std::vector<bool> is_support(N, false);
  Eigen::MatrixXcd r = f.colwise().mean().replicate(N, 1);  // the approximation at the points
  Eigen::VectorXcd w;
  for (long m = 1; m <= N / 2; ++m) {
    long next = 0;
    (f - r).cwiseAbs().rowwise().maxCoeff().maxCoeff(&next);
    support.push_back(next);
    is_support[next] = true;
    // Loewner matrix of every function, rows (function, point not in the support).
    std::vector<long> rest;
    for (long i = 0; i < N; ++i)
      if (!is_support[i]) rest.push_back(i);
    const long R = static_cast<long>(rest.size());
    Eigen::MatrixXcd loewner(R * M, m);
    for (long c = 0; c < M; ++c)
      for (long a = 0; a < R; ++a)
        for (long j = 0; j < m; ++j)
          loewner(c * R + a, j) = (f(rest[a], c) - f(support[j], c)) / (z[rest[a]] - z[support[j]]);
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(loewner, Eigen::ComputeThinV);
    w = svd.matrixV().col(m - 1);
    // r = N / D, N = sum_j w_j f_j / (z - z_j), D = sum_j w_j / (z - z_j); r = f at the support.
    r = f;
    for (long i : rest) {
      Complex d = 0;
      Eigen::RowVectorXcd n = Eigen::RowVectorXcd::Zero(M);
      for (long j = 0; j < m; ++j) {
        const Complex c = w[j] / (z[i] - z[support[j]]);
        d += c;
        n += c * f.row(support[j]);
      }
      r.row(i) = n / d;
    }
    if ((f - r).cwiseAbs().maxCoeff() <= tolerance) break;
  }
  // Poles: the zeros of D, the eigenvalues of P diag(z_j - s) + s with P = I - 1 w^T / (w^T 1)
  // (a vector x with w^T x = 0 and (diag(z_j) - lambda) x parallel to 1); the shift s puts the
  // one spurious eigenvalue (0) far outside the range.
  const long m = static_cast<long>(support.size());
  const Complex sum = w.sum();
  if (m < 2 || std::abs(sum) < 1e-12 * w.cwiseAbs().sum()) return {};
  const Real lo = *std::min_element(z.begin(), z.end()), hi = *std::max_element(z.begin(), z.end()), s = lo - 10 * (hi - lo);
  Eigen::MatrixXcd p = Eigen::MatrixXcd::Identity(m, m) - Eigen::VectorXcd::Ones(m) * w.transpose() / sum;
  Eigen::VectorXcd shifted(m);
  for (long j = 0; j < m; ++j) shifted[j] = z[support[j]] - s;
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eigen(p * shifted.asDiagonal());
  // Kept: the poles in the range whose peak on the real axis, max |residue| / |Im p| over the
  // functions, is above the tolerance (not Froissart doublets, nor fitting noise).
  std::vector<Complex> poles;
  for (long k = 0; k < m; ++k) {
    // The eigenvalues are ill-conditioned (P is far from normal): polished by Newton's method on D.
    Complex pole = eigen.eigenvalues()[k] + s;
    for (int iteration = 0; iteration < 30; ++iteration) {
      Complex d = 0, derivative = 0;
      for (long j = 0; j < m; ++j) {
        const Complex c = w[j] / (pole - z[support[j]]);
        d += c;
        derivative -= c / (pole - z[support[j]]);
      }
      const Complex step = d / derivative;
      pole -= step;
      if (std::abs(step) < 1e-14 * (hi - lo)) break;
    }
    if (!(pole.real() >= lo && pole.real() <= hi && std::abs(pole.imag()) < hi - lo)) continue;
    Complex derivative = 0;  // D'(p) = -sum_j w_j / (p - z_j)^2
    Eigen::RowVectorXcd n = Eigen::RowVectorXcd::Zero(M);
    for (long j = 0; j < m; ++j) {
      const Complex c = w[j] / (pole - z[support[j]]);
      derivative -= c / (pole - z[support[j]]);
      n += c * f.row(support[j]);
    }
    const Real peak = (n / derivative).cwiseAbs().maxCoeff() / std::max(std::abs(pole.imag()), 1e-12 * (hi - lo));
    if (peak > tolerance) poles.push_back(pole);
  }
  return poles;
}

}  // namespace detail

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// One wave as solved (frequency, direction, wavenumber), met at one or more (speed, omega0, heading).
struct GridWave {
  IncidentWave wave;
  Real w = 0;                                // the solve frequency, |omega_e| (at least the floor)
  detail::Stencil stencil;                   // node ids
  Eigen::VectorXcd froude_krylov, incident;  // independent of the solve frequency
  Eigen::MatrixXcd incident_moment;
  // node id -> the scattered potential on the panels and Int phi_D n_k dS per dof, solved there
  std::map<size_t, std::pair<Eigen::VectorXcd, Eigen::VectorXcd>> solution;
};

// Int phi_j n_k dS per unit velocity of a solve, -(A + B / (i w)) / rho.
Eigen::MatrixXcd radiation_integral(const FrequencyResult& r, Real rho) {
  return -(r.added_mass.cast<Complex>() + r.radiation_damping.cast<Complex>() / Complex(0, r.omega)) / rho;
}

struct GridNode {
  Real w = 0;
  bool solved = false;
  // Int phi_j n_k dS per unit velocity, -(A + B / (i w)) / rho: analytic in w, poles at resonances.
  Eigen::MatrixXcd radiation_integral;
  Eigen::MatrixXcd radiation_potential;
};

// The nodes (ids in creation order), the waves they serve and the poles of the resonances.
struct Grid {
  std::vector<GridNode> nodes;
  std::vector<GridWave> waves;
  std::vector<Real> met;  // the distinct solve frequencies of the waves, increasing
  std::vector<Complex> poles;
  // The waves by what their right-hand side depends on (wavenumber, direction, omega0): a
  // solution at a node serves every wave with the same ones, whatever its own frequency.
  std::map<std::tuple<Real, Real, Real>, std::vector<size_t>> by_incident_wave;
  static std::tuple<Real, Real, Real> incident_key(const IncidentWave& w) { return {w.wavenumber, w.direction_rad, w.omega0}; }

  // Node `id`'s solution of wave m of the solve r, for every wave with that incident wave.
  void take_solution(size_t id, const FrequencyResult& r, size_t m, Real rho) {
    const auto it = by_incident_wave.find(incident_key(r.waves[m]));
    if (it == by_incident_wave.end()) return;
    for (size_t k : it->second) {
      GridWave& g = waves[k];
      if (g.froude_krylov.size() == 0 && m < r.froude_krylov.size()) {  // a seed may leave them out
        g.froude_krylov = r.froude_krylov[m];
        g.incident = r.incident_potential.col(static_cast<long>(m));
        g.incident_moment = r.incident_moment.middleCols(3 * static_cast<long>(m), 3);
      }
      // r.diffraction = -Int p n dS with p = -i w rho phi_D: Int phi_D n dS = r.diffraction / (i w rho).
      g.solution[id] = {r.diffraction_potential.col(static_cast<long>(m)), r.diffraction[m] / Complex(0, r.omega * rho)};
    }
  }
  // A solved node from the solve r (its radiation and whichever waves it has).
  void add_solved_node(const FrequencyResult& r, Real rho) {
    const size_t id = nodes.size();
    nodes.push_back({r.omega, true, radiation_integral(r, rho), r.radiation_potential});
    for (size_t m = 0; m < r.waves.size(); ++m) take_solution(id, r, m, rho);
  }

  // The frequency met nearest to t strictly inside (a, b); 0 when none is.
  Real met_near(Real t, Real a, Real b) const {
    Real best = 0;
    for (auto it = std::upper_bound(met.begin(), met.end(), a); it != met.end() && *it < b; ++it)
      if (best == 0 || std::abs(*it - t) < std::abs(best - t)) best = *it;
    return best;
  }

  std::vector<size_t> ids_by_frequency() const {
    std::vector<size_t> ids(nodes.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    std::sort(ids.begin(), ids.end(), [&](size_t a, size_t b) { return nodes[a].w < nodes[b].w; });
    return ids;
  }
  std::vector<Real> frequencies(const std::vector<size_t>& ids) const {
    std::vector<Real> w;
    for (size_t id : ids) w.push_back(nodes[id].w);
    return w;
  }
  // Every wave's stencil (node ids) from the current nodes and poles.
  void assign_stencils() {
    const std::vector<size_t> ids = ids_by_frequency();
    const std::vector<Real> w = frequencies(ids);
    for (GridWave& g : waves) {
      g.stencil = detail::interpolation_stencil(w, g.w, poles);
      for (auto& [i, weight] : g.stencil) i = ids[i];
    }
  }
  void add_node(Real w) { nodes.push_back({w, false, {}, {}}); }
  // The poles of the radiation integrals over the solved nodes.
  void find_poles(Real tolerance) {
    const std::vector<size_t> ids = ids_by_frequency();
    const long D = nodes[ids[0]].radiation_integral.size();
    Eigen::MatrixXcd f(static_cast<long>(ids.size()), D);
    for (size_t i = 0; i < ids.size(); ++i) f.row(i) = nodes[ids[i]].radiation_integral.reshaped().transpose();
    // the coefficients that vanish by symmetry are left out
    const Eigen::VectorXd largest = f.cwiseAbs().colwise().maxCoeff().transpose();
    std::vector<long> kept;
    for (long c = 0; c < D; ++c)
      if (largest[c] > 1e-9 * largest.maxCoeff()) kept.push_back(c);
    poles = detail::rational_poles(frequencies(ids), f(Eigen::all, kept), tolerance);
  }
};

// Solves every node that is new or lacks a wave of its stencil, with those waves.
void solve_pending(const BemSolver& solver, Grid& grid, EncounterGridReport& report) {
  std::map<size_t, std::vector<size_t>> pending;  // node id -> waves
  for (size_t id = 0; id < grid.nodes.size(); ++id)
    if (!grid.nodes[id].solved) pending[id];
  for (size_t k = 0; k < grid.waves.size(); ++k)
    for (const auto& [id, weight] : grid.waves[k].stencil)
      if (!grid.waves[k].solution.count(id)) pending[id].push_back(k);
  const Real rho = solver.options().water.density;
  Progress progress("encounter frequencies solved", static_cast<int>(pending.size()));
  const auto t0 = Clock::now();
  for (const auto& [id, members] : pending) {
    GridNode& node = grid.nodes[id];
    std::vector<IncidentWave> waves;
    for (size_t k : members) waves.push_back(grid.waves[k].wave);
    const FrequencyResult r = solver.solve(node.w, waves, 0);  // the incident integrals once per wave, after the solves
    ++report.panel_solves;
    progress.step();
    if (!node.solved)
      node = {node.w, true, radiation_integral(r, rho), r.radiation_potential};
    for (size_t m = 0; m < members.size(); ++m) grid.take_solution(id, r, m, rho);
  }
  progress.finish();
  report.panel_seconds += seconds_since(t0);
}

// Per node (by frequency), the largest leave-one-out change of the radiation force
// w^2 dA - i w dB relative to the scale of the equations of motion there, sqrt(S_kk S_jj) with
// S_kk = w^2 (M_kk + |A_kk|) + w |B_kk| + |C_kk|: the interpolation error as the motions feel it.
std::vector<Real> leave_one_out_errors(const Grid& grid, const std::vector<size_t>& ids, const MotionModel& model, Real rho) {
  const std::vector<Real> w = grid.frequencies(ids);
  std::vector<Real> error(ids.size(), 0);
  if (ids.size() < 5) return error;
  for (size_t i = 0; i < ids.size(); ++i) {
    const Eigen::MatrixXcd& c = grid.nodes[ids[i]].radiation_integral;  // -(A + B / (i w)) / rho
    Eigen::MatrixXcd predicted = Eigen::MatrixXcd::Zero(c.rows(), c.cols());
    for (const auto& [m, weight] : detail::leave_one_out_stencil(w, i, grid.poles)) predicted += weight * grid.nodes[ids[m]].radiation_integral;
    const Real w2 = w[i] * w[i];
    const Eigen::VectorXd a = (-rho * c.diagonal().real()).cwiseAbs(), b = (rho * w[i] * c.diagonal().imag()).cwiseAbs();
    const Eigen::VectorXd scale = w2 * (model.mass.diagonal().cwiseAbs() + a) + w[i] * b + model.stiffness.diagonal().cwiseAbs();
    const Eigen::MatrixXd change = (rho * w2 * (predicted - c)).cwiseAbs();  // |w^2 dA - i w dB|
    error[i] = change.cwiseQuotient((scale * scale.transpose()).cwiseSqrt()).maxCoeff();
  }
  return error;
}

// Adds a node inside each interval next to a node whose leave-one-out error exceeds the
// tolerance; false when none can be added (or the node budget would be exceeded, with a warning).
bool refine(Grid& grid, const EncounterGridOptions& options, Real finest, const MotionModel& model, Real rho, EncounterGridReport& report) {
  const std::vector<size_t> ids = grid.ids_by_frequency();
  const std::vector<Real> error = leave_one_out_errors(grid, ids, model, rho);
  report.leave_one_out_error = *std::max_element(error.begin(), error.end());
  std::vector<bool> split(ids.size(), false);  // interval (i, i + 1)
  for (size_t i = 0; i < ids.size(); ++i)
    if (error[i] > options.tolerance) {
      if (i > 0) split[i - 1] = true;
      if (i + 1 < ids.size()) split[i] = true;
    }
  // New nodes at the frequencies met nearest the intervals' midpoints (those waves become exact;
  // an interval no wave is met in needs none), never closer than `finest` to another node.
  std::vector<Real> added;
  for (size_t i = 0; i + 1 < ids.size(); ++i) {
    const Real a = grid.nodes[ids[i]].w, b = grid.nodes[ids[i + 1]].w;
    const Real node = split[i] ? grid.met_near(0.5 * (a + b), a + finest, b - finest) : 0;
    if (node > 0) added.push_back(node);
  }
  const long count = static_cast<long>(added.size());
  if (count == 0) return false;
  if (static_cast<long>(ids.size()) + count > options.max_nodes) {
    log_warning("the encounter-frequency grid stopped at " + std::to_string(ids.size()) + " nodes (max_nodes " +
                std::to_string(options.max_nodes) + "): its leave-one-out error is " + std::to_string(report.leave_one_out_error) +
                ", above the tolerance " + std::to_string(options.tolerance));
    return false;
  }
  for (Real w : added) grid.add_node(w);
  ++report.refinements;
  return true;
}

// The zero-speed coefficients and radiation potentials interpolated to w.
struct Radiation {
  Eigen::MatrixXd added_mass, damping;
  std::shared_ptr<const Eigen::MatrixXcd> potential;
};

Radiation interpolated_radiation(const Grid& grid, Real w, const detail::Stencil& stencil, Real rho) {
  const GridNode& first = grid.nodes[stencil[0].first];
  Eigen::MatrixXcd integral = Eigen::MatrixXcd::Zero(first.radiation_integral.rows(), first.radiation_integral.cols());
  Eigen::MatrixXcd potential = Eigen::MatrixXcd::Zero(first.radiation_potential.rows(), first.radiation_potential.cols());
  for (const auto& [id, weight] : stencil) {
    integral += weight * grid.nodes[id].radiation_integral;
    potential += weight * grid.nodes[id].radiation_potential;
  }
  // -rho c = A + B / (i w): A = -rho Re c, B = rho w Im c.
  return {-rho * integral.real(), rho * w * integral.imag(), std::make_shared<const Eigen::MatrixXcd>(std::move(potential))};
}

// The waves met at every (speed, omega0, heading), each distinct one once: index [speed][f][h].
std::vector<std::vector<std::vector<size_t>>> collect_waves(const BemSolver& solver, const std::vector<Real>& omega0,
                                                            const std::vector<Real>& headings, const std::vector<Real>& speeds,
                                                            Grid& grid) {
  const WaterProperties& water = solver.options().water;
  std::map<std::tuple<Real, Real, Real, Real>, size_t> index;
  std::vector<std::vector<std::vector<size_t>>> out(speeds.size(), std::vector<std::vector<size_t>>(omega0.size()));
  for (size_t v = 0; v < speeds.size(); ++v)
    for (size_t f = 0; f < omega0.size(); ++f)
      for (Real heading : headings) {
        const Encounter e = encounter(omega0[f], heading, speeds[v], water.gravity, water.depth);
        const auto key = std::make_tuple(e.solve_omega, e.wave.wavenumber, e.wave.direction_rad, e.wave.omega0);
        auto it = index.find(key);
        if (it == index.end()) {
          it = index.emplace(key, grid.waves.size()).first;
          grid.by_incident_wave[Grid::incident_key(e.wave)].push_back(grid.waves.size());
          grid.waves.push_back({e.wave, e.solve_omega, {}, {}, {}, {}, {}});
        }
        out[v][f].push_back(it->second);
      }
  return out;
}

// The distinct solve frequencies of the waves, increasing, into grid.met.
void collect_frequencies(Grid& grid) {
  std::vector<Real>& w = grid.met;
  for (const GridWave& g : grid.waves) w.push_back(g.w);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
}

// The initial grid's spacing: `initial_nodes` evenly over the frequencies met.
Real initial_spacing(const std::vector<Real>& met, const EncounterGridOptions& options) {
  if (options.initial_nodes < 5) throw InputError("the encounter-frequency grid needs at least 5 initial nodes");
  return (met.back() - met.front()) / (options.initial_nodes - 1);
}

// The first nodes: every distinct solve frequency when there are no more of them than the
// initial grid (or for the exact method), else the seed's solves and the frequencies met nearest
// to the initial grid evenly spaced over their range where no node is within half its spacing
// (true). Every node solved here is a frequency met, so the grid never solves more than the
// exact method.
bool initial_nodes(Grid& grid, const EncounterGridOptions& options, Real finest, const std::vector<FrequencyResult>& seed, Real rho,
                   EncounterGridReport& report) {
  const std::vector<Real>& w = grid.met;
  report.frequencies = static_cast<int>(w.size());
  if (options.method == EncounterGridMethod::exact || static_cast<int>(w.size()) <= options.initial_nodes) {
    for (Real x : w) grid.add_node(x);
    return false;
  }
  for (const FrequencyResult& r : seed) grid.add_solved_node(r, rho);
  report.seeded_nodes = static_cast<int>(seed.size());
  const Real spacing = initial_spacing(w, options);
  for (int i = 0; i < options.initial_nodes; ++i) {
    const Real t = w.front() + spacing * i;
    const Real x = *std::min_element(w.begin(), w.end(), [&](Real a, Real b) { return std::abs(a - t) < std::abs(b - t); });
    const bool taken = std::any_of(grid.nodes.begin(), grid.nodes.end(),
                                   [&](const GridNode& n) { return std::abs(n.w - x) < std::max(finest, 0.5 * spacing); });
    if (!taken) grid.add_node(x);
  }
  return true;
}

// The finest node spacing: a fraction of the wave frequencies' step (narrower features are left
// to the poles).
Real finest_spacing(const std::vector<Real>& omega0, const EncounterGridOptions& options) {
  Real finest = 0;
  for (size_t f = 1; f < omega0.size(); ++f) finest = std::max(finest, (omega0[f] - omega0[f - 1]) / options.finest_fraction);
  return finest;
}

}  // namespace

std::vector<MotionRaos> solve_motions_at_speeds(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings,
                                                const std::vector<Real>& speeds, const MotionModel& model,
                                                const EncounterGridOptions& options, EncounterGridReport* report_out,
                                                const std::vector<FrequencyResult>& seed) {
  const BemOptions& o = solver.options();
  const long D = static_cast<long>(solver.dof_names().size());
  if (model.mass.rows() != D || model.stiffness.rows() != D || (model.damping.size() && model.damping.rows() != D))
    throw InputError("the motion model's matrices do not match the solver's " + std::to_string(D) + " dofs");
  if (!(options.tolerance > 0)) throw InputError("the encounter-frequency grid's tolerance must be positive");
  EncounterGridReport report;
  Grid grid;
  const auto met = collect_waves(solver, omega0, headings, speeds, grid);
  collect_frequencies(grid);
  report.waves = static_cast<int>(grid.waves.size());
  const Real finest = finest_spacing(omega0, options);
  const bool adaptive = initial_nodes(grid, options, finest, seed, o.water.density, report);
  const Real rational_tolerance = 0.1 * options.tolerance;
  do {
    grid.assign_stencils();
    solve_pending(solver, grid, report);
    if (adaptive) grid.find_poles(rational_tolerance);
  } while (adaptive && refine(grid, options, finest, model, o.water.density, report));
  grid.assign_stencils();  // the same nodes, the final poles' weights
  report.poles = grid.poles;
  for (size_t id : grid.ids_by_frequency()) report.nodes.push_back(grid.nodes[id].w);

  // The incident-wave integrals (independent of the solve frequency), once per wave.
  auto t0 = Clock::now();
  std::vector<size_t> lacking;
  std::vector<IncidentWave> lacking_waves;
  for (size_t k = 0; k < grid.waves.size(); ++k)
    if (grid.waves[k].froude_krylov.size() == 0) {
      lacking.push_back(k);
      lacking_waves.push_back(grid.waves[k].wave);
    }
  if (!lacking.empty()) {
    const FrequencyResult incident = solver.incident_integrals(lacking_waves);
    for (size_t m = 0; m < lacking.size(); ++m) {
      GridWave& g = grid.waves[lacking[m]];
      g.froude_krylov = incident.froude_krylov[m];
      g.incident = incident.incident_potential.col(static_cast<long>(m));
      g.incident_moment = incident.incident_moment.middleCols(3 * static_cast<long>(m), 3);
    }
  }
  // Every wave's potentials and forces at its own frequency, the radiation shared by equal ones.
  std::map<Real, Radiation> radiation;
  std::vector<detail::CasePotentials> potentials(grid.waves.size());
  std::vector<Eigen::VectorXcd> diffraction(grid.waves.size());  // zero-speed diffraction force at the wave's frequency
  for (size_t k = 0; k < grid.waves.size(); ++k) {
    GridWave& g = grid.waves[k];
    auto it = radiation.find(g.w);
    if (it == radiation.end()) it = radiation.emplace(g.w, interpolated_radiation(grid, g.w, g.stencil, o.water.density)).first;
    Eigen::VectorXcd phi = Eigen::VectorXcd::Zero(g.incident.size()), integral = Eigen::VectorXcd::Zero(D);
    for (const auto& [id, weight] : g.stencil) {
      phi += weight * g.solution.at(id).first;
      integral += weight * g.solution.at(id).second;
    }
    g.solution.clear();
    diffraction[k] = Complex(0, g.w * o.water.density) * integral;
    potentials[k] = {it->second.potential, g.incident, std::move(phi), g.incident_moment};
  }
  report.interpolation_seconds = seconds_since(t0);

  t0 = Clock::now();
  std::vector<MotionRaos> out(speeds.size());
  for (size_t v = 0; v < speeds.size(); ++v) {
    const Real U = speeds[v];
    MotionRaos& m = out[v];
    m.omega = omega0;
    m.wave_direction = headings;
    m.dofs = solver.dof_names();
    m.reference_point = o.reference_point;
    m.speed = U;
    m.encounter_frequency.assign(omega0.size(), Eigen::VectorXd::Zero(headings.size()));
    std::vector<std::vector<detail::MotionCase>> cases(omega0.size(), std::vector<detail::MotionCase>(headings.size()));
    for (size_t f = 0; f < omega0.size(); ++f)
      for (size_t h = 0; h < headings.size(); ++h) {
        const size_t k = met[v][f][h];
        const GridWave& g = grid.waves[k];
        const Encounter e = encounter(omega0[f], headings[h], U, o.water.gravity, o.water.depth);
        const Radiation& r = radiation.at(g.w);
        Eigen::MatrixXd a, b;
        forward_speed_radiation(r.added_mass, r.damping, g.w, U, a, b);
        cases[f][h] = {g.w, e.omega_e, g.wave, e.conjugated, a, b, g.froude_krylov + forward_speed_diffraction(diffraction[k], g.w, U),
                       potentials[k]};
        m.encounter_frequency[f][h] = e.omega_e;
      }
    detail::solve_motion_cases(std::move(cases), model, {U, o.water}, m);
  }
  report.motion_seconds = seconds_since(t0);
  if (report_out) *report_out = std::move(report);
  return out;
}

std::vector<std::vector<IncidentWave>> encounter_grid_seed_waves(const BemSolver& solver, const std::vector<Real>& omega0,
                                                                 const std::vector<Real>& headings, const std::vector<Real>& speeds,
                                                                 const EncounterGridOptions& options) {
  std::vector<std::vector<IncidentWave>> out(omega0.size());
  std::vector<Real> moving;
  for (Real U : speeds)
    if (U != 0) moving.push_back(U);
  if (options.method == EncounterGridMethod::exact || moving.empty() || omega0.empty()) return out;
  Grid grid;
  collect_waves(solver, omega0, headings, moving, grid);
  collect_frequencies(grid);
  if (static_cast<int>(grid.met.size()) <= options.initial_nodes) return out;  // the grid will be the frequencies met
  // A wave's stencil reaches two nodes either side: within the database's range its neighbours'
  // neighbours, beyond its ends the initial grid's nodes, at most (m + 1/2) spacings out.
  const Real spacing = initial_spacing(grid.met, options);
  const long K = static_cast<long>(omega0.size());
  auto node = [&](long j) {
    return j < 0 ? omega0.front() + (j - 0.5) * spacing : j >= K ? omega0.back() + (j - K + 1.5) * spacing : omega0[static_cast<size_t>(j)];
  };
  const WaterProperties& water = solver.options().water;
  for (long k = 0; k < K; ++k) {
    const Real lo = node(k - 2), hi = node(k + 2), k0 = wavenumber(omega0[static_cast<size_t>(k)], water.gravity, water.depth);
    for (const auto& [key, ids] : grid.by_incident_wave) {
      const GridWave& g = grid.waves[ids.front()];
      bool inside = false;
      for (size_t id : ids) inside = inside || (grid.waves[id].w > lo && grid.waves[id].w < hi);
      const bool heading_wave = g.wave.wavenumber == k0 && g.wave.omega0 == omega0[static_cast<size_t>(k)] &&
                                std::find(headings.begin(), headings.end(), g.wave.direction_rad) != headings.end();
      if (inside && !heading_wave) out[static_cast<size_t>(k)].push_back(g.wave);
    }
  }
  return out;
}

MotionRaos solve_motions_at_speed(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings, Real speed,
                                  const MotionModel& model, const EncounterGridOptions& grid) {
  return std::move(solve_motions_at_speeds(solver, omega0, headings, {speed}, model, grid).front());
}

}  // namespace seaload
