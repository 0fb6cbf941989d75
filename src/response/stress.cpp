// Modal stresses and the RMS von Mises stress (see the header).
#include "seaload/response/stress.hpp"

#include "seaload/core/errors.hpp"

namespace seaload {

std::vector<StressVector> modal_summation(const MotionRaos& m, size_t f, const std::vector<Vec6>& per_mode, const std::string& what) {
  const Eigen::MatrixXcd& xi = m.motion.at(f);
  if (static_cast<long>(per_mode.size()) + 6 != xi.cols())
    throw InputError(what + " has values for " + std::to_string(per_mode.size()) + " modes; the motions have " +
                     std::to_string(xi.cols() - 6) + " generalised modes");
  std::vector<StressVector> out;
  for (long h = 0; h < xi.rows(); ++h) {
    StressVector s = StressVector::Zero();
    for (size_t r = 0; r < per_mode.size(); ++r) s += xi(h, 6 + r) * per_mode[r].cast<Complex>();
    out.push_back(s);
  }
  return out;
}

std::vector<StressVector> stress_rao(const MotionRaos& m, size_t f, const StressPoint& p) {
  return modal_summation(m, f, p.modal_stress, "stress point '" + p.name + "'");
}

Mat6 von_mises_form() {
  Mat6 q = Mat6::Zero();
  q.topLeftCorner<3, 3>() << 1, -0.5, -0.5, -0.5, 1, -0.5, -0.5, -0.5, 1;
  q.bottomRightCorner<3, 3>() = 3 * Mat3::Identity();
  return q;
}

Real von_mises_rms(const std::vector<StressVector>& rao, const std::vector<Real>& weight) {
  if (rao.size() != weight.size()) throw InputError("von Mises RMS: one spectral weight per frequency expected");
  Mat6 covariance = Mat6::Zero();
  for (size_t k = 0; k < rao.size(); ++k) covariance += weight[k] * (rao[k] * rao[k].adjoint()).real();
  return std::sqrt((von_mises_form() * covariance).trace());
}

}  // namespace seaload
