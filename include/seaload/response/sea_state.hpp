// RAOs that depend on the sea state: with the drag linearized stochastically
// (B = 1/2 rho Cd A sqrt(8/pi) sigma_w, viscous.hpp) the motions differ from one sea state to the
// next, so statistics over a scatter diagram need them per sea state. The equations of motion are
// solved again from motions already solved (they keep every case's hydrodynamics: no new panel
// solve), once per distinct sea state, and kept.
#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "seaload/response/motions.hpp"

namespace seaload {

class SeaStateMotions {
 public:
  // `motions` solved with `model` (by solve_motions or solve_motions_at_speed); the model's drag
  // is linearized anew in each sea state asked for.
  SeaStateMotions(MotionRaos motions, MotionModel model);
  // The motions in the sea state of spectrum S(omega0) given at the motions' wave frequencies
  // (m^2 s/rad), each heading long-crested. Without drag strips they do not depend on it: the
  // motions given. Safe to call from several threads at once.
  const MotionRaos& in_sea_state(const std::vector<Real>& spectrum);
  int solves() const { return solves_; }  // sea states solved so far (the rest came from the cache)

 private:
  MotionRaos motions_;
  MotionModel model_;
  std::map<std::vector<Real>, MotionRaos> cache_;  // its entries stay in place as it grows
  int solves_ = 0;
  std::unique_ptr<std::mutex> cache_lock_ = std::make_unique<std::mutex>();
};

}  // namespace seaload
