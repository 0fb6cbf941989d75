// The panel solver's state (BemSolver::Impl), shared by its zero-speed solve (solver.cpp) and
// the translating-pulsating forward-speed solve (neumann_kelvin.cpp).
#pragma once
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "bem/dense_lu.hpp"
#include "bem/influence.hpp"
#include "bem/surface_gradient.hpp"
#include "seaload/bem/solver.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/green/translating_pulsating.hpp"

namespace seaload {

namespace bem_detail {
// The body panels' influence at points in the fluid (points x full surface).
struct FieldInfluence {
  Eigen::MatrixXcd dipole, source;
};
}  // namespace bem_detail

using bem_detail::Collocation;
using bem_detail::DenseLU;
using bem_detail::FieldInfluence;
using bem_detail::Influence;
using bem_detail::SourcePanel;
using bem_detail::SurfaceGradient;
using bem_detail::matrix_product;
using bem_detail::transposed_product;

struct BemSolver::Impl {
  BemOptions o;
  int nb = 0, nl = 0, n = 0;  // stored body panels, stored lid panels, unknowns per sub-problem
  // The body's unknowns in the stored part (bem/solver_surface.hpp): nu of them, each a panel or
  // one of a waterline panel's strips, with its panel and its share of the panel's area.
  int nu = 0;
  std::vector<int> parent;
  std::vector<Real> share;
  // The symmetry group as sign vectors (identity first) and the characters chi[s][g] of the
  // sub-problems: s even/odd in y (and x).
  std::vector<Vec3> group;
  std::vector<std::vector<Real>> chi;
  std::vector<std::vector<FlatPanel>> panels, images;  // [g][j], j over the body panels (the outputs' geometry)
  std::vector<std::vector<FlatPanel>> bottom_images;   // [g][j] in finite depth: images in the sea bed
  std::vector<std::vector<FlatPanel>> unknown_panels, unknown_images, unknown_bottom;  // the same over the unknowns [g][u], body then lid
  bool finite_depth() const { return std::isfinite(o.water.depth); }
  std::vector<Eigen::MatrixXd> rankine_source, rankine_normal;  // per sub-problem, n x n
  // Full body surface, index g * nb + j.
  std::vector<Vec3> centroids, normals;
  std::vector<Real> areas;
  Eigen::MatrixXd dof_normals;  // full body panels x dofs: the normal velocity of each mode
  Eigen::MatrixXd unknown_dof_normals;  // the same at the body unknowns (index g * nu + u): the radiation conditions
  // Generalised modes given as fields: (grad u)^T n at each panel (panels x 3 per mode, zero for
  // the others), the variation of u . n over the panel for the Froude-Krylov force.
  Eigen::MatrixXd mode_gradient_normal;
  std::vector<std::string> names;
  // Per-frequency source and system matrices, reused (one solve at a time).
  mutable std::mutex workspace_mutex;
  mutable std::vector<Eigen::MatrixXcd> workspace_source, workspace_system;
  // The translating-pulsating solve's frequency-independent parts (neumann_kelvin.cpp), made on
  // first use: the Rankine matrices of 1/r - 1/r1 over the body unknowns and the derivatives of
  // full-surface panel fields;
  // for the double-body flow, that flow per unit speed at the panels (full surface x 3) and the
  // Rankine part of its m-terms' right-hand side (body collocation points of the full surface x dofs).
  // The box of (X, |Y|, V) over every (collocation point, source point) pair, for H's table
  // (InputError from prepare_speed_parts for a body touching the free surface in the potential
  // formulation).
  mutable TranslatingPulsatingBox speed_box;
  // Visits (X, Y, V) of every pair the solve asks H for: each collocation point against each
  // stored body unknown's centroid and quadrature points and each waterline point, every reflection.
  void for_each_speed_pair(const std::function<void(Real, Real, Real)>& visit) const;
  // A surface-piercing body's waterline: the top edge (a, b) of a stored body unknown.
  struct WaterlineSegment {
    int unknown;
    Vec3 a, b;
  };
  mutable std::vector<WaterlineSegment> waterline;
  // 4-point Gauss along segment w's image under reflection g: visit(point, weight (length
  // element), n1), n1 the x part of its horizontal unit normal into the fluid.
  template <class Visit>
  void for_each_waterline_point(const WaterlineSegment& w, int g, Visit&& visit) const {
    static constexpr Real x4[] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    static constexpr Real w4[] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    const Vec3 a = group[g].cwiseProduct(w.a), b = group[g].cwiseProduct(w.b), n = unknown_panels[g][w.unknown].normal;
    const Real length = (b - a).norm();
    Vec3 normal(b.y() - a.y(), a.x() - b.x(), 0);  // horizontal, across the segment
    normal /= normal.norm();
    if (normal.dot(n) < 0) normal = -normal;
    for (int k = 0; k < 4; ++k) visit(Vec3(0.5 * (a + b) + 0.5 * x4[k] * (b - a)), 0.5 * w4[k] * length, normal.x());
  }
  mutable std::once_flag speed_parts_once, double_body_once;
  mutable std::vector<Eigen::MatrixXd> speed_rankine_source, speed_rankine_normal;
  mutable std::unique_ptr<SurfaceGradient> surface_gradient;
  mutable Eigen::MatrixXd double_body_flow, double_body_rankine_rhs;
  void prepare_speed_parts() const;
  void prepare_double_body() const;
  Vec3 collocation_point(int g, int i) const { return group[g].cwiseProduct(collocations[i].point); }

