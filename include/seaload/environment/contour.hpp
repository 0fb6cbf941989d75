// Environmental (extreme-value) contours of a joint Hs-T model for a return period and a
// sea-state duration: IFORM and ISORM (Rosenblatt transform to standard normal space, a circle
// of radius beta there) and the highest-density contour (Haselsteiner et al. 2017).
#pragma once
#include <string>
#include <vector>

#include "seaload/environment/joint_model.hpp"

namespace seaload {

enum class ContourMethod { iform, isorm, highest_density };
template <>
struct EnumNames<ContourMethod> {
  static const std::vector<std::pair<ContourMethod, const char*>>& list() {
    static const std::vector<std::pair<ContourMethod, const char*>> v = {{ContourMethod::iform, "iform"}, {ContourMethod::isorm, "isorm"}, {ContourMethod::highest_density, "hdc"}};
    return v;
  }
};
ContourMethod contour_method_from_string(const std::string& s);  // iform | isorm | hdc

struct EnvironmentalContour {
  ContourMethod method = ContourMethod::iform;
  Real exceedance_probability = 0;  // per sea state: duration / return period
  Real beta = 0;                    // radius in standard normal space (IFORM, ISORM)
  Real density_level = 0;           // f(h, t) on the contour (highest density)
  std::vector<std::pair<Real, Real>> points;  // (Hs m, T s), closed polygon in order
  Real max_hs = 0, t_at_max_hs = 0, max_t = 0, hs_at_max_t = 0;
};

// InputError if the return period is not longer than the sea-state duration.
EnvironmentalContour environmental_contour(const JointModel& model, Real return_period_years, Real duration_hours,
                                           ContourMethod method, int points = 360);

}  // namespace seaload
