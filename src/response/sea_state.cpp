// Motions per sea state from the kept cases (see the header).
#include "seaload/response/sea_state.hpp"

#include "seaload/core/errors.hpp"
#include "response/cases.hpp"

namespace seaload {

SeaStateMotions::SeaStateMotions(MotionRaos motions, MotionModel model) : motions_(std::move(motions)), model_(std::move(model)) {
  if (!motions_.solved) throw InputError("motions per sea state need motions solved by this program (their cases' hydrodynamics)");
  model_.linearization.kind = DragLinearization::Kind::sea_state;
}

const MotionRaos& SeaStateMotions::in_sea_state(const std::vector<Real>& spectrum) {
  if (model_.drag.empty()) return motions_;
  if (spectrum.size() != motions_.omega.size())
    throw InputError("a sea state's spectrum needs one value per wave frequency of the motions (" + std::to_string(motions_.omega.size()) +
                     "), found " + std::to_string(spectrum.size()));
  {
    const std::lock_guard<std::mutex> guard(*cache_lock_);
    const auto it = cache_.find(spectrum);
    if (it != cache_.end()) return it->second;
  }
  MotionRaos out = motions_;  // the grid: frequencies, directions, speed, encounter frequencies
  MotionModel model = model_;
  model.linearization.spectrum = spectrum;
  detail::solve_motion_cases(motions_.solved, model, out);
  const std::lock_guard<std::mutex> guard(*cache_lock_);
  const auto [it, inserted] = cache_.emplace(spectrum, std::move(out));
  solves_ += inserted;
  return it->second;
}

}  // namespace seaload
