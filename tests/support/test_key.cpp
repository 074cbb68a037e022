#include "tests/support/test_key.hpp"

#include <stdexcept>

namespace orchard::test_support {

lcm_adapt::Key TestKey::write(const std::string& path) {
  if (const std::string why = lcm_adapt::write_key_file(path); !why.empty()) {
    throw std::runtime_error("TestKey: " + why);
  }
  const lcm_adapt::KeyLoad k = lcm_adapt::load_key_file(path);
  if (!k.ok()) throw std::runtime_error("TestKey: " + k.error);
  return *k.key;
}

TestKey::TestKey(const TestDir& dir, std::string_view name, int8_t link_id)
    : path_(dir.file(name)), key_(write(path_)), signer_(key_, link_id) {}

}  // namespace orchard::test_support
