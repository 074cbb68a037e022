#include "tools/mission/mission_steps.hpp"

#include <yaml-cpp/yaml.h>

#include <sys/resource.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/angles.hpp"
#include "common/config.hpp"
#include "common/path_csv.hpp"
#include "lcm_adapt/signing.hpp"
#include "tools/mission/mission_link.hpp"
#include "tools/mission/mission_report.hpp"
#include "tools/mission/process_group.hpp"

namespace fs = std::filesystem;

namespace orchard::mission {
namespace {

constexpr int kSteps = 7;
// Sweeps recorded per second on the paper plot's mapping drive (--paper-plot --whole-field):
// one every 3 m at 1.5 m/s. orchard-mapper seeds each sweep's registration from the RTK fix in
// the log, so it keeps track at this spacing (small world: ATE 0.020 m, grid IoU 0.832 at 3 m;
// on a constant-velocity guess it lost track beyond 0.3 m).
constexpr const char* kPlotRecordRateHz = "0.5";

void banner(int step, const std::string& what) {
  std::cout << "\n[" << step << "/" << kSteps << "] " << what << std::endl;
}

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  // Progress bars redraw with '\r': keep the newest frame.
  const auto cr = last.rfind('\r');
  return cr == std::string::npos ? last : last.substr(cr + 1);
}

std::string tail(const std::string& path, int lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::ostringstream os;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0;
       i < all.size(); ++i) {
    os << "    " << all[i] << "\n";
  }
  return os.str();
}

// CPU time (user + system) of every reaped child so far [s].
double children_cpu_s() {
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

struct Context {
  const MissionOptions& opt;
  const std::function<bool()>& stop;
  ProcessGroup group;
  std::string work, logs, report;
  std::string lcm_url;
  std::string key_file;  ///< this run's signing key (work/lcm.key, mode 0600)

  std::string exe(const std::string& rel) const {
    const std::string p = opt.build_dir + "/" + rel;
    if (access(p.c_str(), X_OK) != 0) {
      throw std::runtime_error(p + " is missing: build the project first (tools/build.sh)");
    }
    return p;
  }
  std::string config(const std::string& name) const {
    return opt.source_dir + "/config/" + name;
  }

  std::vector<StageTime> stages;  ///< batch stages: wall and CPU time

  // Runs a batch tool to completion, echoing its newest log line every few seconds; its wall
  // time and CPU time (user + system of the reaped child) go to `stages`.
  void run_batch(const std::string& name, std::vector<std::string> argv, double timeout_s) {
    const std::string log = logs + "/" + name + ".log";
    const double cpu0 = children_cpu_s();
    const pid_t pid = group.start({name, std::move(argv), log});
    const auto start = std::chrono::steady_clock::now();
    std::string shown;
    while (true) {
      if (auto e = group.wait(pid, std::chrono::milliseconds(2000))) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stages.push_back({name, wall, children_cpu_s() - cpu0});
        if (e->exit_code == 0 && e->signal == 0) {
          std::cout << "    " << name << ": done in " << std::fixed << std::setprecision(1) << wall
                    << " s wall, " << stages.back().cpu_s << " s CPU" << std::endl;
          return;
        }
        throw std::runtime_error(name + " failed (" + describe(*e) + "); last lines of " + log +
                                 ":\n" + tail(log, 15));
      }
      if (stop()) {
        group.stop(pid);
        throw std::runtime_error("interrupted during " + name);
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (t > timeout_s) {
        group.stop(pid);
        throw std::runtime_error(name + " did not finish within " + std::to_string(timeout_s) + " s");
      }
      const std::string line = last_line(log);
      if (!line.empty() && line != shown) {
        std::cout << "    " << name << ": " << line.substr(0, 150) << std::endl;
        shown = line;
      }
    }
  }

  pid_t start_service(const std::string& name, std::vector<std::string> argv) {
    const std::string log = logs + "/" + name + ".log";
    const pid_t pid = group.start({name, std::move(argv), log});
    std::cout << "    started " << name << " (pid " << pid << ", log " << log << ")" << std::endl;
    return pid;
  }

  void check_alive(pid_t pid) {
    const ChildExit e = group.poll(pid);
    if (e.exited) {
      const std::string log = logs + "/" + group.name_of(pid) + ".log";
      throw std::runtime_error(group.name_of(pid) + " ended early (" + describe(e) +
                               "); last lines of " + log + ":\n" + tail(log, 15));
    }
  }
};

std::string wait_for_file_text(const std::string& path, double timeout_s,
                               const std::function<bool()>& stop) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end && !stop()) {
    std::ifstream in(path);
    std::string text;
    if (in && std::getline(in, text) && !text.empty()) return text;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  throw std::runtime_error("timed out waiting for " + path);
}

