// Forward speed by the Neumann-Kelvin problem with the translating-pulsating source: the panel
// solve of BemSolver::solve_translating_pulsating (see solver.hpp).
//
// Green's second identity with G = 1/r - 1/r1 + H (green/translating_pulsating.hpp) holds as at
// zero speed: with phi meeting (i w - U d/dx)^2 phi + g phi_z = 0 and G, as a function of the
// source point, (i w + U d/dxi)^2 G + g G_zeta = 0, the free-surface integrand is the
// x-derivative -2 i w U d(phi G) + U^2 d(G phi_x - phi G_x) (Brard 1972): nothing for a submerged
// body, a waterline integral for a surface-piercing one. So, submerged, in the potential formulation
//   2 pi phi_i - sum_j phi_j Int_j dG/dn_xi = -sum_j (dphi/dn)_j Int_j G,
// or in the source formulation phi = Int sigma G; surface-piercing, in the source formulation,
// where with the interior potential equal to the exterior one on the body only the jump of phi_x,
// n1 sigma, is left of the waterline integrand (see the solve). The Rankine parts are integrated
// exactly over the panels, H by the panel's 4-point rule (H varies on the scale of the pairs'
// depth |z + zeta|) from a table of the pairs' box.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

#include "bem/solver_impl.hpp"
#include "seaload/core/progress.hpp"
#include "bem/surface_gradient.hpp"
#include "seaload/green/translating_pulsating.hpp"

namespace seaload {

void BemSolver::Impl::prepare_speed_parts() const {
  std::call_once(speed_parts_once, [&] {
    // The waterline: the top edges of the stored body unknowns that touch the free surface.
    for (int u = 0; u < nu; ++u) {
      const FlatPanel& p = unknown_panels[0][u];
      // On it within 1e-3 of the panel's size (the solver surface's mean-surface shift may leave
      // a flared waterline's corners a little off z = 0).
      const auto on_surface = [&](const Vec3& c) { return std::abs(c.z()) <= 1e-3 * p.diameter; };
      const size_t n = p.corners.size();
      for (size_t k = 0; k < n; ++k) {
        const Vec3 &a = p.corners[k], &b = p.corners[(k + 1) % n];
        if (on_surface(a) && on_surface(b) && (b - a).norm() > 0) waterline.push_back({u, Vec3(a.x(), a.y(), 0), Vec3(b.x(), b.y(), 0)});
      }
      for (const Vec3& c : p.corners)
        if (on_surface(c) && o.formulation == BemFormulation::potential)
          throw InputError("the translating-pulsating solve of a surface-piercing body takes the source formulation (a panel corner lies on the free surface at (" +
                           std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " + std::to_string(c.z()) + "))");
    }
    speed_box = {1e300, -1e300, 0, 1e300, -1e300};
    for_each_speed_pair([&](Real X, Real Y, Real V) {
      speed_box = {std::min(speed_box.x_min, X), std::max(speed_box.x_max, X), std::max(speed_box.y_max, std::abs(Y)),
                   std::min(speed_box.v_min, V), std::max(speed_box.v_max, V)};
    });
    rankine_matrices(-1.0, nu, speed_rankine_source, speed_rankine_normal);
    surface_gradient = std::make_unique<SurfaceGradient>(centroids, normals, areas);
  });
}

void BemSolver::Impl::for_each_speed_pair(const std::function<void(Real, Real, Real)>& visit) const {
  auto from = [&](const Vec3& q) {
    for (int i = 0; i < nu; ++i) {
      const Vec3& x = collocations[i].point;
      visit(x.x() - q.x(), x.y() - q.y(), x.z() + q.z());
    }
  };
  for (int g = 0; g < groups(); ++g) {
    for (int j = 0; j < nu; ++j) {
      const FlatPanel& p = unknown_panels[g][j];
      from(p.centroid);
      for_each_quadrature_point(p, 0, [&](const Vec3& q, Real) { from(q); });
    }
    for (const WaterlineSegment& w : waterline)
      for_each_waterline_point(w, g, [&](const Vec3& q, Real, Real) { from(q); });
  }
}

