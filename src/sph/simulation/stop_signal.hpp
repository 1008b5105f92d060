#pragma once
// Graceful stops (docs/reliability.md): while a StopSignals object lives, SIGINT and SIGTERM
// only set an async-signal-safe flag; the run finishes its step, writes its checkpoint and
// outputs and leaves with sph::StopRequested (exit status 128 + signal).
#include <string>

namespace sph {

class StopSignals {
 public:
  StopSignals();   ///< installs the handlers (nested objects share them)
  ~StopSignals();  ///< restores the previous handlers when the outermost one ends
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

/// The signal that asked for a stop (SIGINT, SIGTERM), or 0.
int stop_signal();

/// Forgets a requested stop (tests; a new run in the same process).
void clear_stop_signal();

/// "SIGINT", "SIGTERM", else "signal N".
std::string signal_name(int signal);

/// For a `sphlab run` started by `sphlab study`: the environment variable naming the study's
/// pid. If it is set, the run asks the kernel for SIGTERM when its parent dies
/// (prctl(PR_SET_PDEATHSIG)) and stops at once if the parent is already gone.
inline constexpr const char* study_parent_variable = "SPHLAB_STUDY_PARENT";
/// Returns false if the parent named by the variable is gone already.
bool watch_study_parent();

}  // namespace sph
