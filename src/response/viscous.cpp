// Drag strips from the panels, fin lift, and the equations of motion with the linearized drag
// and the fins, case by case (regular waves) or over a sea state (see the public header).
#include "seaload/response/viscous.hpp"

#include <algorithm>
#include <cmath>

#include "response/cases.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

std::vector<DragStrip> drag_strips(const PanelPotentials& p, const DragComponent& c, Real length) {
  if (p.empty()) throw InputError("viscous drag needs the panels of the hydrodynamic database (a seaload solve)");
  if (!(length > 0)) throw InputError("the drag strips' length must be positive");
  auto inside = [&](const Vec3& x) { return inside_all(c.region, x); };
  Real xmin = 1e300, xmax = -1e300;
  for (size_t i = 0; i < p.area.size(); ++i)
    if (inside(p.centroid[i])) xmin = std::min(xmin, p.centroid[i].x()), xmax = std::max(xmax, p.centroid[i].x());
  if (xmin > xmax) throw InputError("drag component '" + c.name + "' holds no panel");
  const int strips = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / length - 1e-9)));
  // Panels by strip, then split across y where a gap wider than the strip length separates them
  // (the two hulls of a twin hull are two strips at each x, each at its own y).
  std::vector<std::vector<size_t>> by_strip(strips);
  for (size_t i = 0; i < p.area.size(); ++i)
    if (inside(p.centroid[i])) by_strip[std::min(strips - 1, static_cast<int>((p.centroid[i].x() - xmin) / length))].push_back(i);
  std::vector<std::vector<size_t>> groups;
  for (std::vector<size_t>& members : by_strip) {
    std::sort(members.begin(), members.end(), [&](size_t a, size_t b) { return p.centroid[a].y() < p.centroid[b].y(); });
    for (size_t k = 0; k < members.size(); ++k) {
      if (k == 0 || p.centroid[members[k]].y() - p.centroid[members[k - 1]].y() > length) groups.emplace_back();
      groups.back().push_back(members[k]);
    }
  }
  // Per group and direction, the panels facing each way: projected area and its first moment.
  // The projected area is the larger side (a surface-piercing hull has no panels on its deck).
  const Vec3 directions[2] = {Vec3::UnitZ(), Vec3::UnitY()};
  std::vector<DragStrip> out;
  for (const std::vector<size_t>& group : groups)
    for (int d = 0; d < 2; ++d) {
      Real area[2] = {0, 0};
      Vec3 moment = Vec3::Zero();
      for (size_t i : group) {
        const Real facing = p.normal[i].dot(directions[d]);
        area[facing < 0 ? 1 : 0] += std::abs(facing) * p.area[i];
        moment += std::abs(facing) * p.area[i] * p.centroid[i];
      }
      const Real cd = d == 0 ? c.cd_vertical : c.cd_lateral, projected = std::max(area[0], area[1]);
      // The strip's centre: the mean of both sides' centres (on the axis of a closed section).
      if (projected > 0 && cd > 0) out.push_back({moment / (area[0] + area[1]), directions[d], cd * projected});
    }
  return out;
}

Real fin_lift_slope(const Fin& f) {
  if (!(f.area > 0) || !(f.span > 0)) throw InputError("fin '" + f.name + "': area and span must be positive");
  const Real ar = 2 * f.span * f.span / f.area, c = std::cos(f.sweep_deg * pi / 180);
  return 1.8 * pi * ar / (c * std::sqrt(ar * ar / std::pow(c, 4) + 4) + 1.8);
}

Real wing_body_interference(const Fin& f) {
  if (!(f.body_radius > 0)) return 1.0;
  const Real t = f.body_radius / (f.body_radius + f.span), u = 1 / t - t;
  return 2 / pi * ((1 + std::pow(t, 4)) * (0.5 * std::atan(0.5 * u) + pi / 4) - t * t * (u + 2 * std::atan(t))) / ((1 - t) * (1 - t));
}

namespace detail {

Eigen::VectorXd generalised_direction(const Vec3& p, const Vec3& e, const Vec3& r, long dofs) {
  Eigen::VectorXd n = Eigen::VectorXd::Zero(dofs);
  n.head<3>() = e;
  n.segment<3>(3) = (p - r).cross(e);
  return n;
}

Real fin_coefficient(const Fin& f, Real speed, Real rho) {
  return 0.5 * rho * speed * f.area * fin_lift_slope(f) * wing_body_interference(f);
}

}  // namespace detail

using detail::fin_coefficient;
using detail::generalised_direction;

