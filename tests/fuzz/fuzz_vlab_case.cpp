// libFuzzer target: the virtual-lab case-file reader (tools/virtual_lab/vlab_case.h):
// readCase parses the JSON and every field of the case.
#include <cstdint>

#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"
#include "tools/virtual_lab/vlab_case.h"

int spud::fuzz::runVlabCase(const std::uint8_t* data, std::size_t size) {
  const auto path = spud::fuzz::writeInput("case.json", data, size);
  try {
    const spud::vlab::VlabCase c = spud::vlab::readCase(path.string());
    (void)spud::vlab::effectsToJson(c.effects).dump();
  } catch (const spud::Error&) {
  }
  return 0;
}

#ifdef SPUDLAB_FUZZ_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spud::fuzz::runVlabCase(data, size);
}
#endif
