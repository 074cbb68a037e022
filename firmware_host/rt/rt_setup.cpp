#include "firmware_host/rt/rt_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace orchard::firmware {

RtSetupResult lock_memory() {
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    return {false, std::string("mlockall failed: ") + std::strerror(errno) +
                       " (needs CAP_IPC_LOCK or a memlock limit; continuing without)"};
  }
  return {true, "memory locked (mlockall)"};
}

RtSetupResult set_fifo_priority(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  const int rc = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p);
  if (rc != 0) {
    return {false, "SCHED_FIFO priority " + std::to_string(priority) + " refused: " +
                       std::strerror(rc) + " (needs CAP_SYS_NICE or rtprio limit; running SCHED_OTHER)"};
  }
  return {true, "SCHED_FIFO priority " + std::to_string(priority)};
}

RtSetupResult set_cpu_affinity(int cpu) {
  if (cpu < 0) return {true, "no CPU affinity requested"};
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  const int rc = ::pthread_setaffinity_np(::pthread_self(), sizeof(set), &set);
  if (rc != 0) {
    return {false, "CPU affinity " + std::to_string(cpu) + " refused: " + std::strerror(rc)};
  }
  return {true, "pinned to CPU " + std::to_string(cpu)};
}

void prefault_stack(std::size_t bytes) {
  // A volatile buffer the compiler cannot drop; alloca-free so the size is bounded.
  constexpr std::size_t kChunk = 4096;
  volatile unsigned char page[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 64) page[i] = 0;
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
  page[0] = page[64];  // work after the call: no tail call, so every frame is really used
}

}  // namespace orchard::firmware
