#pragma once
/// Progress along the tracked path: the projection of the robot, searched near the last one
/// so that it stays on this leg of a U-turn and does not jump to the neighbouring lane. The one
/// home of that hinted search for every tracking law (pure pursuit, lateral LQR).

#include <Eigen/Core>

#include "common/path.hpp"

namespace orchard::firmware {

class PathProgress {
 public:
  /// Start again (new path). `s_hint_m` > 0: search near that arc length first [m].
  void reset(double s_hint_m = 0.0) {
    have_hint_ = s_hint_m > 0.0;
    s_hint_m_ = s_hint_m;
  }
  /// Search the whole path next time (after a large jump).
  void relocalise() { have_hint_ = false; }

  /// The projection of `p_map_m`: over [hint - back_m, hint + ahead_m] when a hint is held,
  /// else over the whole path; the result becomes the next hint. Allocation-free.
  common::PathProjection project(const common::Path& path, const Eigen::Vector2d& p_map_m,
                                 double back_m, double ahead_m);

 private:
  bool have_hint_ = false;
  double s_hint_m_ = 0.0;
};

}  // namespace orchard::firmware
