// Numerical building blocks: adaptive quadrature, root bracketing, the standard normal law.
#pragma once
#include <functional>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

// Integral of f over [a, b] by adaptive Gauss-Kronrod (7/15 points), to a relative tolerance
// `rel_tol` of the whole integral (or `abs_tol`, whichever is larger).
Real integrate(const std::function<Real(Real)>& f, Real a, Real b, Real rel_tol = 1e-10, Real abs_tol = 0);

// Weights of the trapezoidal rule over the increasing nodes x: Int f dx ~ sum w_i f(x_i).
std::vector<Real> trapezoidal_weights(const std::vector<Real>& x);

// Root of f in [a, b] where f(a) and f(b) differ in sign (bisection + secant, Brent-like);
// NumericalError if they do not.
Real find_root(const std::function<Real(Real)>& f, Real a, Real b, Real x_tol = 1e-12);

// Wavenumber of linear waves of frequency omega: k tanh(k h) = omega^2 / g (deep water, h
// infinite: k = omega^2 / g).
Real wavenumber(Real omega, Real gravity, Real water_depth);

// Standard normal distribution: cdf, survival function accurate in the far tail, and inverse.
Real normal_cdf(Real x);
Real normal_sf(Real x);  // 1 - cdf, without cancellation for large x
Real normal_quantile(Real p);  // inverse cdf, 0 < p < 1

}  // namespace seaload
