#include "firmware_host/drivers/estop.hpp"

#include <gpiod.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace orchard::firmware {

GpiodEstop::GpiodEstop(const EstopConfig& config) : config_(config) {
  chip_ = ::gpiod_chip_open_lookup(config_.chip.c_str());
  if (chip_ == nullptr) {
    throw std::runtime_error("e-stop: cannot open gpio chip '" + config_.chip +
                             "': " + std::strerror(errno));
  }
  line_ = ::gpiod_chip_get_line(chip_, config_.line_offset);
  if (line_ == nullptr) {
    ::gpiod_chip_close(chip_);
    throw std::runtime_error("e-stop: chip '" + config_.chip + "' has no line " +
                             std::to_string(config_.line_offset));
  }
  const int flags = config_.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  if (::gpiod_line_request_input_flags(line_, "orchard-controller", flags) != 0) {
    const std::string why = std::strerror(errno);
    ::gpiod_chip_close(chip_);
    throw std::runtime_error("e-stop: cannot request line " + std::to_string(config_.line_offset) +
                             " on '" + config_.chip + "' as input: " + why);
  }
}

GpiodEstop::~GpiodEstop() {
  if (line_ != nullptr) ::gpiod_line_release(line_);
  if (chip_ != nullptr) ::gpiod_chip_close(chip_);
}

bool GpiodEstop::pressed_raw() noexcept {
  // With ACTIVE_LOW the library reports 1 when the line is electrically low (pressed).
  const int v = ::gpiod_line_get_value(line_);
  if (v < 0) {
    read_errors_.fetch_add(1, std::memory_order_relaxed);
    return true;  // fail-safe
  }
  return v == 1;
}

std::string GpiodEstop::describe() const {
  return "gpiod:" + config_.chip + ":" + std::to_string(config_.line_offset) +
         (config_.active_low ? " (active low)" : " (active high)");
}

std::unique_ptr<EstopInput> open_estop(const EstopConfig& config) {
  if (config.chip == "none" || config.chip.empty()) return std::make_unique<NoEstop>();
  return std::make_unique<GpiodEstop>(config);
}

}  // namespace orchard::firmware
