// Motions at forward speed from panel solves on a grid of encounter frequencies (see
// forward_speed.hpp for the method and the options).
#include "response/encounter_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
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

MetWaves collect_waves(const WaterProperties& water, const std::vector<Real>& omega0, const std::vector<Real>& headings, Real U) {
  MetWaves out;
  std::map<std::tuple<Real, Real, Real, Real>, size_t> index;
  out.index.assign(omega0.size(), {});
  for (size_t f = 0; f < omega0.size(); ++f)
    for (Real heading : headings) {
      const Encounter e = encounter(omega0[f], heading, U, water.gravity, water.depth);
      const auto key = std::make_tuple(e.solve_omega, e.wave.wavenumber, e.wave.direction_rad, e.wave.omega0);
      auto it = index.find(key);
      if (it == index.end()) {
        it = index.emplace(key, out.waves.size()).first;
        out.waves.push_back(e);
      }
      out.index[f].push_back(it->second);
    }
  return out;
}

}  // namespace detail

namespace {

using Clock = std::chrono::steady_clock;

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
  // panels x (functionals, field points): FrequencyResult::diffraction_adjoint, field_diffraction
  Eigen::MatrixXcd diffraction_adjoint;
  Eigen::MatrixXcd field_radiation;  // field points x dofs
};

// The nodes (ids in creation order) and the poles of the resonances.
struct Grid {
  std::vector<GridNode> nodes;
  std::vector<Real> met;  // the distinct solve frequencies of the waves the grid is built for, increasing
  std::vector<Complex> poles;

