// libFuzzer target for the case loader: any input must either load or be rejected with
// sph::InputError. Any other exception escapes (libFuzzer reports it as a crash), as do the
// sanitizers' findings. Build with -DSPHLAB_FUZZ=ON (clang), run e.g.
//   ./fuzz_case_loader -max_total_time=60 fuzz/corpus-work fuzz/corpus
// (fuzz/corpus-work is git-ignored; fuzz/corpus holds the seeds the unit tests replay).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sph/core/error.hpp"
#include "sph/io/case_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    sph::load_case_string(text, "fuzz.toml");
  } catch (const sph::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}
