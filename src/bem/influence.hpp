// Influence of one panel's unit source (or dipole) density at a collocation point: the Rankine
// parts 1/r + s/r1 (frequency independent) and the wave part K F(X, V) of the free-surface
// Green function (green/wave_term.hpp).
#pragma once
#include <complex>

#include "seaload/bem/solver.hpp"
#include "seaload/green/finite_depth.hpp"
#include "seaload/green/rankine.hpp"

namespace seaload::bem_detail {

FlatPanel panel_of(const Mesh& mesh, const Face& face);
// Mirror image in the planes whose entry of `signs` is -1 (x -> -x, y -> -y, z -> -z), corners
// reversed when the number of reflections is odd so the normal stays the mirror of the original.
FlatPanel reflected(const FlatPanel& panel, const Vec3& signs);
// Mirror image in the horizontal plane z = z0 (corners reversed).
FlatPanel reflected_in_horizontal_plane(const FlatPanel& panel, Real z0);

// The panel, its image in the free surface, and whether it lies in the free surface (a lid panel).
struct SourcePanel {
  const FlatPanel* panel;
  const FlatPanel* image;   // in the free surface
  bool lid;
  const FlatPanel* bottom;  // image in the sea bed (finite depth), else nullptr
};

// A collocation point: the centroid and normal of a panel.
struct Collocation {
  Vec3 point, normal;
};

// Contributions to the two influence matrices of the formulation:
//   source[i][j] = Int_j G dS at point i;
//   normal[i][j] = potential formulation: -Int_j dG/dn_xi dS (the diagonal 2 pi added by the caller),
//                  source formulation: n_i . grad_i Int_j G dS.
template <class T>
struct Influence {
  T source{}, normal{};
};

// Rankine parts 1/r + image_sign / r1 (+ 1/r2, the sea-bed image, in finite depth). `self`: the collocation point is this panel's centroid
// (the direct dipole is then the principal value, 0). For lid panels the direct and image
// dipoles cancel (d/dzeta (1/r + 1/r1) = 0 at zeta = 0).
// `reference`: the exact formulas at every distance (BemOptions::reference_quadrature).
Influence<Real> rankine_influence(const Collocation& x, const SourcePanel& p, Real image_sign, BemFormulation f, bool self,
                                  bool reference);

// Wave part K F of the infinite-depth Green function at K = omega^2/g. `self` on a lid panel:
// the logarithmic singularity at the collocation point is integrated in polar coordinates.
// In finite depth `depth` adds the smooth depth correction at the panel's centroid.
// `evaluations` counts wave-term calls. `reference`: 64 Gauss points whatever the distance
// (BemOptions::reference_quadrature).
Influence<Complex> wave_influence(const Collocation& x, const SourcePanel& p, Real K, BemFormulation f, bool self,
                                  const FiniteDepthCorrection* depth, long long& evaluations, bool reference);

// Both entries of a pair of panels a, b far enough apart for the one-point rule: b's influence at
// a's collocation point (ab) and a's at b's (ba), from one wave-term evaluation (the wave part
// depends on the horizontal distance and z + zeta only). `pa` and `pb` are images under the same
// symmetry reflection. False (nothing written) when the pair is too close for the one-point rule.
bool wave_influence_pair(const Collocation& xa, const SourcePanel& pb, const Collocation& xb, const SourcePanel& pa, Real K,
                         BemFormulation f, const FiniteDepthCorrection* depth, long long& evaluations, Influence<Complex>& ab,
                         Influence<Complex>& ba);

}  // namespace seaload::bem_detail
