#include "seaload/design/contour_line.hpp"

#include "seaload/core/errors.hpp"

namespace seaload {

std::vector<ContourLineValue> contour_line_values(const std::vector<std::pair<Real, Real>>& points, PeriodKind kind,
                                                  const LongTermSetup& setup,
                                                  const std::function<std::vector<TransferFunction>(const WaveSpectrum&)>& in_sea_state,
                                                  const ShortTermDesignOptions& options) {
  if (points.empty()) throw InputError("the contour-line method needs a contour with points");
  std::vector<std::vector<ContourLineValue>> at(points.size());  // [point][response]
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic)
  for (size_t i = 0; i < points.size(); ++i) {
    try {
      const auto [hs, period] = points[i];
      const SpectrumPtr sea = sea_state_spectrum(setup, hs, period, kind);
      const std::vector<TransferFunction> tfs = in_sea_state(*sea);
      for (const TransferFunction& tf : tfs) {
        ContourLineValue best{tf.name(), 0, hs, period, 0, 0};
        for (const ShortTermDesignRow& row : short_term_design_rows({tf}, *sea, "", options))
          if (row.fractile_extreme > best.value) best.value = row.fractile_extreme, best.heading_deg = row.heading_deg, best.speed_kn = row.speed_kn;
        at[i].push_back(best);
      }
    } catch (...) {
#pragma omp critical
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  std::vector<ContourLineValue> out = at.front();
  for (const auto& values : at)
    for (size_t k = 0; k < values.size() && k < out.size(); ++k)
      if (values[k].value > out[k].value) out[k] = values[k];
  return out;
}

}  // namespace seaload