struct LaneChoice {
  StartPose start;
  int first_lane = 1;
  int last_lane = 1;
};

// Reads the mapping drive's route (route.csv: s_m,x_m,y_m,yaw_rad,...) as points.
std::vector<Eigen::Vector3d> read_route(const std::string& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv + ": cannot open the mapping route");
  std::vector<Eigen::Vector3d> pts;
  std::string line;
  std::getline(in, line);  // header
  for (int n = 2; std::getline(in, line); ++n) {
    std::istringstream is(line);
    std::string f[4];
    for (auto& v : f) std::getline(is, v, ',');
    try {
      pts.emplace_back(std::stod(f[1]), std::stod(f[2]), std::stod(f[3]));
    } catch (const std::exception&) {
      throw std::runtime_error(csv + ":" + std::to_string(n) + ": malformed route sample");
    }
  }
  if (pts.empty()) throw std::runtime_error(csv + ": the mapping route is empty");
  return pts;
}

// The lanes to cover: those the mapping drive passed through (the mapped part of the field),
// numbered the planner's way (sorted along the first row's left normal; lane 0 and lane N are
// the outer lanes). The robot starts where the mapping drive started.
LaneChoice choose_lanes(const std::string& field_yaml, const std::string& route_csv, int wanted,
                        bool whole_field) {
  const auto cfg = common::ConfigReader::from_file(field_yaml);
  const auto rows = cfg.children("rows");
  if (rows.size() < 2) throw std::runtime_error(field_yaml + ": fewer than two rows");
  double spacing = 3.0;
  cfg.read("row_spacing_m", spacing);
  auto point = [&](const common::ConfigReader& r, bool last) {
    const auto pts = r.children("points");
    if (pts.size() < 2) throw std::runtime_error(field_yaml + ": a row has fewer than 2 points");
    const auto& p = last ? pts.back() : pts.front();
    return Eigen::Vector2d(p.require<double>("x"), p.require<double>("y"));
  };
  const Eigen::Vector2d dir = (point(rows[0], true) - point(rows[0], false)).normalized();
  const Eigen::Vector2d left(-dir.y(), dir.x());
  std::vector<double> u;
  for (const auto& r : rows) u.push_back(point(r, false).dot(left));
  std::sort(u.begin(), u.end());
  std::vector<double> lane_u{u.front() - 0.5 * spacing};
  for (std::size_t i = 0; i + 1 < u.size(); ++i) lane_u.push_back(0.5 * (u[i] + u[i + 1]));
  lane_u.push_back(u.back() + 0.5 * spacing);

  const auto route = read_route(route_csv);
  double umin = 1e18, umax = -1e18;
  for (const auto& p : route) {
    const double pu = p.head<2>().dot(left);
    umin = std::min(umin, pu);
    umax = std::max(umax, pu);
  }
  LaneChoice c;
  c.start = {route.front().x(), route.front().y(), route.front().z()};
  if (whole_field) {
    c.first_lane = c.last_lane = -1;
    return c;
  }
  // Start from the lane nearest the start and extend towards the rest of the seen lanes.
  const double u0 = route.front().head<2>().dot(left);
  int start_lane = 0;
  for (int k = 0; k < static_cast<int>(lane_u.size()); ++k) {
    if (std::abs(lane_u[k] - u0) < std::abs(lane_u[start_lane] - u0)) start_lane = k;
  }
  const bool seen_below = start_lane > 0 && lane_u[start_lane - 1] >= umin - 0.25 * spacing;
  const int step = seen_below ? -1 : 1;
  int first = start_lane, last = start_lane;
  for (int k = start_lane + step, n = 1; n < wanted && k >= 0 &&
                                         k < static_cast<int>(lane_u.size()); k += step, ++n) {
    if (lane_u[k] < umin - 0.25 * spacing || lane_u[k] > umax + 0.25 * spacing) break;
    (step < 0 ? first : last) = k;
  }
  c.first_lane = first;
  c.last_lane = last;
  return c;
}

