#pragma once
/// LCM for cross-process tests: a listener thread that handles messages in the background, the
/// latest message of a channel with a wait for a condition on it (with a timeout), and message
/// counts per channel.

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace orchard::test_support {

/// The LCM URL of a loopback multicast port (ttl=0: nothing leaves the machine).
std::string lcm_url(int port);

/// An LCM instance whose messages are handled on a thread of its own until destruction.
class LcmListener {
 public:
  explicit LcmListener(const std::string& url);
  ~LcmListener();  ///< (not copyable: it owns a thread, an LCM instance and locks)

  bool good() { return lcm_.good(); }
  const std::string& url() const { return url_; }
  /// Subscribes between two handle calls of the thread (no handler runs meanwhile).
  template <class Msg, class H>
  lcm::Subscription* subscribe(const std::string& channel,
                               void (H::*fn)(const lcm::ReceiveBuffer*, const std::string&,
                                             const Msg*),
                               H* handler) {
    Paused p(*this);
    return lcm_.subscribe(channel, fn, handler);
  }
  /// Unsubscribes; when it returns no handler of `sub` runs or will run.
  void unsubscribe(lcm::Subscription* sub) {
    Paused p(*this);
    lcm_.unsubscribe(sub);
  }
  template <class Msg>
  void publish(const std::string& channel, const Msg& m) {
    lcm_.publish(channel, &m);
  }
  /// Messages heard so far on `channel` (after count_channel(channel)).
  int64_t count(const std::string& channel);
  /// Starts counting the messages of `channel`.
  void count_channel(const std::string& channel);

 private:
  /// Holds the handle loop between two handleTimeout calls.
  struct Paused {
    explicit Paused(LcmListener& l) : l_(l) {
      ++l_.pausing_;
      lock_ = std::unique_lock<std::mutex>(l_.handle_mu_);
    }
    ~Paused() {
      lock_.unlock();
      --l_.pausing_;
      l_.handle_cv_.notify_all();
    }
    LcmListener& l_;
    std::unique_lock<std::mutex> lock_;
  };
  static void on_any_raw(const lcm::ReceiveBuffer*, const std::string& channel,
                         LcmListener* self);

  std::string url_;
  lcm::LCM lcm_;
  std::mutex handle_mu_;  ///< held by the thread while it handles messages
  std::condition_variable handle_cv_;
  std::atomic<int> pausing_{0};
  std::mutex mu_;
  std::map<std::string, int64_t> counts_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// The latest message of one channel, and waits for a condition on it.
template <class Msg>
class Latest {
 public:
  using Handler = std::function<void(const Msg&)>;
  /// Subscribes on `listener`; `on_message` (optional) also sees every message, on the
  /// listener's thread, under this object's lock.
  Latest(LcmListener& listener, const std::string& channel, Handler on_message = {})
      : on_message_(std::move(on_message)), listener_(listener) {
    sub_ = listener_.subscribe(channel, &Latest::on_msg, this);
  }
  ~Latest() { listener_.unsubscribe(sub_); }  ///< (not copyable: it holds a lock)

  /// Waits until a message satisfies `pred` (true), or `timeout` passes (false). A message
  /// already received counts.
  bool wait(const std::function<bool(const Msg&)>& pred, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, timeout, [&] { return latest_ && pred(*latest_); });
  }
  /// Waits for any message at all.
  bool wait(std::chrono::milliseconds timeout) {
    return wait([](const Msg&) { return true; }, timeout);
  }
  std::optional<Msg> get() {
    std::lock_guard<std::mutex> lock(mu_);
    return latest_;
  }
  /// The latest message, or a value-initialised one before any arrived.
  Msg value() { return get().value_or(Msg{}); }
  int64_t count() {
    std::lock_guard<std::mutex> lock(mu_);
    return count_;
  }

 private:
  void on_msg(const lcm::ReceiveBuffer*, const std::string&, const Msg* m) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      latest_ = *m;
      ++count_;
      if (on_message_) on_message_(*m);
    }
    cv_.notify_all();
  }

  Handler on_message_;
  LcmListener& listener_;
  lcm::Subscription* sub_ = nullptr;
  std::mutex mu_;
  std::condition_variable cv_;
  std::optional<Msg> latest_;
  int64_t count_ = 0;
};

/// One-shot: listens on `url` until a message of `channel` satisfies `pred` or `timeout`
/// passes; the message, or nullopt.
template <class Msg>
std::optional<Msg> wait_for_message(const std::string& url, const std::string& channel,
                                    std::chrono::milliseconds timeout,
                                    const std::function<bool(const Msg&)>& pred = {}) {
  LcmListener listener(url);
  Latest<Msg> latest(listener, channel);
  const bool ok = latest.wait([&](const Msg& m) { return !pred || pred(m); }, timeout);
  return ok ? latest.get() : std::nullopt;
}

}  // namespace orchard::test_support
