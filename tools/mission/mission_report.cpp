#include "tools/mission/mission_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/grid_map.hpp"
#include "common/plot.hpp"
#include "common/map_server_io.hpp"

namespace orchard::mission {
namespace {

const char* state_name(int s) {
  static const char* names[] = {"IDLE", "FOLLOWING", "PAUSED", "FINISHED", "ESTOP", "FAULT", "STOPPING"};
  return (s >= 0 && s <= 6) ? names[s] : "?";
}

// The scalar entries of a JSON summary as Markdown table rows (nested objects flattened).
void json_rows(const nlohmann::json& j, const std::string& prefix, std::ostringstream& md) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      json_rows(*it, key, md);
    } else if (it->is_number_float()) {
      md << "| " << key << " | " << std::setprecision(6) << it->get<double>() << " |\n";
    } else if (it->is_primitive()) {
      md << "| " << key << " | " << it->dump() << " |\n";
    }
  }
}

void summary_section(const std::string& title, const std::string& path, std::ostringstream& md) {
  md << "\n## " << title << "\n\n";
  std::ifstream in(path);
  if (!in) {
    md << "(no summary: " << path << " is missing)\n";
    return;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    md << "| figure | value |\n|---|---|\n";
    json_rows(j, "", md);
  } catch (const nlohmann::json::exception& e) {
    md << "(" << path << " is not valid JSON: " << e.what() << ")\n";
  }
}

std::string datum_caption(const MissionFacts& f, const common::OccupancyGrid& g) {
  char b[200];
  std::snprintf(b, sizeof b,
                "map frame ENU at datum %.5f N, %.5f E, h %.1f m (WGS84); grid %.2f m/cell",
                f.datum_latitude_deg, f.datum_longitude_deg, f.datum_height_m, g.resolution_m);
  return f.datum_known ? std::string(b)
                       : "map frame ENU (datum unknown); grid " + std::to_string(g.resolution_m) +
                             " m/cell";
}

void render_map(const std::string& grid_yaml, const MissionFacts& f, const std::string& png) {
  const common::OccupancyGrid g = common::read_map_server(grid_yaml);
  common::PlotConfig cfg;
  const double aspect = g.height_m() / std::max(g.width_m(), 1e-9);
  cfg.width_px = 1100;
  cfg.height_px = std::clamp(static_cast<int>(std::lround(900 * aspect)) + 180, 500, 1400);
  cfg.title = "Mission: mapped grid, planned coverage path and driven track";
  cfg.caption = {datum_caption(f, g),
                 "grid cells: black occupied, white free, grey unknown (or outside the map)"};
  cfg.x_label = "east x [m]";
  cfg.y_label = "north y [m]";
  cfg.equal_aspect = true;
  cfg.map_decorations = true;
  common::Plot plot(cfg);
  plot.add_grid(g);
  std::vector<double> px, py, dx, dy;
  for (const Eigen::Vector2d& p : f.planned_m) px.push_back(p.x()), py.push_back(p.y());
  for (const Eigen::Vector2d& p : f.driven_m) dx.push_back(p.x()), dy.push_back(p.y());
  if (!px.empty()) plot.add_line(px, py, {40, 90, 230}, "planned path", 5);
  if (!dx.empty()) plot.add_line(dx, dy, {230, 40, 40}, "driven (truth)", 2);
  plot.save(png);
}

}  // namespace

