// libFuzzer target: gcp::fuzz::caseFile (entries.h). Built and run by scripts/fuzz.
#include "entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gcp::fuzz::caseFile(data, size);
  return 0;
}
