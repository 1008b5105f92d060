#pragma once
// What a study finds in a case's run directory when it starts (or starts again): the
// resume logic. A run writes summary.json atomically as its very last file, so its presence
// alone means finished; a checkpoint without a summary is a run that was stopped and can
// continue (`sphlab run --resume`); anything else starts over.
#include <filesystem>
#include <string_view>

namespace sph {

enum class CaseStatus {
  not_started,  ///< no run directory, or one without a run's files (nothing to lose)
  restart,      ///< a run began (config.toml) but left no checkpoint: start over (--overwrite)
  resumable,    ///< checkpoint.bin but no summary.json: continue with --resume
  finished,     ///< summary.json: skip
};

[[nodiscard]] CaseStatus case_status(const std::filesystem::path& run_directory);

[[nodiscard]] std::string_view to_string(CaseStatus status);

}  // namespace sph