// Steps 1-2: the vineyard world with its mapping drive, and the map SLAM makes of it.
void make_world_and_map(Context& ctx, const std::string& world, const std::string& map) {
  const MissionOptions& opt = ctx.opt;
  if (opt.reuse && fs::exists(world + "/summary.json") && fs::exists(map + "/grid.yaml")) {
    std::cout << "\n[1-2/" << kSteps << "] reusing the world in " << world << " and the map in " << map << std::endl;
    return;
  }
  banner(1, "vineyard world and a mapping drive (simulated OS1-64 + RTK)");
  std::vector<std::string> vy{ctx.exe("tools/vineyard/orchard-vineyard"), "-o", world, "--force",
                              "--no-kitti", "--config", ctx.config("vineyard.yaml"), "--robot", ctx.config("robot.yaml"), "--site", ctx.config("site.yaml")};
  if (opt.small_world) vy.push_back("--small");
  // The whole field is planned on the map: the mapping drive then covers every lane.
  if (opt.whole_field) vy.insert(vy.end(), {"--route", "coverage"});
  // The paper's plot: every lane from the outermost at 1.5 m/s, so every lane is observed
  // from inside (driving every other lane left long stretches of the lanes between unknown,
  // and the planner skipped 23 of 45), one sweep recorded per kPlotRecordRateHz. Measured
  // (README "Whole field"): 5,971 m, 4,037 s of drive; at 1 Hz 4,038 sweeps, 4.9 GB of log,
  // 137 s CPU (34 ms per recorded sweep, as at 5 Hz: sweeps not recorded are not cast).
  if (opt.whole_field && !opt.small_world) {
    vy.insert(vy.end(), {"--set", "drive.first_lane=-1", "--set", "drive.coverage_lane_step=1",
                         "--set", "drive.speed_mps=1.5", "--set",
                         std::string("lidar.record_rate_hz=") + kPlotRecordRateHz});
  }
  if (opt.max_scans > 0) vy.insert(vy.end(), {"--max-scans", std::to_string(opt.max_scans)});
  ctx.run_batch("orchard-vineyard", vy, opt.batch_timeout_s);

  banner(2, "orchard-mapper: SLAM on the drive, 3D map and 2D grid");
  ctx.run_batch("orchard-mapper",
                {ctx.exe("mapping/app/orchard-mapper"), "--config", ctx.config("mapper.yaml"), "--robot", ctx.config("robot.yaml"), "--site", ctx.config("site.yaml"),
                 "map", "--lcm-log", world + "/drive.lcmlog", "--out", map, "--truth-grid",
                 world + "/grid/truth_grid.yaml"},
                opt.batch_timeout_s);
}

// The simulated chassis bus's socket: in the work folder, unless that path does not fit a
// unix socket address (sun_path, 108 bytes with its NUL: a deep --out), then in /tmp under this
// mission's pid, said in the log.
std::string can_socket_path(const std::string& work) {
  const std::string in_work = work + "/can.sock";
  constexpr std::size_t kSunPathBytes = sizeof(sockaddr_un{}.sun_path);
  if (in_work.size() < kSunPathBytes) return in_work;
  const std::string short_path = "/tmp/orchard-mission-" + std::to_string(getpid()) + "-can.sock";
  std::cout << "    the chassis socket " << in_work << " is longer than a unix socket address ("
            << kSunPathBytes - 1 << " bytes): using " << short_path << "\n";
  return short_path;
}

struct Services {
  pid_t sim = 0, controller = 0, planner = 0;
  std::string mission_log;
};