  int groups() const { return static_cast<int>(group.size()); }
  int full() const { return groups() * nb; }

  std::vector<Collocation> collocations;  // the stored unknowns' centroids and normals
  SourcePanel source(int g, int u) const {  // unknown u (body, then lid) of reflection g
    return {&unknown_panels[g][u], &unknown_images[g][u], u >= nu, finite_depth() ? &unknown_bottom[g][u] : nullptr};
  }
  SourcePanel panel_source(int g, int j) const {  // body panel j of reflection g
    return {&panels[g][j], &images[g][j], false, finite_depth() ? &bottom_images[g][j] : nullptr};
  }

  // Full-surface panel values (groups x nb rows) at the body unknowns (groups x nu rows): a strip
  // takes its panel's.
  Eigen::MatrixXcd at_unknowns(const Eigen::MatrixXcd& v) const {
    if (nu == nb) return v;
    Eigen::MatrixXcd out(groups() * nu, v.cols());
    for (int g = 0; g < groups(); ++g)
      for (int u = 0; u < nu; ++u) out.row(g * nu + u) = v.row(g * nb + parent[u]);
    return out;
  }
  // A sub-problem's unknown values (nu rows) as its panels' (nb rows): the area-weighted mean of the strips.
  Eigen::MatrixXcd at_panels(const Eigen::MatrixXcd& v) const {
    if (nu == nb) return v;
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(nb, v.cols());
    for (int u = 0; u < nu; ++u) out.row(parent[u]) += share[u] * v.row(u);
    return out;
  }

  // Rankine matrices of every sub-problem for image sign +1 (the free-surface Green function's
  // Rankine part, also the omega -> 0 limit) or -1 (the omega -> infinity limit), over `count`
  // unknowns (n, or nb without the lid).
  void rankine_matrices(Real image_sign, int count, std::vector<Eigen::MatrixXd>& S, std::vector<Eigen::MatrixXd>& L) const {
    const int G = groups();
    S.resize(G);
    L.resize(G);
    for (int s = 0; s < G; ++s) {
      S[s].setZero(count, count);
      L[s].setZero(count, count);
    }
    // One thread per block of source panels: the inner loop runs down a column (column-major storage).
#pragma omp parallel for schedule(dynamic, 4)
    for (int j = 0; j < count; ++j)
      for (int g = 0; g < G; ++g) {
        const SourcePanel p = source(g, j);
        for (int i = 0; i < count; ++i) {
          const Influence<Real> r = rankine_influence(collocations[i], p, image_sign, o.formulation, g == 0 && i == j,
                                                      o.reference_quadrature);
          for (int s = 0; s < G; ++s) {
            S[s](i, j) += chi[s][g] * r.source;
            L[s](i, j) += chi[s][g] * r.normal;
          }
        }
      }
  }

  // Projection of full-surface values (panels or unknowns) on sub-problem s (the stored part's rows).
  Eigen::MatrixXcd project(const Eigen::MatrixXcd& v, int s) const {
    const int rows = static_cast<int>(v.rows()) / groups();
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(rows, v.cols());
    for (int g = 0; g < groups(); ++g) out += (chi[s][g] / groups()) * v.middleRows(g * rows, rows);
    return out;
  }

