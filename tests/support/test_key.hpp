#pragma once
/// A signing key of one test's own (lcm_adapt/signing.hpp): written into the test's TestDir with
/// mode 0600, as /etc/orchard/lcm.key is on the robot, and handed to the processes under test
/// with `--key path()`; sign() signs what the test publishes to them.

#include <string>
#include <string_view>

#include "lcm_adapt/signing.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::test_support {

class TestKey {
 public:
  /// Writes `dir`/`name` (a fresh random key) and signs as `link_id`.
  explicit TestKey(const TestDir& dir, std::string_view name = "lcm.key",
                   int8_t link_id = lcm_adapt::kLinkTest);

  const std::string& path() const { return path_; }
  const lcm_adapt::Key& key() const { return key_; }
  lcm_adapt::Signer& signer() { return signer_; }

  /// `m` signed for `channel` (a fresh timestamp each call).
  template <class Msg>
  Msg sign(const std::string& channel, Msg m) {
    signer_.sign(channel, m);
    return m;
  }

 private:
  static lcm_adapt::Key write(const std::string& path);
  std::string path_;
  lcm_adapt::Key key_;
  lcm_adapt::Signer signer_;
};

}  // namespace orchard::test_support
