#include "firmware_host/rt/sensor_inputs.hpp"

namespace orchard::firmware {

void set_gnss_inputs(const GnssFix& fix, ControllerInputs& in) {
  in.gnss_position_time_ns = fix.position_valid ? fix.position_time_ns : 0;
  in.gnss_heading_time_ns = fix.heading_valid ? fix.heading_time_ns : 0;
  in.gnss_quality = fix.quality;
  in.antenna_east_m = fix.east_m;
  in.antenna_north_m = fix.north_m;
  in.heading_true_deg = fix.heading_true_deg;
  in.gnss_epoch_utime_us = fix.gnss_utime_us;
  in.gnss_gst_valid = fix.gst_valid;
  in.gnss_std_east_m = fix.std_east_m;
  in.gnss_std_north_m = fix.std_north_m;
}

void set_chassis_inputs(const ChassisFeedback& fb, ControllerInputs& in) {
  in.chassis_motion_time_ns = fb.motion_time_ns;
  in.chassis_time_ns = fb.latest_time_ns();
  in.chassis_vehicle_state = fb.vehicle_state;
  in.chassis_v_mps = fb.v_mps;
  in.chassis_omega_radps = fb.omega_radps;
}

}  // namespace orchard::firmware
