#pragma once
/// The planner as an LCM service: GRID_MAP replaces the map, PLAN_REQUEST plans coverage or a
/// goal, and the reply is a PATH plus a PLANNER_STATUS. The LCM-free part (PlannerService)
/// is testable directly; run_service() wires it to an LCM URL.

#include <orchard/grid_map_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "planner/app/planner_config.hpp"
#include "planner/core/field.hpp"
#include "planner/core/planner.hpp"

namespace orchard::planner::app {

class PlannerService {
 public:
  /// `rows` empty: rows are detected from each map.
  PlannerService(AppConfig config, std::vector<Row> rows);

  /// Installs a new map (GRID_MAP or a file); returns an error message or nullopt.
  std::optional<std::string> set_map(const common::OccupancyGrid& grid);
  /// The same from a message (malformed messages are rejected and counted).
  std::optional<std::string> on_grid(const orchard::grid_map_t& msg);

  struct Reply {
    orchard::planner_status_t status;
    std::optional<orchard::path_t> path;
  };
  /// Plans for a request; never throws for bad requests (the status says why).
  Reply on_request(const orchard::plan_request_t& req, int64_t utime);

  bool have_map() const { return planner_ != nullptr; }
  const std::optional<orchard::path_t>& latest_path() const { return latest_; }
  std::size_t rejected_messages() const { return rejected_; }
  const std::string& field_report() const { return field_report_; }

 private:
  AppConfig config_;
  std::vector<Row> fixed_rows_;
  std::unique_ptr<Planner> planner_;
  std::optional<FieldLayout> field_;
  std::string field_report_;
  std::optional<orchard::path_t> latest_;
  int64_t next_path_id_ = 1;
  /// The last request answered: a client re-sending it (it had not heard the answer yet) gets
  /// the same answer and path id, not a second plan that would replace the first under it.
  std::optional<std::pair<int64_t, Reply>> answered_;
  std::size_t rejected_ = 0;
};

/// Serves on `lcm_url` until `stop` becomes true; returns a process exit code.
int run_service(PlannerService& service, const std::string& lcm_url, double republish_period_s,
                const std::atomic<bool>& stop);

}  // namespace orchard::planner::app
