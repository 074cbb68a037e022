#pragma once
/// The bring-up checks a field engineer runs before the first drive, as subcommands of
/// orchard-controller (each with --help):
///   check-gnss  --device /dev/ttyACM0 --seconds 10   the receiver: sentences, errors, rates,
///                                                    fix quality, heading, a verdict
///   check-can   --can can0 --seconds 5               the chassis feedback frames (sends nothing)
///   check-estop --seconds 1                          the e-stop line state (libgpiod)
/// Exit status: 0 the controller would run on it (e-stop: released), 1 it would not (pressed),
/// 2 a configuration or device error. The statistics are bringup_stats.hpp (pure); these are
/// the thin adapters that feed them from a serial port, a CAN transport and the e-stop line.

#include <atomic>
#include <functional>
#include <optional>

#include "firmware_host/app/bringup_stats.hpp"
#include "firmware_host/drivers/can_transport.hpp"
#include "firmware_host/drivers/estop.hpp"
#include "firmware_host/drivers/serial_port.hpp"

namespace orchard::firmware {

/// Monotonic seconds (a clock the tests can keep real).
using SecondsFn = std::function<double()>;
SecondsFn steady_seconds();

/// Reads the port for `seconds` (from the first call of `now`) into a GnssCheck.
GnssReport listen_gnss(SerialPort& port, double seconds, const SafetyConfig& safety,
                       const SecondsFn& now);
/// Listens on the chassis bus for `seconds`; writes nothing to it.
CanReport listen_can(CanTransport& can, double seconds, const SafetyConfig& safety,
                     const SecondsFn& now);
/// Samples the raw line every period_s for `seconds`.
EstopReport sample_estop(EstopInput& estop, double seconds, double period_s, const SecondsFn& now);

/// When argv[1] is check-gnss, check-can or check-estop: runs it and returns the exit status;
/// nullopt otherwise (the controller proper runs).
std::optional<int> run_bringup_check(int argc, char** argv);

}  // namespace orchard::firmware
