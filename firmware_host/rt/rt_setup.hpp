#pragma once
/// Operating-system set-up for the real-time thread. Each call reports what happened; the
/// caller (main) decides whether a failure is fatal (never, when running without root).

#include <string>

namespace orchard::firmware {

struct RtSetupResult {
  bool ok = false;
  std::string message;  ///< what was done or why not
};

/// mlockall(MCL_CURRENT | MCL_FUTURE).
RtSetupResult lock_memory();
/// SCHED_FIFO at `priority` (1..99) for the calling thread.
RtSetupResult set_fifo_priority(int priority);
/// Pins the calling thread to `cpu` (< 0: leaves it).
RtSetupResult set_cpu_affinity(int cpu);
/// Touches `bytes` of stack so later page faults do not happen inside the loop.
void prefault_stack(std::size_t bytes = 256 * 1024);

}  // namespace orchard::firmware
