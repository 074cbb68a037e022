#include "planner/core/reasons.hpp"

#include <sstream>

namespace orchard::planner {

std::string xy(const Eigen::Vector2d& p_m) {
  std::ostringstream os;
  os.precision(2);
  os << std::fixed << "(" << p_m.x() << ", " << p_m.y() << ")";
  return os.str();
}

std::optional<std::string> why_not_free(const CostMap& map, const std::string& name,
                                        const Eigen::Vector2d& p_m) {
  const std::string at = name + " " + xy(p_m);
  if (!map.grid().contains(p_m.x(), p_m.y())) return at + " lies outside the map";
  if (!map.is_free_m(p_m)) return at + " lies inside an obstacle or its inflation";
  return std::nullopt;
}

}  // namespace orchard::planner
