#pragma once
/// LCM channel names and the default URL of the orchard system (see docs/architecture.md).

namespace orchard::channels {

inline constexpr const char* kDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

inline constexpr const char* kGnssFix = "GNSS_FIX";                  ///< gnss_fix_t
inline constexpr const char* kChassisState = "CHASSIS_STATE";        ///< chassis_state_t
inline constexpr const char* kRobotPose = "ROBOT_POSE";              ///< robot_pose_t (RTK)
inline constexpr const char* kTracking = "TRACKING";                 ///< tracking_t
inline constexpr const char* kControllerStatus = "CONTROLLER_STATUS";///< controller_status_t
inline constexpr const char* kDriveCmd = "DRIVE_CMD";                ///< drive_cmd_t
inline constexpr const char* kPath = "PATH";                         ///< path_t (short paths)
inline constexpr const char* kPathChunk = "PATH_CHUNK";              ///< path_chunk_t
inline constexpr const char* kPathRequest = "PATH_REQUEST";          ///< path_request_t (resend)
inline constexpr const char* kControlRequest = "CONTROL_REQUEST";    ///< control_request_t
inline constexpr const char* kPlanRequest = "PLAN_REQUEST";          ///< plan_request_t
inline constexpr const char* kPlannerStatus = "PLANNER_STATUS";      ///< planner_status_t
inline constexpr const char* kGridMap = "GRID_MAP";                  ///< grid_map_t
inline constexpr const char* kGridChunk = "GRID_CHUNK";              ///< grid_chunk_t (any size)
inline constexpr const char* kLidarPoints = "LIDAR_POINTS";          ///< point_cloud_t
inline constexpr const char* kMapperStatus = "MAPPER_STATUS";        ///< mapper_status_t
inline constexpr const char* kSlamPose = "SLAM_POSE";                ///< robot_pose_t (SLAM)
inline constexpr const char* kSimTruth = "SIM_TRUTH";                ///< robot_pose_t (truth)
inline constexpr const char* kSimClock = "SIM_CLOCK";                ///< sim_clock_t (lockstep only)
inline constexpr const char* kSimClockAck = "SIM_CLOCK_ACK";         ///< sim_clock_ack_t (lockstep only)

}  // namespace orchard::channels
