#include "tests/support/wait.hpp"

#include <thread>

#include "tests/support/test_dir.hpp"

namespace orchard::test_support {

bool wait_until(const std::function<bool()>& pred, std::chrono::milliseconds timeout,
                std::chrono::milliseconds poll) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(poll);
  }
  return pred();
}

bool wait_for_log_text(Child& child, const std::filesystem::path& log_path, std::string_view text,
                       std::chrono::milliseconds timeout) {
  const auto written = [&] { return read_text(log_path).find(text) != std::string::npos; };
  // An exit ends the wait: the text is then either in the log already or never will be.
  wait_until([&] { return written() || !child.running(); }, timeout);
  return written();
}

}  // namespace orchard::test_support