// Step 3: logger, simulator, controller and planner as separate processes over LCM.
Services start_services(Context& ctx, const StartPose& start, const std::string& world,
                        const std::string& map) {
  const MissionOptions& opt = ctx.opt;
  banner(3, std::string("starting orchard-sim, orchard-controller, orchard-planner and lcm-logger") +
                (opt.fast ? " (lockstep simulated time)" : ""));
  const std::string can_path = can_socket_path(ctx.work);
  const std::string can = "unix:" + can_path;
  const std::string pty_file = ctx.work + "/gnss_pty";
  fs::remove(pty_file);
  fs::remove(can_path);
  Services svc;
  svc.mission_log = ctx.work + "/mission.lcmlog";
  ctx.start_service("lcm-logger", {"/usr/bin/lcm-logger", "-f", "--lcm-url=" + ctx.lcm_url, svc.mission_log});
  std::vector<std::string> sim_argv{
      ctx.exe("tools/sim/orchard-sim"), "--config", ctx.config("sim.yaml"), "--robot", ctx.config("robot.yaml"), "--site", ctx.config("site.yaml"), "--can", can,
      "--pty-link", pty_file, "--lcm-url", ctx.lcm_url, "--start-x", std::to_string(start.x_m),
      "--start-y", std::to_string(start.y_m), "--start-yaw-deg",
      std::to_string(common::rad_to_deg(start.yaw_rad)), "--seed", std::to_string(opt.seed)};
  if (opt.fast) sim_argv.insert(sim_argv.end(), {"--lockstep", "--lockstep-period", std::to_string(1.0 / opt.rate_hz)});
  svc.sim = ctx.start_service("orchard-sim", sim_argv);
  const std::string pty = wait_for_file_text(pty_file, 20, ctx.stop);
  std::vector<std::string> controller_argv{
      ctx.exe("firmware_host/app/orchard-controller"), "--config", ctx.config("controller.yaml"), "--robot", ctx.config("robot.yaml"), "--site", ctx.config("site.yaml"),
      "--lcm-url", ctx.lcm_url, "--gnss-device", pty, "--can", can, "--rate",
      std::to_string(opt.rate_hz), "--key", ctx.key_file};
  if (opt.fast) controller_argv.push_back("--sim-clock");
  for (const std::string& kv : opt.controller_set) {
    controller_argv.insert(controller_argv.end(), {"--set", kv});
  }
  svc.controller = ctx.start_service("orchard-controller", controller_argv);
  std::vector<std::string> planner_argv{
      ctx.exe("planner/app/orchard-planner"), "--config", ctx.config("planner.yaml"), "--robot",
      ctx.config("robot.yaml"), "--site", ctx.config("site.yaml"), "serve", "--map",
      map + "/grid.yaml", "--field", world + "/field.yaml", "--lcm-url", ctx.lcm_url, "--key", ctx.key_file};
  if (opt.fast) planner_argv.push_back("--sim-clock");
  svc.planner = ctx.start_service("orchard-planner", planner_argv);
  return svc;
}

// Step 4: the coverage route on the mapped grid, from the planner over LCM.
PlanOutcome plan_route(MissionLink& link, const LaneChoice& lanes, double speed_mps,
                       const std::function<bool()>& stop) {
  banner(4, "planning the coverage route on the mapped grid");
  PlanRequestSpec req;
  req.start_x_m = lanes.start.x_m;
  req.start_y_m = lanes.start.y_m;
  req.start_yaw_rad = lanes.start.yaw_rad;
  req.first_lane = lanes.first_lane;
  req.last_lane = lanes.last_lane;
  if (lanes.first_lane < 0) {
    std::cout << "    every lane of the field (--whole-field)" << std::endl;
  } else {
    std::cout << "    lanes " << lanes.first_lane << ".." << lanes.last_lane
              << " (the part of the field the mapping drive saw)" << std::endl;
  }
  req.speed_mps = speed_mps;
  PlanOutcome plan = link.request_plan(req, std::chrono::seconds(300), stop);
  if (!plan.success) throw std::runtime_error("planning failed: " + plan.message);
  std::cout << "    path " << plan.path_id << ": " << std::fixed << std::setprecision(1)
            << plan.length_m << " m, " << plan.lanes_covered << " lanes, " << plan.samples
            << " samples, planned in " << std::setprecision(3) << plan.planning_time_s << " s"
            << (plan.path_requests > 0 ? ", " + std::to_string(plan.path_requests) + " PATH_REQUESTs for lost chunks" : "")
            << std::endl;
  std::cout << "    lanes covered " << plan.lanes_covered << " of " << plan.lanes_requested
            << ", skipped " << plan.skipped.size() << "; turns: " << plan.turn_summary << std::endl;
  for (const auto& [lane, why] : plan.skipped) std::cout << "    lane " << lane << " skipped: " << why << std::endl;
  return plan;
}

