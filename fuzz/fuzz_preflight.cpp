// libFuzzer target for the whole preflight (issue 12): loader + "#set" overrides + cross-key
// checks + size preflight + lattice construction (fuzz/preflight_input.hpp). Any input must
// pass or be refused with sph::InputError, in bounded time and memory: run it with an
// allocation cap, e.g.
//   ./fuzz_preflight -max_total_time=60 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
//       fuzz/corpus-preflight-work fuzz/corpus_preflight
// so that a huge finite value that slips past the preflight is found as an out-of-memory or a
// timeout. fuzz/corpus_preflight holds the seeds the unit tests replay.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "preflight_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)sph_fuzz::run_preflight_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