void BemSolver::Impl::prepare_double_body() const {
  prepare_speed_parts();
  std::call_once(double_body_once, [&] {
    const int G = groups();
    // The flow per unit speed, W = -x + grad chi, dchi/dn = n1 on the body and dchi/dz = 0 on
    // z = 0 (the Rankine parts 1/r + 1/r1, the omega -> 0 problem).
    std::vector<Eigen::MatrixXcd> S0(G), L0(G);
    std::vector<DenseLU> lu0;
    for (int s = 0; s < G; ++s) {
      S0[s] = rankine_source[s].topLeftCorner(nu, nu).cast<Complex>();
      L0[s] = rankine_normal[s].topLeftCorner(nu, nu).cast<Complex>();
      add_diagonal(L0[s]);
      lu0.emplace_back(L0[s]);
    }
    const Eigen::MatrixXcd chi = potentials(unknown_dof_normals.col(0).cast<Complex>(), S0, lu0);
    const Eigen::MatrixXcd dchi_dn = dof_normals.col(0).cast<Complex>();
    double_body_flow.resize(full(), 3);
    for (int c = 0; c < 3; ++c) double_body_flow.col(c) = surface_gradient->derivative(c, chi, dchi_dn).col(0).real();
    double_body_flow.col(0).array() -= 1;
    // The m-terms' right-hand side, -Int G m_k dS = Int n_k W . grad_xi G dS (Tuck's theorem,
    // W tangent to the body): only W, no second derivative of chi. Its Rankine part, 1/r - 1/r1:
    // Int grad_xi (1/r) = -grad_x Int 1/r, and the image's with its z turned.
    const int D = static_cast<int>(dof_normals.cols());
    double_body_rankine_rhs = Eigen::MatrixXd::Zero(G * nu, D);
#pragma omp parallel for schedule(dynamic, 4)
    for (int I = 0; I < G * nu; ++I) {
      const Vec3 x = collocation_point(I / nu, I % nu);
      for (int J = 0; J < G * nu; ++J) {
        const int g = J / nu, u = J % nu;
        const Vec3 direct = -rankine(unknown_panels[g][u], x).gradient, image = -rankine(unknown_images[g][u], x).gradient;
        const Vec3 grad_xi = direct - Vec3(image.x(), image.y(), -image.z());
        const Real w = double_body_flow.row(g * nb + parent[u]).dot(grad_xi.transpose());
        double_body_rankine_rhs.row(I) += w * unknown_dof_normals.row(J);
      }
    }
  });
}

