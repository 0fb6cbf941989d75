#include "seaload/core/numerics.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "seaload/core/errors.hpp"

namespace seaload {

namespace {

// Gauss-Kronrod 7/15 nodes and weights on [-1, 1] (Kronrod 1965; as in QUADPACK's qk15).
const Real xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                     0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                     0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                     0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
const Real wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                     0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                     0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                     0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
const Real wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Segment {
  Real a, b, value, error;
};

Segment gauss_kronrod(const std::function<Real(Real)>& f, Real a, Real b) {
  const Real c = 0.5 * (a + b), h = 0.5 * (b - a);
  const Real fc = f(c);
  Real kronrod = fc * wgk[7], gauss = fc * wg[3];
  for (int j = 0; j < 7; ++j) {
    const Real fsum = f(c - h * xgk[j]) + f(c + h * xgk[j]);
    kronrod += wgk[j] * fsum;
    if (j % 2 == 1) gauss += wg[j / 2] * fsum;
  }
  return {a, b, kronrod * h, std::abs((kronrod - gauss) * h)};
}

}  // namespace

Real integrate(const std::function<Real(Real)>& f, Real a, Real b, Real rel_tol, Real abs_tol) {
  if (a == b) return 0;
  std::vector<Segment> segments{gauss_kronrod(f, a, b)};
  for (int it = 0; it < 2000; ++it) {
    Real total = 0, error = 0;
    size_t worst = 0;
    for (size_t i = 0; i < segments.size(); ++i) {
      total += segments[i].value;
      error += segments[i].error;
      if (segments[i].error > segments[worst].error) worst = i;
    }
    if (error <= std::max(abs_tol, rel_tol * std::abs(total)) || error == 0) return total;
    const Segment s = segments[worst];
    const Real mid = 0.5 * (s.a + s.b);
    segments[worst] = gauss_kronrod(f, s.a, mid);
    segments.push_back(gauss_kronrod(f, mid, s.b));
  }
  Real total = 0;
  for (const auto& s : segments) total += s.value;
  return total;
}

Real find_root(const std::function<Real(Real)>& f, Real a, Real b, Real x_tol) {
  Real fa = f(a), fb = f(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  if ((fa > 0) == (fb > 0)) throw NumericalError("find_root: the function has the same sign at both ends of the bracket");
  // Illinois variant of regula falsi (Dowell & Jarratt 1971): superlinear, and the bracket is kept.
  int side = 0;
  for (int it = 0; it < 200; ++it) {
    const Real x = (a * fb - b * fa) / (fb - fa);
    if (std::abs(b - a) <= x_tol * std::max(1.0, std::abs(a) + std::abs(b))) return x;
    const Real fx = f(x);
    if (fx == 0) return x;
    if ((fx > 0) == (fb > 0)) {
      b = x, fb = fx;
      if (side == -1) fa /= 2;
      side = -1;
    } else {
      a = x, fa = fx;
      if (side == 1) fb /= 2;
      side = 1;
    }
    if (std::abs(b - a) <= x_tol * std::max(1.0, std::abs(a) + std::abs(b))) return 0.5 * (a + b);
  }
  return 0.5 * (a + b);
}

Real normal_cdf(Real x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
Real normal_sf(Real x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); }

Real normal_quantile(Real p) {
  if (!(p > 0 && p < 1)) throw NumericalError("normal_quantile: p must be in (0, 1)");
  // Acklam's rational approximation (relative error 1.15e-9), then two Newton steps on erfc.
  static const Real a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                           1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const Real b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                           6.680131188771972e+01, -1.328068155288572e+01};
  static const Real c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                           -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const Real d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
  const Real plow = 0.02425;
  Real x;
  if (p < plow) {
    const Real q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p <= 1 - plow) {
    const Real q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const Real q = std::sqrt(-2 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  for (int i = 0; i < 2; ++i) {  // Newton on the side of the tail that keeps precision
    const Real err = p < 0.5 ? normal_cdf(x) - p : (1 - p) - normal_sf(x);
    const Real pdf = std::exp(-0.5 * x * x) / std::sqrt(2 * pi);
    x -= err / pdf;
  }
  return x;
}

std::vector<Real> trapezoidal_weights(const std::vector<Real>& x) {
  std::vector<Real> w(x.size(), 0.0);
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    const Real half = 0.5 * (x[i + 1] - x[i]);
    w[i] += half;
    w[i + 1] += half;
  }
  return w;
}

Real wavenumber(Real omega, Real gravity, Real h) {
  const Real K = omega * omega / gravity;
  if (std::isinf(h)) return K;
  // k tanh(kh) - K increases in k; the root lies between K and K + sqrt(K/h) (tanh x >= x/(1+x)).
  return find_root([&](Real k) { return k * std::tanh(k * h) - K; }, 0.0, K + std::sqrt(K / h) + 1 / h, 1e-14);
}

}  // namespace seaload
