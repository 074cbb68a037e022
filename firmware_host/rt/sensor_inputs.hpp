#pragma once
/// The one translation from the drivers' sensor state (GnssFix, ChassisFeedback) into the
/// controller's inputs, shared by the real-time loop and the simulator's closed loop so both
/// feed the controller the same fields the same way. Real-time safe (no allocation).

#include "firmware_host/core/controller.hpp"
#include "firmware_host/drivers/chassis.hpp"
#include "firmware_host/drivers/gnss_fix.hpp"

namespace orchard::firmware {

/// Copies the receiver state into `in`: position and heading times are 0 (never seen) while
/// the fix says they are not valid, so the controller's freshness checks reject them.
void set_gnss_inputs(const GnssFix& fix, ControllerInputs& in);

/// Copies the chassis feedback into `in` (speed, yaw rate, vehicle state, feedback times).
void set_chassis_inputs(const ChassisFeedback& fb, ControllerInputs& in);

}  // namespace orchard::firmware
