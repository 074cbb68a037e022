#pragma once
/// The e-stop input behind an interface: a libgpiod 1.6 line, a test double, or none.
/// Fail-safe: a line that cannot be read counts as pressed. A press is seen at once; a
/// release only after the line has stayed released for the debounce time.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

struct gpiod_chip;
struct gpiod_line;

namespace orchard::firmware {

struct EstopConfig {
  std::string chip = "none";   ///< gpiod chip name/path/number ("gpiochip0"), or "none"
  unsigned line_offset = 0;    ///< line offset on the chip
  bool active_low = true;      ///< pressed = electrical low (normally-closed loop to ground)
  double debounce_s = 0.02;    ///< release must be stable this long [s]
};

/// Reads the raw line level; real-time safe (a single ioctl for gpiod).
class EstopInput {
 public:
  virtual ~EstopInput() = default;
  /// True when the e-stop is pressed (or cannot be read). Real-time safe.
  virtual bool pressed_raw() noexcept = 0;
  virtual std::string describe() const = 0;
};

/// Debounced view over an EstopInput; call once per cycle with monotonic time.
class DebouncedEstop {
 public:
  DebouncedEstop(EstopInput& input, double debounce_s) : input_(input), debounce_ns_(
      static_cast<int64_t>(debounce_s * 1e9)) {}
  /// Pressed now, or released for less than the debounce time. Real-time safe.
  bool pressed(int64_t now_ns) noexcept {
    if (input_.pressed_raw()) {
      last_pressed_ns_ = now_ns;
      ever_pressed_ = true;
      return true;
    }
    return ever_pressed_ && now_ns - last_pressed_ns_ < debounce_ns_;
  }

 private:
  EstopInput& input_;
  int64_t debounce_ns_;
  int64_t last_pressed_ns_ = 0;
  bool ever_pressed_ = false;
};

/// No e-stop hardware (simulation, bench): never pressed.
class NoEstop final : public EstopInput {
 public:
  bool pressed_raw() noexcept override { return false; }
  std::string describe() const override { return "none"; }
};

/// Test double: a flag another thread sets.
class FakeEstop final : public EstopInput {
 public:
  void set_pressed(bool pressed) { pressed_.store(pressed, std::memory_order_release); }
  bool pressed_raw() noexcept override { return pressed_.load(std::memory_order_acquire); }
  std::string describe() const override { return "fake"; }

 private:
  std::atomic<bool> pressed_{false};
};

/// A libgpiod 1.6 input line.
class GpiodEstop final : public EstopInput {
 public:
  /// Opens the chip and requests the line as input; throws std::runtime_error with the cause.
  explicit GpiodEstop(const EstopConfig& config);
  ~GpiodEstop() override;
  GpiodEstop(const GpiodEstop&) = delete;
  GpiodEstop& operator=(const GpiodEstop&) = delete;

  bool pressed_raw() noexcept override;
  std::string describe() const override;
  int64_t read_errors() const { return read_errors_.load(std::memory_order_relaxed); }

 private:
  EstopConfig config_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  std::atomic<int64_t> read_errors_{0};
};

/// "none" -> NoEstop, else GpiodEstop.
std::unique_ptr<EstopInput> open_estop(const EstopConfig& config);

}  // namespace orchard::firmware