FinTerms fin_terms(const std::vector<Fin>& fins, Real speed, Real rho, const Vec3& r, long dofs) {
  FinTerms t{Eigen::MatrixXd::Zero(dofs, dofs), Eigen::MatrixXd::Zero(dofs, dofs)};
  for (const Fin& f : fins) {
    const Real c = fin_coefficient(f, speed, rho);
    const Eigen::VectorXd n = generalised_direction(f.position, Vec3::UnitZ(), r, dofs);
    t.damping += c * n * n.transpose();
    t.stiffness.col(4) += c * speed * n;  // the flow's angle -theta_5 at the fin
  }
  return t;
}

namespace detail {

Eigen::Vector3cd orbital_velocity(const IncidentWave& w, const Vec3& p, Real gravity, Real h) {
  Real slope;
  const Complex phi = incident_wave_potential(w, p, gravity, h, &slope);
  return Eigen::Vector3cd(Complex(0, -w.wavenumber * std::cos(w.direction_rad)) * phi,
                          Complex(0, -w.wavenumber * std::sin(w.direction_rad)) * phi, slope * phi);
}

namespace {

// A case's fixed terms (hydrodynamics, external, fins) and the wave velocity along each strip.
struct Prepared {
  Eigen::MatrixXcd system;  // without the drag
  Eigen::VectorXcd force;
  Eigen::VectorXcd strip_wave;  // wave velocity along each strip's direction
};

}  // namespace

namespace {

void solve_cases(const std::vector<std::vector<MotionCase>>& cases, const MotionModel& model, const Environment& env,
                 MotionRaos& out) {
  const size_t F = cases.size(), H = F ? cases[0].size() : 0, S = model.drag.size();
  const long D = model.mass.rows();
  const Vec3 r = out.reference_point;
  const Eigen::MatrixXd extra = model.damping.size() ? model.damping : Eigen::MatrixXd::Zero(D, D);
  Eigen::MatrixXd strip_n(D, static_cast<long>(S));  // each strip's generalised direction, a column
  for (size_t s = 0; s < S; ++s) strip_n.col(static_cast<long>(s)) = generalised_direction(model.drag[s].position, model.drag[s].direction, r, D);
  const FinTerms fin = fin_terms(model.fins, env.speed, env.water.density, r, D);
  const Eigen::MatrixXd &fin_damping = fin.damping, &fin_stiffness = fin.stiffness;
  std::vector<std::pair<Real, Eigen::VectorXd>> fins;  // c and N of each fin, for its excitation c w_wave N
  for (const Fin& f : model.fins) fins.push_back({fin_coefficient(f, env.speed, env.water.density), generalised_direction(f.position, Vec3::UnitZ(), r, D)});
  std::vector<std::vector<Prepared>> prepared(F, std::vector<Prepared>(H));
  for (size_t f = 0; f < F; ++f)
    for (size_t h = 0; h < H; ++h) {
      const MotionCase& c = cases[f][h];
      Prepared& p = prepared[f][h];
      const Real w = c.w;
      p.system = (-w * w * (model.mass + c.added_mass) + model.stiffness + fin_stiffness).cast<Complex>() +
                 Complex(0, w) * (c.damping + extra + fin_damping).cast<Complex>();
      p.force = c.excitation;
      for (size_t k = 0; k < model.fins.size(); ++k)
        p.force += fins[k].first * orbital_velocity(c.wave, model.fins[k].position, env.water.gravity, env.water.depth)[2] * fins[k].second.cast<Complex>();
      p.strip_wave.resize(static_cast<long>(S));
      for (size_t k = 0; k < S; ++k)
        p.strip_wave[static_cast<long>(k)] =
            model.drag[k].direction.cast<Complex>().dot(orbital_velocity(c.wave, model.drag[k].position, env.water.gravity, env.water.depth));
    }
  // Solves one case with strip dampings b; returns xi and the strips' relative velocities.
  auto solve_case = [&](size_t f, size_t h, const Eigen::VectorXd& b, Eigen::VectorXcd& relative) {
    const Prepared& p = prepared[f][h];
    const Complex iw(0, cases[f][h].w);
    // sum_s b_s (i w n_s n_s^T, w_s n_s): the strips' damping and wave force, N diag(b) N^T.
    const Eigen::MatrixXcd system = p.system + iw * (strip_n * b.asDiagonal() * strip_n.transpose()).cast<Complex>();
    const Eigen::VectorXcd force = p.force + strip_n.cast<Complex>() * b.cast<Complex>().cwiseProduct(p.strip_wave);
    const Eigen::VectorXcd xi = system.partialPivLu().solve(force);
    relative = iw * (strip_n.transpose().cast<Complex>() * xi) - p.strip_wave;
    return xi;
  };
  const Real half_rho = 0.5 * env.water.density;
  const DragLinearization& lin = model.linearization;
  out.motion.assign(F, Eigen::MatrixXcd::Zero(H, D));
  out.drag_damping.assign(S ? F : 0, Eigen::MatrixXd::Zero(H, S));
  out.drag_iterations = 0;
  auto store = [&](size_t f, size_t h, const Eigen::VectorXcd& xi, const Eigen::VectorXd& b) {
    out.motion[f].row(h) = (cases[f][h].conjugated ? Eigen::VectorXcd(xi.conjugate()) : xi).transpose();
    if (S) out.drag_damping[f].row(h) = b.transpose();
  };
  // Every strip within the tolerance of its own value (strips a million times weaker than the
  // strongest count as converged at that level).
  auto converged = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const Real floor = 1e-6 * b.cwiseAbs().maxCoeff();
    for (long s = 0; s < b.size(); ++s)
      if (std::abs(a[s] - b[s]) > lin.tolerance * (std::abs(b[s]) + floor)) return false;
    return true;
  };
  auto not_converged = [&]() {
    throw NumericalError("the drag linearization did not converge in " + std::to_string(lin.max_iterations) + " iterations");
  };
  if (S == 0 || lin.kind == DragLinearization::Kind::regular) {
    // Each case on its own: B_s = 1/2 rho Cd A (8 / 3 pi) a |W_s|.
    for (size_t f = 0; f < F; ++f)
      for (size_t h = 0; h < H; ++h) {
        Eigen::VectorXd b = Eigen::VectorXd::Zero(S);
        Eigen::VectorXcd relative;
        Eigen::VectorXcd xi = solve_case(f, h, b, relative);
        for (int it = 1; S > 0; ++it) {
          Eigen::VectorXd next(S);
          for (size_t s = 0; s < S; ++s) next[s] = half_rho * model.drag[s].drag_area * 8 / (3 * pi) * lin.wave_amplitude * std::abs(relative[s]);
          // Under-relaxed: the plain fixed point can oscillate near resonance.
          const bool done = converged(b, next);
          b = it == 1 ? next : 0.5 * (b + next);
          xi = solve_case(f, h, b, relative);
          out.drag_iterations = std::max(out.drag_iterations, it);
          if (done) break;
          if (it >= lin.max_iterations) not_converged();
        }
        store(f, h, xi, b);
      }
    return;
  }
  // A sea state, heading by heading: B_s = 1/2 rho Cd A sqrt(8 / pi) sigma_s, sigma_s^2 = Int |W_s|^2 S d omega0.
  if (lin.spectrum.size() != F) throw InputError("the sea state's spectrum must have one value per wave frequency");
  const std::vector<Real> weight = trapezoidal_weights(out.omega);
  for (size_t h = 0; h < H; ++h) {
    Eigen::VectorXd b = Eigen::VectorXd::Zero(S);
    std::vector<Eigen::VectorXcd> xi(F), relative(F);
    for (int it = 1;; ++it) {
      Eigen::VectorXd variance = Eigen::VectorXd::Zero(S);
      for (size_t f = 0; f < F; ++f) {
        xi[f] = solve_case(f, h, b, relative[f]);
        variance += weight[f] * lin.spectrum[f] * relative[f].cwiseAbs2();
      }
      Eigen::VectorXd next(S);
      for (size_t s = 0; s < S; ++s) next[s] = half_rho * model.drag[s].drag_area * std::sqrt(8 / pi) * std::sqrt(variance[s]);
      out.drag_iterations = std::max(out.drag_iterations, it);
      if (converged(b, next)) break;
      if (it >= lin.max_iterations) not_converged();
      b = it == 1 ? next : 0.5 * (b + next);
    }
    for (size_t f = 0; f < F; ++f) store(f, h, xi[f], b);
  }
}

}  // namespace

void solve_motion_cases(std::vector<std::vector<MotionCase>> cases, const MotionModel& model, const Environment& env,
                        MotionRaos& out) {
  solve_cases(cases, model, env, out);
  out.solved = std::make_shared<const SolvedCases>(SolvedCases{std::move(cases), env});
}

void solve_motion_cases(const std::shared_ptr<const SolvedCases>& solved, const MotionModel& model, MotionRaos& out) {
  solve_cases(solved->cases, model, solved->environment, out);
  out.solved = solved;
}

}  // namespace detail

}  // namespace seaload
