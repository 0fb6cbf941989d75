// Stresses from generalised modes by modal summation, sigma = sum_r p_r sigma_r (the six
// components sigma_xx, sigma_yy, sigma_zz, tau_xy, tau_yz, tau_zx of each mode per unit modal
// amplitude at a point), and the statistics of the von Mises stress, which is not a linear
// response: its mean square in a sea state is E[sigma_vm^2] = tr(Q Sigma), Q the quadratic form
// sigma_vm^2 = sigma^T Q sigma and Sigma the covariance of the six components,
// Sigma_ab = Int Re(H_a conj(H_b)) S d omega (Segalman, Fulcher, Reese & Field 2000, "An efficient
// method for calculating RMS von Mises stress in a random vibration environment", J. Sound Vib.
// 230). Never |RAO| of an equivalent stress.
#pragma once
#include <string>
#include <vector>

#include "seaload/response/motions.hpp"

namespace seaload {

using StressVector = Eigen::Matrix<Complex, 6, 1>;

struct StressPoint {
  std::string name;
  std::vector<Vec6> modal_stress;  // per generalised mode, Pa per unit modal amplitude
};

// Modal summation sum_r p_r v_r of any six-component quantity given per unit amplitude of each
// generalised mode (stresses; or the loads at a section from the structural model's modal loads,
// Bishop & Price's M = sum_r p_r M_r), per wave direction at frequency index f. `what` names the
// quantity in the error when the count of modes differs.
std::vector<StressVector> modal_summation(const MotionRaos& motions, size_t f, const std::vector<Vec6>& per_mode,
                                          const std::string& what);

// The stress components per metre of wave amplitude at frequency index f, per wave direction.
std::vector<StressVector> stress_rao(const MotionRaos& motions, size_t f, const StressPoint& point);

// Q with sigma_vm^2 = sigma^T Q sigma for (sxx, syy, szz, txy, tyz, tzx).
Mat6 von_mises_form();

// RMS von Mises stress sqrt(tr(Q Sigma)) from the components' transfer functions at the
// quadrature nodes (one per frequency) and the spectrum's weights there (S(omega) d omega).
Real von_mises_rms(const std::vector<StressVector>& rao, const std::vector<Real>& spectral_weight);

}  // namespace seaload