std::string write_report(const std::string& out_dir, const MissionFacts& f) {
  std::ostringstream md;
  md << std::fixed;
  md << "# Orchard mission report\n\n";
  md << "Simulated mission: vineyard world, mapping drive, SLAM, coverage plan on the mapped "
        "grid, pure-pursuit tracking on simulated RTK, over LCM (" << f.lcm_url << ").\n"
     << "Wall time " << std::setprecision(0) << f.wall_s << " s.\n";

  md << "\n## Result\n\n";
  md << "- Drive: " << (f.drive.finished ? "FINISHED" : "NOT FINISHED (" + f.drive.reason + ")")
     << ", controller state " << state_name(f.drive.last.state) << ", s = "
     << std::setprecision(1) << f.drive.last.s_m << " of " << f.drive.last.path_length_m
     << " m in " << std::setprecision(0) << f.drive.last.sim_s << " s simulated, "
     << f.drive.last.elapsed_s << " s wall ("
     << std::setprecision(1) << (f.drive.last.elapsed_s > 0 ? f.drive.last.sim_s / f.drive.last.elapsed_s : 0.0)
     << "x real time; " << (f.fast ? "lockstep simulated time, --fast" : "real time") << ")\n";
  md << "- START to FINISHED on the controller's clock (" << (f.fast ? "SIM_CLOCK" : "wall")
     << "): ";
  if (f.drive.controller_drive_s() >= 0.0) {
    md << std::setprecision(1) << f.drive.controller_drive_s() << " s";
  } else {
    md << "not both seen";
  }
  md << "; START sent " << f.drive.starts_sent << "x, " << f.drive.heartbeats_sent
     << " heartbeats (every 0.2 s of " << (f.fast ? "simulated" : "wall") << " time)\n";
  md << "- Plan: " << (f.plan.success ? "ok" : "failed") << ", path " << f.plan.path_id << ", "
     << std::setprecision(1) << f.plan.length_m << " m, " << f.plan.lanes_covered
     << " lanes, " << f.plan.samples << " samples, max |kappa| " << std::setprecision(3)
     << f.plan.max_abs_curvature_radpm << " 1/m, planned in " << f.plan.planning_time_s
     << " s; " << f.plan.message << "\n";
  md << "- Lanes: " << f.plan.lanes_covered << " covered of " << f.plan.lanes_requested
     << " requested, " << f.plan.skipped.size() << " skipped; turns: " << f.plan.turn_summary << "\n";
  for (const auto& [lane, why] : f.plan.skipped) md << "  - lane " << lane << " skipped: " << why << "\n";
  md << "- Start pose: (" << std::setprecision(2) << f.start.x_m << ", " << f.start.y_m
     << ") m, yaw " << f.start.yaw_rad << " rad\n";

  if (!f.stages.empty()) {
    md << "\n## Stages\n\n| stage | wall s | CPU s |\n|---|---|---|\n";
    for (const StageTime& t : f.stages) {
      md << "| " << t.name << " | " << std::setprecision(1) << t.wall_s << " | ";
      if (t.cpu_s >= 0.0) md << t.cpu_s; else md << "-";
      md << " |\n";
    }
  }

  md << "\n## Tracking (the paper's Table 2 layout; truth position vs path)\n\n```\n"
     << f.eval_text << "```\n\n![tracking](tracking_lateral.png) ![xy](tracking_xy.png)\n";

  md << "\n## Controller loop timing (last CONTROLLER_STATUS)\n\n"
     << "| rate Hz | cycles | overruns | jitter p50/p99/max us | compute p50/p99/max us |\n"
     << "|---|---|---|---|---|\n| " << std::setprecision(0) << f.timing.rate_hz << " | "
     << f.timing.cycles << " | " << f.timing.overruns << " | " << std::setprecision(1)
     << f.timing.jitter_p50_us << " / " << f.timing.jitter_p99_us << " / "
     << f.timing.jitter_max_us << " | " << f.timing.compute_p50_us << " / "
     << f.timing.compute_p99_us << " / " << f.timing.compute_max_us << " |\n";

  summary_section("Mapping (orchard-mapper summary: SLAM trajectory error and grid IoU vs truth)",
                  f.map_dir + "/summary.json", md);
  summary_section("World and mapping drive (orchard-vineyard summary)",
                  f.world_dir + "/summary.json", md);

  const std::string grid_yaml = f.map_dir + "/grid.yaml";
  md << "\n## Map\n\n";
  try {
    render_map(grid_yaml, f, out_dir + "/map.png");
    md << "![map](map.png)\n";
  } catch (const std::exception& e) {
    md << "(no map picture: " << e.what() << ")\n";
  }
  md << "\nFiles: world " << f.world_dir << ", map " << f.map_dir << ", LCM log " << f.mission_log
     << " (open with tools/lcm-spy.sh or orchard-replay); the same run for Foxglove: "
     << "mission.mcap (docs/operations.md, \"Foxglove\").\n";

  const std::string text = md.str();
  const std::string path = out_dir + "/report.md";
  common::write_file_atomically(path, text);
  return text;
}

}  // namespace orchard::mission
