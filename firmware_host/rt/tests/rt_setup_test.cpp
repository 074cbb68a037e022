// The real-time set-up calls, checked against what the kernel reports afterwards. Each runs on
// a thread of its own so the test process keeps its scheduling. Without privileges the calls
// must fail with a message and leave the thread as it was.
#include "firmware_host/rt/rt_setup.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <fstream>
#include <functional>
#include <string>
#include <thread>

namespace orchard::firmware {
namespace {

void on_own_thread(const std::function<void()>& f) { std::thread(f).join(); }

TEST(RtSetup, AffinityPinsToTheRequestedCpuOnly) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof(allowed), &allowed), 0);
  int cpu = -1;
  for (int c = CPU_SETSIZE - 1; c >= 0; --c) {
    if (CPU_ISSET(c, &allowed)) cpu = c;
  }
  ASSERT_GE(cpu, 0);
  on_own_thread([cpu] {
    const RtSetupResult r = set_cpu_affinity(cpu);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.message, "pinned to CPU " + std::to_string(cpu));
    cpu_set_t now;
    ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof(now), &now), 0);
    EXPECT_EQ(CPU_COUNT(&now), 1);
    EXPECT_TRUE(CPU_ISSET(cpu, &now));
  });
}

TEST(RtSetup, NegativeCpuLeavesTheAffinity) {
  on_own_thread([] {
    cpu_set_t before, after;
    pthread_getaffinity_np(pthread_self(), sizeof(before), &before);
    const RtSetupResult r = set_cpu_affinity(-1);
    EXPECT_TRUE(r.ok);
    pthread_getaffinity_np(pthread_self(), sizeof(after), &after);
    EXPECT_TRUE(CPU_EQUAL(&before, &after));
  });
}

TEST(RtSetup, CpuThatDoesNotExistIsRefusedByNumber) {
  on_own_thread([] {
    const RtSetupResult r = set_cpu_affinity(CPU_SETSIZE - 1);  // no machine here has 1024
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("CPU affinity 1023 refused"), std::string::npos) << r.message;
  });
}

TEST(RtSetup, FifoPriorityIsWhatTheKernelReports) {
  on_own_thread([] {
    const RtSetupResult r = set_fifo_priority(10);
    int policy = -1;
    sched_param p{};
    ASSERT_EQ(pthread_getschedparam(pthread_self(), &policy, &p), 0);
    if (r.ok) {
      EXPECT_EQ(policy, SCHED_FIFO);
      EXPECT_EQ(p.sched_priority, 10);
      EXPECT_EQ(r.message, "SCHED_FIFO priority 10");
    } else {  // unprivileged: refused, and the thread stays as it was
      EXPECT_EQ(policy, SCHED_OTHER);
      EXPECT_NE(r.message.find("SCHED_FIFO priority 10 refused"), std::string::npos) << r.message;
    }
  });
}

TEST(RtSetup, FifoPriorityOutOfRangeIsAlwaysRefused) {
  on_own_thread([] {
    for (int prio : {0, 100}) {
      const RtSetupResult r = set_fifo_priority(prio);
      EXPECT_FALSE(r.ok) << prio;
      EXPECT_NE(r.message.find("refused"), std::string::npos) << r.message;
    }
  });
}

long locked_kib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(RtSetup, LockMemoryAgreesWithTheKernel) {
  const RtSetupResult r = lock_memory();
  if (r.ok) {
    EXPECT_GT(locked_kib(), 0);
    munlockall();
  } else {
    EXPECT_NE(r.message.find("mlockall failed"), std::string::npos) << r.message;
  }
}

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

// A thread on a stack that has never been touched (our own mapping, not glibc's stack cache).
void on_fresh_stack(void* (*fn)(void*), void* arg) {
  constexpr std::size_t kStack = 2 * 1024 * 1024;
  void* stack = mmap(nullptr, kStack, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(stack, MAP_FAILED);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstack(&attr, stack, kStack);
  pthread_t t;
  ASSERT_EQ(pthread_create(&t, &attr, fn, arg), 0);
  pthread_join(t, nullptr);
  pthread_attr_destroy(&attr);
  munmap(stack, kStack);
}

struct Faults {
  long first = 0, second = 0;
};

TEST(RtSetup, PrefaultStackTakesThePageFaultsBeforehand) {
  Faults f;
  on_fresh_stack(
      [](void* arg) -> void* {
        auto* out = static_cast<Faults*>(arg);
        const long a = minor_faults();
        prefault_stack(256 * 1024);
        const long b = minor_faults();
        prefault_stack(256 * 1024);  // the same depth again: the pages are there now
        const long c = minor_faults();
        out->first = b - a;
        out->second = c - b;
        return nullptr;
      },
      &f);
  // 256 KiB is 64 pages of 4 KiB; a few may be shared with the thread's start-up frames.
  EXPECT_GE(f.first, 48) << "first " << f.first;
  EXPECT_LE(f.second, 2) << "second " << f.second;
}

}  // namespace
}  // namespace orchard::firmware
