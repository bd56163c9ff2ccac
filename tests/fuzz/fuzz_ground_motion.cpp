// libFuzzer target: the ground-motion record readers (PEER .AT2 and CSV). Build with the `fuzz`
// preset; run with scripts/fuzz.sh. See fuzz_inputs.hpp.
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  seiche::fuzz::ground_motion({reinterpret_cast<const char*>(data), size});
  return 0;
}
