// Any bytes as a policy file: refused with a FileError or read; never a crash or overread.
#include <cstdint>
#include <string>

#include "core/io/policy_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    sfgm::parse_policy(std::string(reinterpret_cast<const char*>(data), size), "fuzz.policy");
  } catch (const sfgm::FileError&) {
  }
  return 0;
}
