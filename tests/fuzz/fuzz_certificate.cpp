// libFuzzer target (tools/ci-extra.sh): see entry.hpp.
#include "entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return grasp::fuzz::certificate(data, size);
}