// Step 5: CMD_START and watch the controller to FINISHED (or a fault, Ctrl-C, the timeout).
void drive_route(Context& ctx, MissionLink& link, const Services& svc, MissionFacts& facts) {
  banner(5, "driving the route (pure pursuit on simulated RTK, AgileX chassis over unix CAN)");
  const double timeout_s = ctx.opt.drive_timeout_s > 0 ? ctx.opt.drive_timeout_s
                                                       : 300.0 + 3.0 * facts.plan.length_m / ctx.opt.speed_mps;
  facts.drive = link.drive(
      facts.plan.path_id, std::chrono::seconds(static_cast<int64_t>(timeout_s)),
      [&](const DriveProgress& p) {
        ctx.check_alive(svc.sim);
        ctx.check_alive(svc.controller);
        const double pct = p.path_length_m > 0 ? 100.0 * p.s_m / p.path_length_m : 0.0;
        std::cout << "\r    s = " << std::fixed << std::setprecision(1) << p.s_m << " / "
                  << p.path_length_m << " m (" << std::setprecision(0) << pct
                  << "%), lateral error " << std::setprecision(3) << p.lateral_error_m
                  << " m, t = " << std::setprecision(0) << p.sim_s << " s simulated, " << p.elapsed_s
                  << " s wall   " << std::flush;
      },
      ctx.stop);
  std::cout << std::endl;
  if (!facts.drive.finished) link.stop_robot();
  facts.timing = link.loop_timing();
  facts.planned_m = link.path_points();
  if (const std::optional<common::Path> path = link.path()) {
    facts.path_csv = ctx.work + "/path.csv";
    common::write_path_csv(facts.path_csv, *path);
  }
  facts.driven_m = link.truth_points();
}

// Step 6: every process, stopped in order.
void stop_services(Context& ctx, const Services& svc) {
  banner(6, "stopping the processes");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the logger catch up
  for (pid_t pid : {svc.planner, svc.controller, svc.sim}) {
    std::cout << "    " << ctx.group.name_of(pid) << ": " << describe(ctx.group.stop(pid)) << std::endl;
  }
  ctx.group.stop_all();
}

// Step 7: Table 2 from the mission's log, and the report.
std::string evaluate_and_report(Context& ctx, MissionFacts& facts) {
  banner(7, "evaluation and report");
  std::vector<std::string> eval{ctx.exe("tools/eval/orchard-eval"), facts.mission_log, "--style",
                                "smooth", "--label", "mission", "--plots", ctx.report + "/tracking"};
  if (!facts.path_csv.empty()) eval.insert(eval.end(), {"--path-csv", facts.path_csv});
  ctx.run_batch("orchard-eval", eval, ctx.opt.batch_timeout_s);
  facts.eval_text = tail(ctx.logs + "/orchard-eval.log", 40);
  // The same run for Foxglove, beside the report (docs/operations.md).
  std::vector<std::string> mcap{ctx.exe("tools/replay/orchard-replay"), "export-mcap",
                                facts.mission_log, ctx.report + "/mission.mcap"};
  if (fs::exists(facts.map_dir + "/grid.yaml")) {
    mcap.insert(mcap.end(), {"--map", facts.map_dir + "/grid.yaml"});
  }
  ctx.run_batch("orchard-replay-mcap", mcap, ctx.opt.batch_timeout_s);
  try {  // the map frame's datum, for the map picture's caption
    const YAML::Node d = YAML::LoadFile(ctx.config("vineyard.yaml"))["world"]["datum"];
    if (d) {
      facts.datum_latitude_deg = d["latitude_deg"].as<double>();
      facts.datum_longitude_deg = d["longitude_deg"].as<double>();
      facts.datum_height_m = d["height_m"].as<double>(0.0);
      facts.datum_known = true;
    }
  } catch (const YAML::Exception&) {
    // the caption then says the datum is unknown
  }
  return write_report(ctx.report, facts);
}

// The report folder is built as OUT.partial and renamed to OUT only once the report is
// written: a folder named OUT is always a complete mission. --reuse takes the world and map of
// an earlier run from OUT.partial/work, or moves them there from OUT/work.
std::string prepare_partial(const MissionOptions& opt, const std::string& out) {
  const std::string partial = out + ".partial";
  if (opt.reuse) {
    if (!fs::exists(partial + "/work") && fs::exists(out + "/work")) {
      fs::create_directories(partial);
      fs::rename(out + "/work", partial + "/work");
    }
  } else {
    fs::remove_all(partial);
  }
  fs::create_directories(partial);
  return partial;
}

