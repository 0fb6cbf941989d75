// Numeric vocabulary used everywhere in seaload (SI units inside).
#pragma once
#include <Eigen/Dense>
#include <complex>
#include <limits>

namespace seaload {

using Real = double;
using Complex = std::complex<double>;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// a x b of complex amplitudes. (Eigen's cross() conjugates its result for complex vectors, which
// is not the cross product of two complex amplitudes.)
inline Eigen::Vector3cd complex_cross(const Eigen::Vector3cd& a, const Eigen::Vector3cd& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

constexpr Real pi = 3.14159265358979323846;
constexpr Real hours_per_year = 365.25 * 24;  // Julian year, for return periods

// Defaults for sea water and gravity; every stage takes them as settings.
constexpr Real default_water_density = 1025.0;  // kg/m^3
constexpr Real default_gravity = 9.81;          // m/s^2

// The water a body floats in, as every stage takes it (solver, hydrostatics, database files).
struct WaterProperties {
  Real density = default_water_density;               // kg/m^3
  Real gravity = default_gravity;                     // m/s^2
  Real depth = std::numeric_limits<Real>::infinity();  // m; the sea bed at z = -depth
};

}  // namespace seaload