  // Body potentials at the panels (full surface x problems) for the normal velocities v at the
  // unknowns (full surface x problems), given per sub-problem the source matrix S (count x count)
  // and the LU of the system matrix. `rhs` (potential formulation, body collocation points of the
  // full surface x problems): a part of the right-hand side given directly, added to -S v.
  template <class LU>
  Eigen::MatrixXcd potentials(const Eigen::MatrixXcd& v, const std::vector<Eigen::MatrixXcd>& S, const std::vector<LU>& lu,
                              const Eigen::MatrixXcd* rhs = nullptr) const {
    Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(full(), v.cols());
    for (int s = 0; s < groups(); ++s) {
      const Eigen::MatrixXcd vs = project(v, s);
      Eigen::MatrixXcd given;
      if (rhs) given = project(*rhs, s);
      if (vs.norm() == 0 && (!rhs || given.norm() == 0)) continue;  // nothing of this symmetry in the problems
      Eigen::MatrixXcd part;
      if (o.formulation == BemFormulation::potential) {
        // L phi = -S v (v zero on the lid).
        Eigen::MatrixXcd b = -matrix_product(S[s].leftCols(nu), vs);
        if (rhs) b.topRows(nu) += given;
        part = lu[s].solve(b).topRows(nu);
      } else {
        // L sigma = v, phi = S sigma.
        part = matrix_product(S[s], lu[s].solve(vs));
      }
      part = at_panels(part);
      for (int g = 0; g < groups(); ++g) phi.middleRows(g * nb, nb) += chi[s][g] * part;
    }
    return phi;
  }

  // The transpose of the map from panel normal velocities v (full surface x problems, taken at
  // the unknowns by at_unknowns) to panel potentials, applied to l (full surface x functionals):
  // psi with l^T phi = psi^T v for every v, so a functional of any problem's potentials is a dot
  // product with its normal velocities (one transposed solve per functional instead of one per problem).
  template <class LU>
  Eigen::MatrixXcd transposed_potentials(const Eigen::MatrixXcd& l, const std::vector<Eigen::MatrixXcd>& S, const std::vector<LU>& lu) const {
    Eigen::MatrixXcd psi = Eigen::MatrixXcd::Zero(full(), l.cols());
    for (int s = 0; s < groups(); ++s) {
      Eigen::MatrixXcd lp = Eigen::MatrixXcd::Zero(nb, l.cols());  // the transpose of phi's expansion from the part
      for (int g = 0; g < groups(); ++g) lp += chi[s][g] * l.middleRows(g * nb, nb);
      if (lp.norm() == 0) continue;
      Eigen::MatrixXcd ls = Eigen::MatrixXcd::Zero(S[s].rows(), l.cols());
      for (int u = 0; u < nu; ++u) ls.row(u) = share[u] * lp.row(parent[u]);  // at_panels' transpose
      Eigen::MatrixXcd part;
      if (o.formulation == BemFormulation::potential)
        part = -transposed_product(S[s].leftCols(nu), lu[s].solve_transposed(ls));  // (-L^{-1} S)^T
      else
        part = lu[s].solve_transposed(transposed_product(S[s], ls));  // (S L^{-1})^T
      Eigen::MatrixXcd summed = Eigen::MatrixXcd::Zero(nb, l.cols());  // at_unknowns' transpose
      for (int u = 0; u < nu; ++u) summed.row(parent[u]) += part.row(u);
      for (int g = 0; g < groups(); ++g) psi.middleRows(g * nb, nb) += (chi[s][g] / groups()) * summed;  // project's transpose
    }
    return psi;
  }

  // Rows i: -(1/4 pi) (the dipole influence, the source influence) of every body panel at field
  // point i, in the potential formulation's terms (normal = -Int dG/dn_xi), so phi = D phi_S + S dphi/dn.
  bem_detail::FieldInfluence field_influence(Real omega, const std::vector<Vec3>& points) const {
    for (const Vec3& x : points)
      if (x.z() > 1e-9 * (1 + x.norm())) throw InputError("a field point must lie in the water (z <= 0)");
    const Real K = omega * omega / o.water.gravity;
    std::unique_ptr<FiniteDepthCorrection> depth;
    if (finite_depth()) depth = std::make_unique<FiniteDepthCorrection>(K, o.water.depth);
    const int F = full(), P = static_cast<int>(points.size());
    FieldInfluence out{Eigen::MatrixXcd(P, F), Eigen::MatrixXcd(P, F)};
    long long evaluations = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : evaluations)
    for (int i = 0; i < P; ++i) {
      const Collocation x{points[static_cast<size_t>(i)], Vec3::UnitZ()};
      for (int g = 0; g < groups(); ++g)
        for (int j = 0; j < nb; ++j) {
          const SourcePanel p = panel_source(g, j);
          const Influence<Real> r = rankine_influence(x, p, 1.0, BemFormulation::potential, false, o.reference_quadrature);
          const Influence<Complex> w =
              wave_influence(x, p, K, BemFormulation::potential, false, depth.get(), evaluations, o.reference_quadrature);
          out.dipole(i, g * nb + j) = -(r.normal + w.normal) / (4 * pi);
          out.source(i, g * nb + j) = -(r.source + w.source) / (4 * pi);
        }
    }
    return out;
  }