// Renames OUT.partial to OUT; the report's own mentions of OUT.partial then name OUT.
std::string publish_report(const std::string& partial, const std::string& out, std::string md) {
  for (auto at = md.find(partial); at != std::string::npos; at = md.find(partial, at + out.size())) {
    md.replace(at, partial.size(), out);
  }
  {
    std::ofstream f(partial + "/report.md", std::ios::trunc);
    f << md;
    if (!f) throw std::runtime_error(partial + "/report.md: cannot write");
  }
  const std::string old = out + ".old";
  fs::remove_all(old);
  if (fs::exists(out)) fs::rename(out, old);
  fs::rename(partial, out);
  fs::remove_all(old);
  return md;
}

}  // namespace

int run_mission(const MissionOptions& opt, const std::function<bool()>& stop) {
  Context ctx{opt, stop, {}, "", "", "", "", "", {}};
  const std::string out = fs::absolute(opt.out_dir).lexically_normal().string();
  ctx.report = prepare_partial(opt, out);
  ctx.work = ctx.report + "/work";
  ctx.logs = ctx.work + "/logs";
  fs::create_directories(ctx.logs);
  // A key of this run's own (mode 0600): the controller and planner verify with it, the
  // mission signs its requests, the planner its paths (docs/operations.md, "Network model").
  ctx.key_file = ctx.work + "/lcm.key";
  fs::remove(ctx.key_file);
  if (const std::string why = lcm_adapt::write_key_file(ctx.key_file); !why.empty()) {
    throw std::runtime_error(why);
  }
  const int port = opt.lcm_port > 0 ? opt.lcm_port : 7700 + static_cast<int>(getpid() % 200);
  ctx.lcm_url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
  const auto t0 = std::chrono::steady_clock::now();
  MissionFacts facts;
  facts.lcm_url = ctx.lcm_url;
  facts.fast = opt.fast;
  facts.world_dir = ctx.work + "/world";
  facts.map_dir = ctx.work + "/map";

  make_world_and_map(ctx, facts.world_dir, facts.map_dir);
  const LaneChoice lanes = choose_lanes(facts.world_dir + "/field.yaml", facts.world_dir + "/route.csv",
                                        opt.lanes, opt.whole_field);
  facts.start = lanes.start;
  const double services_cpu0 = children_cpu_s();
  const auto services_t0 = std::chrono::steady_clock::now();
  const Services svc = start_services(ctx, lanes.start, facts.world_dir, facts.map_dir);
  facts.mission_log = svc.mission_log;
  MissionLink link(ctx.lcm_url, ctx.key_file, opt.fast);  // --fast: the drive on SIM_CLOCK
  if (!link.wait_controller_ready(std::chrono::seconds(20))) ctx.check_alive(svc.controller);
  ctx.check_alive(svc.planner);  // it answers PLAN_REQUEST once its map is loaded
  ctx.check_alive(svc.sim);

  const auto t_plan = std::chrono::steady_clock::now();
  facts.plan = plan_route(link, lanes, opt.speed_mps, ctx.stop);
  const auto t_drive = std::chrono::steady_clock::now();
  ctx.stages.push_back({"planning + path delivery (orchard-planner over LCM)",
                        std::chrono::duration<double>(t_drive - t_plan).count(), -1.0});
  drive_route(ctx, link, svc, facts);
  ctx.stages.push_back({std::string("drive (sim + controller") + (opt.fast ? ", --fast)" : ")"),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_drive).count(), -1.0});
  stop_services(ctx, svc);
  ctx.stages.push_back({"services from start to stop (sim, controller, planner, lcm-logger; CPU of all four)",
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - services_t0).count(),
                        children_cpu_s() - services_cpu0});
  facts.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  facts.stages = ctx.stages;  // the evaluation's own stages come after the report is written
  std::string md = evaluate_and_report(ctx, facts);
  ctx.group.stop_all();
  md = publish_report(ctx.report, out, md);
  std::cout << md << "\nreport written to " << out << "/report.md (work files under "
            << out << "/work)" << std::endl;
  return facts.drive.finished ? 0 : 3;
}

}  // namespace orchard::mission
