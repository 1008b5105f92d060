#pragma once
// The input of the preflight fuzz target (fuzz/fuzz_preflight.cpp) and of its corpus replay
// (tests/unit/test_fuzz_corpus.cpp): a case file, in which lines "#set key=value" are also
// applied as --set overrides in order. The whole preflight runs on it: loader, overrides,
// cross-key checks, the size preflight and, when the case passes with at most
// `max_built_particles` particles (the hard cap on allocation), the lattice itself, whose
// particle count must be the preflight's. Returns true if the case passed, false if it was
// refused with sph::InputError; anything else (another exception, a count that disagrees,
// a crash, a hang) is a bug.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sph/core/error.hpp"
#include "sph/io/case_loader.hpp"
#include "sph/particles/couette_lattice.hpp"
#include "sph/scenes/scene.hpp"
#include "sph/simulation/preflight.hpp"

namespace sph_fuzz {

inline constexpr std::int64_t max_built_particles = 200'000;

inline bool run_preflight_input(std::string_view text) {
  try {
    sph::CaseConfig config = sph::load_case_string(text, "fuzz.toml");
    std::istringstream lines{std::string(text)};
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("#set ", 0) == 0) sph::apply_override(config, line.substr(5));
    sph::validate_case(config, "fuzz.toml");
    const sph::ProblemSize size = sph::preflight(config, "fuzz.toml");
    if (size.particles > max_built_particles) return true;
    // The case's scene (the channel's lattice, the square boxes of Taylor-Green and the cavity).
    const sph::Particles p = sph::make_scene(config).particles;
    if (static_cast<std::int64_t>(p.n_fluid) != size.fluid || static_cast<std::int64_t>(p.size()) != size.particles)
      throw std::logic_error("the scene does not hold the particles the preflight counted");
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i])) throw std::logic_error("a lattice position is not finite");
    return true;
  } catch (const sph::InputError&) {
    return false;
  }
}

}  // namespace sph_fuzz
