#pragma once
// Saving and restoring a Simulation's state through the checkpoint container
// (io/checkpoint_file.hpp). A checkpoint is taken right after a neighbour rebuild, so a
// restored run rebuilds the same lists and continues bit-for-bit like an uninterrupted one.
#include <filesystem>
#include <string>

#include "sph/simulation/simulation.hpp"

namespace sph {

/// The part of a case that must not change when a run is resumed: everything except
/// time.end and the output intervals, as canonical TOML text.
std::string physics_fingerprint(const CaseConfig& config);

void save_checkpoint(const Simulation& sim, const std::filesystem::path& path);

/// Restores `sim` (built from the same case) from the checkpoint. Throws sph::RuntimeError if
/// the file is not a checkpoint, is corrupt, or belongs to another case.
void load_checkpoint(Simulation& sim, const std::filesystem::path& path);

}  // namespace sph