  static GridNode solved_node(const FrequencyResult& r, Real rho) {
    Eigen::MatrixXcd adjoint(r.radiation_potential.rows(), r.diffraction_adjoint.cols() + r.field_diffraction.cols());
    adjoint << r.diffraction_adjoint, r.field_diffraction;
    return {r.omega, true, radiation_integral(r, rho), r.radiation_potential, adjoint, r.field_radiation};
  }
  void add_solved_node(const FrequencyResult& r, Real rho) { nodes.push_back(solved_node(r, rho)); }
  void add_node(Real w) { nodes.push_back({w, false, {}, {}, {}, {}}); }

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
  // The nodes in increasing frequency (after the refinement: ids become positions).
  void sort() {
    std::vector<GridNode> sorted;
    for (size_t id : ids_by_frequency()) sorted.push_back(std::move(nodes[id]));
    nodes = std::move(sorted);
  }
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

// What every node's adjoint problems evaluate on the scattered wave.
struct Probes {
  const Eigen::MatrixXd& functionals;
  const std::vector<Vec3>& field_points;
};

// Solves every node not solved yet (its radiation and the probes' adjoint).
void solve_pending(const BemSolver& solver, Grid& grid, const Probes& probes, EncounterGridReport& report) {
  std::vector<size_t> pending;
  for (size_t id = 0; id < grid.nodes.size(); ++id)
    if (!grid.nodes[id].solved) pending.push_back(id);
  const Real rho = solver.options().water.density;
  Progress progress("encounter frequencies solved", static_cast<int>(pending.size()));
  const auto t0 = Clock::now();
  for (size_t id : pending) {
    grid.nodes[id] = Grid::solved_node(solver.solve(grid.nodes[id].w, {}, 0, probes.functionals, probes.field_points), rho);
    ++report.panel_solves;
    progress.step();
  }
  progress.finish();
  report.panel_seconds += seconds_since(t0);
}

// Per node (by frequency), the largest leave-one-out change of the radiation force
// w^2 dA - i w dB relative to the scale of the equations of motion there, sqrt(S_kk S_jj) with
// S_kk = w^2 (M_kk + |A_kk|) + w |B_kk| + |C_kk|: the interpolation error as the motions feel it.
// The change of the radiation integrals c = -(A + B / (i w)) / rho at w from `predicted`, as the
// largest |w^2 dA - i w dB| over the equations of motion's scale sqrt(S_kk S_jj).
Real radiation_change(const Eigen::MatrixXcd& c, const Eigen::MatrixXcd& predicted, Real w, const MotionModel& model, Real rho) {
  const Real w2 = w * w;
  const Eigen::VectorXd a = (-rho * c.diagonal().real()).cwiseAbs(), b = (rho * w * c.diagonal().imag()).cwiseAbs();
  const Eigen::VectorXd scale = w2 * (model.mass.diagonal().cwiseAbs() + a) + w * b + model.stiffness.diagonal().cwiseAbs();
  const Eigen::MatrixXd change = (rho * w2 * (predicted - c)).cwiseAbs();
  return change.cwiseQuotient((scale * scale.transpose()).cwiseSqrt()).maxCoeff();
}

std::vector<Real> leave_one_out_errors(const Grid& grid, const std::vector<size_t>& ids, const MotionModel& model, Real rho) {
  const std::vector<Real> w = grid.frequencies(ids);
  std::vector<Real> error(ids.size(), 0);
  if (ids.size() < 5) return error;
  for (size_t i = 0; i < ids.size(); ++i) {
    const Eigen::MatrixXcd& c = grid.nodes[ids[i]].radiation_integral;
    Eigen::MatrixXcd predicted = Eigen::MatrixXcd::Zero(c.rows(), c.cols());
    for (const auto& [m, weight] : detail::leave_one_out_stencil(w, i, grid.poles)) predicted += weight * grid.nodes[ids[m]].radiation_integral;
    error[i] = radiation_change(c, predicted, w[i], model, rho);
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
  // New nodes at the frequencies met nearest the intervals' midpoints (those waves become exact),
  // or at the midpoint of an interval no wave is met in (the grid serves other headings and
  // speeds too: without it a resonance between two such nodes stayed unresolved, the SWATH-B
  // hull's leave-one-out error 2.2 at 400 panels against the tolerance 0.01) while the nodes are
  // fewer than the frequencies met (never more solves than the exact method), never closer than
  // `finest` to another node.
  std::vector<Real> added;
  for (size_t i = 0; i + 1 < ids.size(); ++i) {
    const Real a = grid.nodes[ids[i]].w, b = grid.nodes[ids[i + 1]].w;
    Real node = split[i] ? grid.met_near(0.5 * (a + b), a + finest, b - finest) : 0;
    if (split[i] && node == 0 && b - a > 2 * finest && ids.size() + added.size() < grid.met.size()) node = 0.5 * (a + b);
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

// sum_n weight_n x_n over a stencil.
Eigen::MatrixXcd weighted_sum(const std::vector<GridNode>& nodes, const detail::Stencil& stencil, Eigen::MatrixXcd GridNode::* member) {
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero((nodes[stencil[0].first].*member).rows(), (nodes[stencil[0].first].*member).cols());
  for (const auto& [id, weight] : stencil) out += weight * nodes[id].*member;
  return out;
}

// The interpolation error measured on the final grid (sorted): at frequencies met inside the
// intervals where it is likeliest largest (half next to the largest leave-one-out errors, half in
// the widest intervals), solved and compared with what the grid predicts there, then kept as nodes.
void check_interpolation(const BemSolver& solver, Grid& grid, const Probes& probes, const EncounterGridOptions& options,
                         Real finest, const MotionModel& model, EncounterGridReport& report) {
  const Real rho = solver.options().water.density;
  const std::vector<size_t> ids = grid.ids_by_frequency();
  const std::vector<Real> w = grid.frequencies(ids);
  const std::vector<Real> error = leave_one_out_errors(grid, ids, model, rho);
  std::vector<std::pair<size_t, Real>> intervals;  // (interval, the frequency met inside)
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    const Real inside = grid.met_near(0.5 * (w[i] + w[i + 1]), w[i] + finest, w[i + 1] - finest);
    if (inside > 0) intervals.push_back({i, inside});
  }
  std::vector<Real> checks;
  auto take_largest = [&](auto score, int count) {
    std::sort(intervals.begin(), intervals.end(), [&](const auto& a, const auto& b) { return score(a.first) > score(b.first); });
    for (int k = 0; k < count && !intervals.empty(); ++k) {
      checks.push_back(intervals.front().second);
      intervals.erase(intervals.begin());
    }
  };
  const int half = options.check_frequencies / 2;
  take_largest([&](size_t i) { return std::max(error[i], error[i + 1]); }, half);
  take_largest([&](size_t i) { return w[i + 1] - w[i]; }, options.check_frequencies - half);
  const auto t0 = Clock::now();
  for (Real x : checks) {
    const FrequencyResult r = solver.solve(x, {}, 0, probes.functionals, probes.field_points);
    ++report.panel_solves;
    const detail::Stencil stencil = detail::interpolation_stencil(w, x, grid.poles);
    detail::Stencil by_id = stencil;
    for (auto& [i, weight] : by_id) i = ids[i];
    const GridNode solved = Grid::solved_node(r, rho);
    report.check_radiation_error =
        std::max(report.check_radiation_error, radiation_change(solved.radiation_integral, weighted_sum(grid.nodes, by_id, &GridNode::radiation_integral), x, model, rho));
    const Eigen::MatrixXcd adjoint = weighted_sum(grid.nodes, by_id, &GridNode::diffraction_adjoint);
    for (long c = 0; c < adjoint.cols(); ++c)
      if (solved.diffraction_adjoint.col(c).norm() > 0)
        report.check_diffraction_error = std::max(report.check_diffraction_error,
                                                  (adjoint.col(c) - solved.diffraction_adjoint.col(c)).norm() / solved.diffraction_adjoint.col(c).norm());
    report.check_frequencies.push_back(x);
    grid.nodes.push_back(solved);
  }
  report.panel_seconds += seconds_since(t0);
  grid.sort();
}


// The distinct solve frequencies of the waves at the speeds, increasing.
std::vector<Real> frequencies_met(const WaterProperties& water, const std::vector<Real>& omega0, const std::vector<Real>& headings,
                                  const std::vector<Real>& speeds) {
  std::vector<Real> w;
  for (Real U : speeds)
    for (const Encounter& e : detail::collect_waves(water, omega0, headings, U).waves) w.push_back(e.solve_omega);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

// The initial grid's spacing: `initial_nodes` evenly over the frequencies met.
Real initial_spacing(const std::vector<Real>& met, const EncounterGridOptions& options) {
  if (options.initial_nodes < 5) throw InputError("the encounter-frequency grid needs at least 5 initial nodes");
  return (met.back() - met.front()) / (options.initial_nodes - 1);
}

// The first nodes: every distinct solve frequency when there are no more of them than the
// initial grid (or for the exact method), else the seed's solves, both ends of the range met and
// the frequencies met nearest to the initial grid evenly spaced over it where no node is within
// half its spacing (true). Every node solved here is a frequency met, so the grid never solves more than the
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
    // The range's ends are always nodes (the grid interpolates, never extrapolates).
    const Real near = i == 0 || i + 1 == options.initial_nodes ? 1e-12 * x : std::max(finest, 0.5 * spacing);
    const bool taken = std::any_of(grid.nodes.begin(), grid.nodes.end(), [&](const GridNode& n) { return std::abs(n.w - x) <= near; });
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

// The zero-speed coefficients and radiation potentials interpolated to w, and the radiated waves'
// elevation at the surface points at speed.
struct Interpolated {
  Eigen::MatrixXd added_mass, damping;
  std::shared_ptr<const Eigen::MatrixXcd> potential, surface_radiated;
};

// The step of the surface points' x-derivative: a 500th of the body's size (the diagonal of its
// panels' centroids' bounding box).
Real surface_spacing(const BemSolver& solver) {
  Eigen::AlignedBox3d box;
  for (const Vec3& c : solver.panel_centroids()) box.extend(c);
  return box.diagonal().norm() / 500;
}

}  // namespace

Eigen::MatrixXd encounter_grid_functionals(const BemSolver& solver, const std::vector<Cut>& cuts) {
  const std::vector<Real>& area = solver.panel_areas();
  Eigen::MatrixXd out(solver.dof_normals().cols() + 6 * static_cast<long>(cuts.size()), static_cast<long>(area.size()));
  out.topRows(solver.dof_normals().cols()) = solver.dof_normals().transpose() * Eigen::Map<const Eigen::VectorXd>(area.data(), area.size()).asDiagonal();
  for (size_t c = 0; c < cuts.size(); ++c)
    out.middleRows(solver.dof_normals().cols() + 6 * static_cast<long>(c), 6) =
        detail::cut_panel_weights(solver.panel_centroids(), solver.panel_normals(), area, solver.options().reference_point, cuts[c]);
  return out;
}

std::vector<Vec3> encounter_grid_field_points(const BemSolver& solver, const std::vector<Vec3>& surface_points) {
  const Real d = surface_spacing(solver);
  std::vector<Vec3> out;
  for (const Vec3& p : surface_points)
    for (Real dx : {-d, 0.0, d}) out.push_back(Vec3(p.x() + dx, p.y(), 0));
  return out;
}

struct EncounterGrid::Impl {
  const BemSolver& solver;
  MotionModel model;
  Grid grid;
  std::shared_ptr<const Eigen::MatrixXd> functionals;
  std::vector<Vec3> field_points;
  std::shared_ptr<const std::vector<Vec3>> surface_points;
  Real surface_spacing = 0;  // of the field points' x-derivative
  EncounterGridReport report;
};

EncounterGrid::EncounterGrid(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings,
                             const std::vector<Real>& speeds, const MotionModel& model, const EncounterGridOptions& options,
                             const std::vector<FrequencyResult>& seed, const std::vector<Cut>& cuts,
                             const std::vector<Vec3>& surface_points)
    : impl_(std::make_unique<Impl>(Impl{solver, model, {}, {}, {}, {}, 0, {}})) {
  const BemOptions& o = solver.options();
  const long D = static_cast<long>(solver.dof_names().size());
  if (model.mass.rows() != D || model.stiffness.rows() != D || (model.damping.size() && model.damping.rows() != D))
    throw InputError("the motion model's matrices do not match the solver's " + std::to_string(D) + " dofs");
  if (!(options.tolerance > 0)) throw InputError("the encounter-frequency grid's tolerance must be positive");
  if (omega0.empty() || headings.empty() || speeds.empty()) throw InputError("the encounter-frequency grid needs waves and speeds");
  Impl& m = *impl_;
  m.functionals = std::make_shared<const Eigen::MatrixXd>(encounter_grid_functionals(solver, cuts));
  m.field_points = encounter_grid_field_points(solver, surface_points);
  m.surface_spacing = surface_spacing(solver);
  m.surface_points = std::make_shared<const std::vector<Vec3>>(surface_points);
  const Probes probes{*m.functionals, m.field_points};
  for (const FrequencyResult& r : seed) {
    if (r.diffraction_adjoint.cols() != m.functionals->rows())
      throw InputError("the encounter-frequency grid's seed was solved without its functionals (encounter_grid_functionals)");
    if (r.field_diffraction.cols() != static_cast<long>(m.field_points.size()))
      throw InputError("the encounter-frequency grid's seed was solved without its field points (encounter_grid_field_points)");
  }
  Grid& grid = m.grid;
  EncounterGridReport& report = m.report;
  grid.met = frequencies_met(o.water, omega0, headings, speeds);
  for (Real U : speeds) report.waves += static_cast<int>(detail::collect_waves(o.water, omega0, headings, U).waves.size());
  const Real finest = finest_spacing(omega0, options);
  const bool adaptive = initial_nodes(grid, options, finest, seed, o.water.density, report);
  const Real rational_tolerance = 0.1 * options.tolerance;
  do {
    solve_pending(solver, grid, probes, report);
    if (adaptive) grid.find_poles(rational_tolerance);
  } while (adaptive && refine(grid, options, finest, model, o.water.density, report));
  grid.sort();
  if (adaptive) check_interpolation(solver, grid, probes, options, finest, model, report);
  report.poles = grid.poles;
  for (const GridNode& n : grid.nodes) report.nodes.push_back(n.w);
}

EncounterGrid::~EncounterGrid() = default;

const EncounterGridReport& EncounterGrid::report() const { return impl_->report; }

MotionRaos EncounterGrid::motions(const std::vector<Real>& omega0, const std::vector<Real>& headings, Real U,
                                  EncounterGridReport* timing) const {
  const Impl& m = *impl_;
  const BemOptions& o = m.solver.options();
  const Real rho = o.water.density;
  const long D = static_cast<long>(m.solver.dof_names().size());
  const std::vector<GridNode>& nodes = m.grid.nodes;
  const std::vector<Real>& w_nodes = m.report.nodes;
  auto t0 = Clock::now();
  const detail::MetWaves met = detail::collect_waves(o.water, omega0, headings, U);
  std::vector<IncidentWave> waves;
  for (const Encounter& e : met.waves) {
    const Real tolerance = 1e-9 * w_nodes.back();
    if (e.solve_omega < w_nodes.front() - tolerance || e.solve_omega > w_nodes.back() + tolerance) {
      char text[200];
      std::snprintf(text, sizeof text, "a wave of %.4g rad/s at %.4g m/s is met at %.4g rad/s, outside the encounter-frequency grid's %.4g to %.4g rad/s",
                    std::abs(e.wave.omega0), U, e.omega_e, w_nodes.front(), w_nodes.back());
      throw InputError(text);
    }
    waves.push_back(e.wave);
  }
  // The incident-wave integrals and normal velocities (independent of the solve frequency).
  const FrequencyResult incident = m.solver.incident_integrals(waves);
  const Eigen::MatrixXcd incident_normal = m.solver.incident_normal_velocity(waves);
  // Per distinct solve frequency the interpolated radiation, and every wave's functionals
  // (l phi_D = psi^T dphi0/dn) and diffraction force from the interpolated adjoint.
  std::map<Real, std::vector<size_t>> by_frequency;
  for (size_t k = 0; k < met.waves.size(); ++k) by_frequency[met.waves[k].solve_omega].push_back(k);
  const std::vector<std::pair<Real, std::vector<size_t>>> groups(by_frequency.begin(), by_frequency.end());
  std::vector<Interpolated> interpolated(groups.size());
  std::vector<Eigen::VectorXcd> diffraction(waves.size()), values(waves.size()), scattered(waves.size());
  const long L = m.functionals->rows();
  const bool surface = !m.surface_points->empty();
  const Real spacing = m.surface_spacing, g0 = o.water.gravity;
#pragma omp parallel for schedule(dynamic)
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto& [w, members] = groups[g];
    const detail::Stencil stencil = detail::interpolation_stencil(w_nodes, w, m.grid.poles);
    const Eigen::MatrixXcd integral = weighted_sum(nodes, stencil, &GridNode::radiation_integral);  // -(A + B / (i w)) / rho
    interpolated[g] = {-rho * integral.real(), rho * w * integral.imag(),
                       std::make_shared<const Eigen::MatrixXcd>(weighted_sum(nodes, stencil, &GridNode::radiation_potential)), nullptr};
    if (surface) {
      const Eigen::MatrixXcd field = detail::radiation_potential_at_speed(weighted_sum(nodes, stencil, &GridNode::field_radiation), w, U);
      interpolated[g].surface_radiated = std::make_shared<const Eigen::MatrixXcd>(detail::surface_elevation_at_speed(field, w, U, spacing, g0));
    }
    const Eigen::MatrixXcd adjoint = weighted_sum(nodes, stencil, &GridNode::diffraction_adjoint);
    for (size_t k : members) {
      const Eigen::VectorXcd all = adjoint.transpose() * incident_normal.col(static_cast<long>(k));
      values[k] = all.head(L);
      diffraction[k] = Complex(0, w * rho) * values[k].head(D);  // -Int p n dS with p = -i w rho phi_D
      if (surface) scattered[k] = detail::surface_elevation_at_speed(all.tail(all.size() - L), w, U, spacing, g0).col(0);
    }
  }
  std::map<Real, const Interpolated*> at;
  for (size_t g = 0; g < groups.size(); ++g) at[groups[g].first] = &interpolated[g];
  const double interpolation = seconds_since(t0);
  t0 = Clock::now();
  MotionRaos out;
  out.omega = omega0;
  out.wave_direction = headings;
  out.dofs = m.solver.dof_names();
  out.reference_point = o.reference_point;
  out.speed = U;
  out.encounter_frequency.assign(omega0.size(), Eigen::VectorXd::Zero(headings.size()));
  std::vector<std::vector<detail::MotionCase>> cases(omega0.size(), std::vector<detail::MotionCase>(headings.size()));
  for (size_t f = 0; f < omega0.size(); ++f)
    for (size_t h = 0; h < headings.size(); ++h) {
      const size_t k = met.index[f][h];
      const Encounter& e = met.waves[k];
      const Real w = e.solve_omega;
      const Interpolated& r = *at.at(w);
      Eigen::MatrixXd a, b;
      forward_speed_radiation(r.added_mass, r.damping, w, U, a, b);
      detail::CasePotentials potentials;
      potentials.radiation = r.potential;
      potentials.incident = incident.incident_potential.col(static_cast<long>(k));
      potentials.incident_moment = incident.incident_moment.middleCols(3 * static_cast<long>(k), 3);
      potentials.functionals = m.functionals;
      potentials.diffraction_values = values[k];
      if (surface) {
        potentials.surface_points = m.surface_points;
        potentials.surface_scattered = scattered[k];
        potentials.surface_radiated = r.surface_radiated;
      }
      cases[f][h] = {w, e.omega_e, e.wave, e.conjugated, a, b, incident.froude_krylov[k] + forward_speed_diffraction(diffraction[k], w, U),
                     potentials};
      out.encounter_frequency[f][h] = e.omega_e;
    }
  detail::solve_motion_cases(std::move(cases), m.model, {U, o.water}, out);
  if (timing) {
    timing->interpolation_seconds += interpolation;
    timing->motion_seconds += seconds_since(t0);
  }
  return out;
}

std::vector<MotionRaos> solve_motions_at_speeds(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings,
                                                const std::vector<Real>& speeds, const MotionModel& model,
                                                const EncounterGridOptions& options, EncounterGridReport* report,
                                                const std::vector<FrequencyResult>& seed, const std::vector<Cut>& cuts,
                                                const std::vector<Vec3>& surface_points) {
  const EncounterGrid grid(solver, omega0, headings, speeds, model, options, seed, cuts, surface_points);
  EncounterGridReport out = grid.report();
  std::vector<MotionRaos> motions;
  for (Real U : speeds) motions.push_back(grid.motions(omega0, headings, U, &out));
  if (report) *report = std::move(out);
  return motions;
}

MotionRaos solve_motions_at_speed(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings, Real speed,
                                  const MotionModel& model, const EncounterGridOptions& grid, const std::vector<Cut>& cuts) {
  return std::move(solve_motions_at_speeds(solver, omega0, headings, {speed}, model, grid, nullptr, {}, cuts).front());
}

}  // namespace seaload
