#pragma once
/// Waits on a condition instead of a fixed sleep: a fixed sleep stands for "the other process
/// is ready by now", which a loaded CI machine (ctest -j2 on 2 cores) outlasts. Every wait has
/// a timeout, generous for a loaded machine, and cannot pass without its condition.

#include <chrono>
#include <filesystem>
#include <functional>
#include <string_view>

#include "tests/support/child.hpp"

namespace orchard::test_support {

/// Polls `pred` every `poll` until it holds (true) or `timeout` passes (false; `pred` is asked
/// once more at the deadline).
bool wait_until(const std::function<bool()>& pred, std::chrono::milliseconds timeout,
                std::chrono::milliseconds poll = std::chrono::milliseconds(20));

/// Waits until the file `log_path` (the child's stdout/stderr) contains `text`, e.g. the
/// planner's "serving on" written once it has subscribed: true. False when `timeout` passes
/// or `child` exits without having written it.
bool wait_for_log_text(Child& child, const std::filesystem::path& log_path, std::string_view text,
                       std::chrono::milliseconds timeout);

}  // namespace orchard::test_support