FrequencyResult BemSolver::solve_translating_pulsating(Real omega, Real U, const std::vector<IncidentWave>& waves, SteadyFlow steady) const {
  const Impl& m = *impl_;
  const BemOptions& o = m.o;
  const Real g = o.water.gravity;
  if (!(omega > 0)) throw InputError("the encounter frequency must be positive");
  if (steady == SteadyFlow::double_body && o.formulation != BemFormulation::potential)
    throw InputError("the translating-pulsating solve with the double-body steady flow takes the potential formulation");
  if (m.finite_depth()) throw InputError("the translating-pulsating solve is for deep water (the water depth must be infinite)");
  for (const Vec3& sign : m.group)
    if (sign.x() < 0)
      throw InputError("the translating-pulsating solve cannot use the x = 0 symmetry (its Green function is not symmetric fore and aft): "
                       "build the solver with use_fore_aft_symmetry = false");
  const int G = m.groups(), nu = m.nu, F = m.full(), D = static_cast<int>(m.dof_normals.cols()), H = static_cast<int>(waves.size());
  FrequencyResult out;
  out.omega = omega;
  out.waves = waves;
  m.prepare_speed_parts();
  auto t0 = std::chrono::steady_clock::now();
  const TranslatingPulsatingTable table(m.speed_box, omega, U, g, [&](const auto& visit) { m.for_each_speed_pair(visit); });
  std::vector<Eigen::MatrixXcd> S(G), L(G);
  for (int s = 0; s < G; ++s) {
    S[s] = m.speed_rankine_source[s].cast<Complex>();
    L[s] = m.speed_rankine_normal[s].cast<Complex>();
  }
#pragma omp parallel for schedule(dynamic, 4)
  for (int j = 0; j < nu; ++j)
    for (int g2 = 0; g2 < G; ++g2) {
      const FlatPanel& p = m.unknown_panels[g2][j];
      for (int i = 0; i < nu; ++i) {
        const Vec3& x = m.collocations[i].point;
        Complex source = 0, normal = 0;
        const Vec3& nx = m.collocations[i].normal;
        for_each_quadrature_point(p, 0, [&](const Vec3& q, Real w) {
          const TranslatingPulsatingTerm h = table(x.x() - q.x(), x.y() - q.y(), x.z() + q.z());
          source += w * h.value;
          // Potential formulation: -Int dG/dn_xi (d/dxi = -d/dX, d/deta = -d/dY, d/dzeta = d/dV);
          // source formulation: n_x . grad_x Int G (d/dx = d/dX, d/dz = d/dV).
          if (o.formulation == BemFormulation::potential)
            normal -= w * (-p.normal.x() * h.gradient(0) - p.normal.y() * h.gradient(1) + p.normal.z() * h.gradient(2));
          else
            normal += w * (nx.x() * h.gradient(0) + nx.y() * h.gradient(1) + nx.z() * h.gradient(2));
        });
        for (int s = 0; s < G; ++s) {
          S[s](i, j) += m.chi[s][g2] * source;
          L[s](i, j) += m.chi[s][g2] * normal;
        }
      }
    }
  // The waterline's sources (Brard 1972): in the source formulation
  //   phi(x) = Int_S sigma G dS - (U^2 / g) Oint_C sigma G n1^2 dl,
  // n1 the x part of the waterline's horizontal normal into the fluid (the free-surface
  // integrand d/dxi [U^2 G (phi_xi^e - phi_xi^i)] at the waterline, where the jump of phi_xi
  // across the surface is n1 sigma). On zeta = 0 the Rankine parts cancel: G = H(X, Y, z).
  const Real brard = -U * U / g;
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < nu; ++i) {
    const Vec3 &x = m.collocations[i].point, &nx = m.collocations[i].normal;
    for (const Impl::WaterlineSegment& w : m.waterline)
      for (int g2 = 0; g2 < G; ++g2) {
        Complex source = 0, normal = 0;
        m.for_each_waterline_point(w, g2, [&](const Vec3& q, Real weight, Real n1) {
          const TranslatingPulsatingTerm h = table(x.x() - q.x(), x.y() - q.y(), x.z());
          source += brard * weight * n1 * n1 * h.value;
          normal += brard * weight * n1 * n1 * (nx.x() * h.gradient(0) + nx.y() * h.gradient(1) + nx.z() * h.gradient(2));
        });
        for (int s = 0; s < G; ++s) {
          S[s](i, w.unknown) += m.chi[s][g2] * source;
          L[s](i, w.unknown) += m.chi[s][g2] * normal;
        }
      }
  }
  out.timing.wave_term = seconds_since(t0);
  out.timing.green_evaluations = table.nodes();
  t0 = std::chrono::steady_clock::now();
  std::vector<DenseLU> lu;
  lu.reserve(G);
  for (int s = 0; s < G; ++s) {
    m.add_diagonal(L[s]);
    lu.emplace_back(L[s]);
  }
  out.timing.factorization = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();

  // The steady flow W at the panels and its m-terms. The uniform stream's, m5 = U n3 and
  // m6 = -U n2, go into the normal velocities; the double-body flow's, which need the flow's
  // derivatives on the body, go into the right-hand side by Tuck's theorem instead:
  // -Int G m_k dS = Int n_k W . grad_xi G dS (the Rankine part made once, H's here).
  const Complex iw(0, omega);
  Eigen::MatrixXd W(F, 3), m_terms = Eigen::MatrixXd::Zero(F, D);
  Eigen::MatrixXcd m_rhs;
  if (steady == SteadyFlow::uniform_stream) {
    W.setZero();
    W.col(0).setConstant(-U);
    m_terms.col(4) = U * m.dof_normals.col(2);
    m_terms.col(5) = -U * m.dof_normals.col(1);
  } else {
    m.prepare_double_body();
    W = U * m.double_body_flow;
    m_rhs = Eigen::MatrixXcd::Zero(G * nu, D + H);
#pragma omp parallel for schedule(dynamic, 4)
    for (int I = 0; I < G * nu; ++I) {
      const Vec3 x = m.collocation_point(I / nu, I % nu);
      Eigen::RowVectorXcd row = Eigen::RowVectorXcd::Zero(D);
      for (int J = 0; J < G * nu; ++J) {
        const FlatPanel& p = m.unknown_panels[J / nu][J % nu];
        const TranslatingPulsatingTerm h = table(x.x() - p.centroid.x(), x.y() - p.centroid.y(), x.z() + p.centroid.z());
        const Eigen::Vector3cd grad_xi(-h.gradient(0), -h.gradient(1), h.gradient(2));
        const Vec3 flow = W.row((J / nu) * m.nb + m.parent[J % nu]).transpose();
        const Complex w = p.area * flow.cast<Complex>().dot(grad_xi);
        row += w * m.unknown_dof_normals.row(J).cast<Complex>();
      }
      m_rhs.block(I, 0, 1, D) = row + U * m.double_body_rankine_rhs.row(I).cast<Complex>();
    }
  }
  // Normal velocities per unit displacement, i w n_j + m_j (at the unknowns their panel's m_j;
  // generalised modes get none), then -dphi0/dn.
  const Eigen::MatrixXcd incident_normal = incident_normal_velocity(waves);
  Eigen::MatrixXcd v(G * nu, D + H), v_panels(F, D + H);
  v_panels.leftCols(D) = iw * m.dof_normals.cast<Complex>() + m_terms.cast<Complex>();
  v_panels.rightCols(H) = -incident_normal;
  v.leftCols(D) = iw * m.unknown_dof_normals.cast<Complex>() + m.at_unknowns(m_terms.cast<Complex>());
  v.rightCols(H) = m.at_unknowns(-incident_normal);
  const Eigen::MatrixXcd phi = m.potentials(v, S, lu, m_rhs.size() ? &m_rhs : nullptr);
  // W . grad phi.
  Eigen::MatrixXcd convective = Eigen::MatrixXcd::Zero(F, D + H);
  for (int c = 0; c < 3; ++c) convective += W.col(c).cast<Complex>().asDiagonal() * m.surface_gradient->derivative(c, phi, v_panels);
  // Forces on mode k: -Int p n_k dS, p = -rho (i w + W . grad) phi (n into the fluid).
  const Eigen::VectorXd area = Eigen::Map<const Eigen::VectorXd>(m.areas.data(), F);
  const Eigen::MatrixXcd weighted = (m.dof_normals.transpose() * area.asDiagonal()).cast<Complex>();
  const Eigen::MatrixXcd pressure = -o.water.density * (iw * phi + convective);
  const Eigen::MatrixXcd force = -weighted * pressure;
  // Radiation per unit displacement: F = w^2 A - i w B.
  out.added_mass = force.leftCols(D).real() / (omega * omega);
  out.radiation_damping = -force.leftCols(D).imag() / omega;
  out.radiation_potential = phi.leftCols(D) / iw;
  out.diffraction_potential = phi.rightCols(H);
  out.radiation_pressure = pressure.leftCols(D);
  out.diffraction_pressure = pressure.rightCols(H);
  FrequencyResult incident = incident_integrals(waves);
  out.incident_potential = std::move(incident.incident_potential);
  out.incident_moment = std::move(incident.incident_moment);
  // The incident wave's pressure -rho (i w + W . grad) phi0 = -rho (i omega0 + (W + U x) . grad) phi0:
  // the one of the earth frame and, for the double-body flow, its convection by the steady
  // disturbance (W + U x) . grad phi0 (at the centroids; grad phi0 = phi0 (-i k0 cos b, -i k0 sin b, k0)).
  for (int h = 0; h < H; ++h) {
    Eigen::VectorXcd fk = incident.froude_krylov[h];
    if (steady == SteadyFlow::double_body) {
      const IncidentWave& wave = waves[h];
      const Eigen::Vector3cd slope(Complex(0, -wave.wavenumber * std::cos(wave.direction_rad)),
                                   Complex(0, -wave.wavenumber * std::sin(wave.direction_rad)), wave.wavenumber);
      Eigen::VectorXcd convected(F);
      for (int p = 0; p < F; ++p) {
        const Vec3 disturbance = W.row(p).transpose() + U * Vec3::UnitX();
        convected(p) = incident_wave_potential(wave, m.centroids[p], g, o.water.depth) * disturbance.cast<Complex>().dot(slope);
      }
      fk += o.water.density * (weighted * convected);
    }
    out.diffraction.push_back(force.col(D + h));
    out.froude_krylov.push_back(fk);
    out.excitation.push_back(fk + force.col(D + h));
  }
  out.timing.post_processing = seconds_since(t0);
  return out;
}

}  // namespace seaload
