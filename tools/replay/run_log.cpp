#include "tools/replay/run_log.hpp"

#include <algorithm>

namespace orchard::replay {

const common::Path* RunLog::tracked_path() const {
  if (paths.empty()) return nullptr;
  std::map<int64_t, int64_t> votes;
  for (const auto& t : tracking) ++votes[t.path_id];
  int64_t best_id = 0;
  int64_t best_votes = 0;
  for (const auto& [id, n] : votes) {
    if (n > best_votes && paths.count(id) != 0) {
      best_id = id;
      best_votes = n;
    }
  }
  if (best_votes > 0) return &paths.at(best_id);
  return &paths.rbegin()->second;
}

double RunLog::duration_s() const {
  double t_max = 0.0;
  auto upd = [&t_max](const auto& v) {
    if (!v.empty()) t_max = std::max(t_max, v.back().t_s);
  };
  upd(drive);
  upd(truth);
  upd(robot_pose);
  upd(gnss);
  upd(chassis);
  upd(tracking);
  upd(status);
  return t_max;
}

}  // namespace orchard::replay
