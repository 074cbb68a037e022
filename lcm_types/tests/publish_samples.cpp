// Publishes one sample of every orchard message on its system channel, repeatedly, so that a
// Java subscriber (lcm_types/java/DecodeCheck.java) can prove the jar decodes them.
//   orchard_lcm_publish_samples URL [seconds]
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <thread>

#include "sample_messages.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: orchard_lcm_publish_samples URL [seconds]\n";
    return 2;
  }
  lcm::LCM lcm(argv[1]);
  if (!lcm.good()) {
    std::cerr << "cannot open LCM at " << argv[1] << "\n";
    return 1;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
  using namespace orchard;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    auto pub = [&](const char* ch, const auto& m) { lcm.publish(ch, &m); };
    pub("GNSS_FIX", test::sample(gnss_fix_t{}));
    pub("CHASSIS_STATE", test::sample(chassis_state_t{}));
    pub("DRIVE_CMD", test::sample(drive_cmd_t{}));
    pub("ROBOT_POSE", test::sample(robot_pose_t{}));
    pub("PATH", test::sample(path_t{}));
    pub("TRACKING", test::sample(tracking_t{}));
    pub("CONTROLLER_STATUS", test::sample(controller_status_t{}));
    pub("CONTROL_REQUEST", test::sample(control_request_t{}));
    pub("PLAN_REQUEST", test::sample(plan_request_t{}));
    pub("PLANNER_STATUS", test::sample(planner_status_t{}));
    pub("GRID_MAP", test::sample(grid_map_t{}));
    pub("LIDAR_POINTS", test::sample(point_cloud_t{}));
    pub("MAPPER_STATUS", test::sample(mapper_status_t{}));
    pub("SIM_CLOCK", test::sample(sim_clock_t{}));
    pub("SIM_CLOCK_ACK", test::sample(sim_clock_ack_t{}));
    pub("PATH_CHUNK", test::sample(path_chunk_t{}));
    pub("PATH_REQUEST", test::sample(path_request_t{}));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}
