// The interpolation rule of the encounter-frequency grid (see forward_speed.hpp), exposed for its
// tests: cubic Lagrange interpolation over the nearest nodes, with the resonances' poles divided
// out, and the poles found by AAA rational approximation.
#pragma once
#include <utility>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload::detail {

using Stencil = std::vector<std::pair<size_t, Complex>>;  // (node index, weight)

// Interpolation at w from the increasing nodes: the node itself when w is one (to 1e-12), else
// the four nodes around w (shifted inwards at the ends; all when fewer), by Lagrange's cubic of
// q Q with q(x) = prod (x - p) over the poles p near the stencil, divided by q(w): exact for
// Q = polynomial / q, so a resonance's peak between nodes is not cut off.
Stencil interpolation_stencil(const std::vector<Real>& nodes, Real w, const std::vector<Complex>& poles = {});

// The same at node i from the four nearest other nodes: what the grid predicts there without it.
Stencil leave_one_out_stencil(const std::vector<Real>& nodes, size_t i, const std::vector<Complex>& poles = {});

// The poles of a rational approximation, to `tolerance` of each column's largest value, of the
// functions sampled (rows: the points z, columns: the functions) by the set-valued AAA algorithm
// (Nakatsukasa, Sete & Trefethen 2018, SIAM J. Sci. Comput. 40; Lietaert et al. 2022): only
// those with real part within the points' range and imaginary part below that range's width.
std::vector<Complex> rational_poles(const std::vector<Real>& z, const Eigen::MatrixXcd& f, Real tolerance);

}  // namespace seaload::detail
