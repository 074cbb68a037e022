#pragma once
/// The planner as an LCM service: a grid (GRID_CHUNK, or a small GRID_MAP) replaces the map, PLAN_REQUEST plans coverage or a
/// goal, and the reply is a PATH plus a PLANNER_STATUS. The LCM-free part (PlannerService)
/// is testable directly; run_service() wires it to an LCM URL.

#include <orchard/grid_map_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "common/path.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/grid_chunks.hpp"
#include "lcm_adapt/reject_counters.hpp"
#include "lcm_adapt/signing.hpp"
#include "planner/app/planner_config.hpp"
#include "planner/core/field.hpp"
#include "planner/core/planner.hpp"

namespace orchard::planner::app {

/// Signatures (lcm_adapt/signing.hpp): with `key`, GRID_MAP and PLAN_REQUEST must verify and
/// PATH_CHUNKs go out signed as link kLinkPlanner; without one (and not insecure) both inputs
/// are refused, `key_error` saying why; `insecure` (--insecure) accepts and sends unsigned.
using ServiceSecurity = lcm_adapt::LinkSecurity;

class PlannerService {
 public:
  /// `rows` empty: rows are detected from each map.
  PlannerService(AppConfig config, std::vector<Row> rows);

  /// Installs a new map (GRID_MAP or a file); returns an error message or nullopt.
  std::optional<std::string> set_map(const common::OccupancyGrid& grid);
  /// The same from a message (malformed messages are rejected and counted).
  std::optional<std::string> on_grid(const orchard::grid_map_t& msg);
  /// GRID_MAP bytes as received (validated by lcm_adapt; refusals counted on `channel`).
  std::optional<std::string> on_grid_bytes(const void* buf, std::size_t len,
                                           const std::string& channel);
  /// One GRID_CHUNK as received: a grid whose last chunk this is replaces the map.
  struct ChunkOutcome {
    bool installed = false;            ///< a whole grid arrived and is the map now
    std::optional<std::string> error;  ///< refused chunk or grid (counted on `channel`)
  };
  ChunkOutcome on_grid_chunk_bytes(const void* buf, std::size_t len, const std::string& channel);
  /// Checks GRID_MAP and PLAN_REQUEST signatures from now on (unless `s.insecure`).
  void set_security(const ServiceSecurity& s);
  /// Why `m` on `channel` is refused (counted), or nullopt when its signature verifies (or
  /// the service is insecure). `m` is unchanged.
  template <class Msg>
  std::optional<std::string> authenticate(const std::string& channel, Msg& m) {
    if (!verifier_) return std::nullopt;
    const lcm_adapt::SigVerdict v = verifier_->verify(channel, m, lcm_adapt::signing_now_10us());
    if (v.ok()) return std::nullopt;
    rejects_.count(channel, v.detail);
    return v.detail;
  }
  /// The status answering a PLAN_REQUEST refused for `why` (no plan, no path).
  orchard::planner_status_t refusal(const orchard::plan_request_t& req, const std::string& why,
                                    int64_t utime) const;
  /// Counts a refused message on `channel`; true when it should be logged.
  bool reject(const std::string& channel, const std::string& why) {
    return rejects_.count(channel, why);
  }

  struct Reply {
    orchard::planner_status_t status;
    std::optional<common::Path> path;  ///< published as PATH_CHUNKs under status.path_id
  };
  /// Plans for a request; never throws for bad requests (the status says why).
  Reply on_request(const orchard::plan_request_t& req, int64_t utime);

  bool have_map() const { return planner_ != nullptr; }
  const std::optional<common::Path>& latest_path() const { return latest_; }
  int64_t latest_path_id() const { return latest_path_id_; }
  std::size_t rejected_messages() const { return static_cast<std::size_t>(rejects_.total()); }
  const lcm_adapt::RejectCounters& rejects() const { return rejects_; }
  const lcm_adapt::Limits& limits() const { return limits_; }
  const std::string& field_report() const { return field_report_; }
  /// The site datum every path is in (stamped into PATH_CHUNK).
  const common::Datum& datum() const { return config_.datum; }

 private:
  AppConfig config_;
  std::vector<Row> fixed_rows_;
  std::unique_ptr<Planner> planner_;
  std::optional<FieldLayout> field_;
  std::string field_report_;
  std::optional<common::Path> latest_;
  int64_t latest_path_id_ = 0;
  int64_t next_path_id_ = 1;
  /// The last request answered: a client re-sending it (it had not heard the answer yet) gets
  /// the same answer and path id, not a second plan that would replace the first under it.
  std::optional<std::pair<int64_t, Reply>> answered_;
  lcm_adapt::Limits limits_;
  lcm_adapt::RejectCounters rejects_;
  lcm_adapt::GridAssembler grid_chunks_{limits_};
  std::optional<lcm_adapt::Verifier> verifier_;  ///< nullopt: insecure
};

/// Serves on `lcm_url` until `stop` becomes true; returns a process exit code. `sim_clock`:
/// replies are stamped with SIM_CLOCK time (lcm_adapt/sim_time.hpp; simulation only).
int run_service(PlannerService& service, const std::string& lcm_url, double republish_period_s,
                const std::atomic<bool>& stop, bool sim_clock,
                const ServiceSecurity& security);

}  // namespace orchard::planner::app
