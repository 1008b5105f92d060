#pragma once
// results.csv of a study: one row per case, read back from each run directory's summary.json
// (so any process on a shared file system can write it, e.g. MPI rank 0 after the others are
// done). The statistics are the run's own (steady-state window by MSER-5 + drift test, mean
// and block-averaged standard error); nothing is recomputed here. A case that never reached
// a steady state keeps steady = 0 and its window's mean, so that plots and readers can flag
// it instead of averaging it silently.
#include <filesystem>
#include <string>
#include <vector>

#include "sph/study/study_cases.hpp"

namespace sph {

/// Marker a study leaves in a run directory whose `sphlab run` failed (exit status and the
/// log's tail); removed when the case is started again.
inline constexpr const char* failure_marker = "study_failure.txt";

/// The columns: the parameter keys, then ratio, mu_ratio, mu_ratio_stderr, steady,
/// dissipation_nominal, dissipation_total, dissipation_theoretical, wall_seconds, particles,
/// steps, ns_per_particle_step, window_t_begin, window_t_end, status, run_dir.
std::vector<std::string> results_columns(const std::vector<std::string>& parameter_keys);

/// The text of results.csv. status is "finished", "failed" (a failure marker) or "unfinished";
/// cells without a value are empty. run_dir is relative to the study directory.
std::string results_csv(const StudySpec& spec, const std::vector<StudyCase>& cases,
                        const std::filesystem::path& study_directory);

/// Writes study_directory/results.csv atomically and returns its path.
std::filesystem::path write_results(const StudySpec& spec, const std::vector<StudyCase>& cases,
                                    const std::filesystem::path& study_directory);

}  // namespace sph
