#include "firmware_host/core/path_progress.hpp"

namespace orchard::firmware {

common::PathProjection PathProgress::project(const common::Path& path,
                                             const Eigen::Vector2d& p_map_m, double back_m,
                                             double ahead_m) {
  const common::PathProjection pr =
      have_hint_ ? path.project_near(p_map_m, s_hint_m_, back_m, ahead_m) : path.project(p_map_m);
  have_hint_ = true;
  s_hint_m_ = pr.s_m;
  return pr;
}

}  // namespace orchard::firmware