  // The potential formulation's diagonal: 2 pi on the body and -4 pi on the lid. The extended
  // equation (after Lee, Newman & Zhu 1996): lid unknowns phi' with, at lid points,
  //   -4 pi phi' - Int_B phi dG/dn - Int_L phi' dG/dzeta = -Int_B G dphi/dn,
  // the body equation gaining -Int_L phi' dG/dzeta. The true solution has phi' = 0 (the body
  // part at a lid point is Green's identity inside the body: zero). With W the double layer of
  // (phi, phi'), a homogeneous solution gives W = 0 on the body from inside and, with the
  // coefficient -4 pi, dW/dz = 0 on the lid: W vanishes inside, then outside (the exterior
  // Neumann problem is unique), so (phi, phi') = 0 at every frequency.
  void add_diagonal(Eigen::MatrixXcd& L) const {
    if (o.formulation != BemFormulation::potential) return;
    for (int i = 0; i < L.rows(); ++i) L(i, i) += i < nu ? 2 * pi : -4 * pi;
  }

  // omega -> infinity in finite depth: phi = 0 on z = 0 and dphi/dz = 0 on z = -h make an infinite
  // row of images beyond the free-surface and sea-bed ones (the Rankine parts): at zeta - 2nh with
  // sign (-1)^n (n != 0) and at -zeta + 2nh with sign -(-1)^n (n != 0, -1). Taken at the panels'
  // centroids (they are at least a depth away), n up to +-far_images, the last partial sums
  // averaged (the series alternates; its terms pair into dipoles, O(1/n^2)).
  static constexpr int far_images = 24;
  void add_far_images(std::vector<Eigen::MatrixXd>& S, std::vector<Eigen::MatrixXd>& L) const {
    const Real h = o.water.depth;
    const int G = groups();
#pragma omp parallel for schedule(dynamic, 4)
    for (int j = 0; j < nu; ++j)
      for (int g = 0; g < G; ++g) {
        const FlatPanel& p = unknown_panels[g][j];
        for (int i = 0; i < nu; ++i) {
          const Vec3& x = collocations[i].point;
          Real source = 0, normal = 0, last_source = 0, last_normal = 0;
          for (int n = 1; n <= far_images; ++n) {
            last_source = source;
            last_normal = normal;
            for (int sgn : {1, -1}) {
              const int k = sgn * n;
              const Real parity = k % 2 == 0 ? 1.0 : -1.0;
              // Translated (normal kept) and reflected (normal's z turned) images.
              for (int reflected = 0; reflected < 2; ++reflected) {
                if (reflected && k == -1) continue;  // the sea-bed image, a Rankine part
                const Real z = reflected ? -p.centroid.z() + 2 * k * h : p.centroid.z() - 2 * k * h;
                const Real sign = reflected ? -parity : parity;
                const Vec3 c(p.centroid.x(), p.centroid.y(), z), m(p.normal.x(), p.normal.y(), reflected ? -p.normal.z() : p.normal.z());
                const Vec3 d = x - c;
                const Real r = d.norm(), r3 = r * r * r;
                source += sign * p.area / r;
                // Potential formulation: -Int dG/dn_xi; source formulation: n_x . grad_x Int G.
                normal += o.formulation == BemFormulation::potential ? -sign * p.area * m.dot(d) / r3
                                                                     : -sign * p.area * collocations[i].normal.dot(d) / r3;
              }
            }
          }
          source = 0.5 * (source + last_source);
          normal = 0.5 * (normal + last_normal);
          for (int s = 0; s < G; ++s) {
            S[s](i, j) += chi[s][g] * source;
            L[s](i, j) += chi[s][g] * normal;
          }
        }
      }
  }

  Eigen::MatrixXd added_mass_limit(Real image_sign) const {
    std::vector<Eigen::MatrixXd> Sr, Lr;
    rankine_matrices(image_sign, nu, Sr, Lr);
    if (finite_depth()) add_far_images(Sr, Lr);
    std::vector<Eigen::MatrixXcd> S(groups());
    std::vector<Eigen::MatrixXcd> L(groups());
    std::vector<DenseLU> lu;
    for (int s = 0; s < groups(); ++s) {
      S[s] = Sr[s].cast<Complex>();
      L[s] = Lr[s].cast<Complex>();
      add_diagonal(L[s]);
      lu.emplace_back(L[s]);
    }
    const Eigen::MatrixXcd phi = potentials(unknown_dof_normals.cast<Complex>(), S, lu);
    // A_kj = -rho Int phi_j n_k dS (the potentials are real in both limits).
    const Eigen::MatrixXd weighted = dof_normals.transpose() * Eigen::Map<const Eigen::VectorXd>(areas.data(), full()).asDiagonal();
    return -o.water.density * (weighted * phi.real());
  }
};

}  // namespace seaload
