#include "sph/study/case_status.hpp"

namespace sph {

CaseStatus case_status(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir / "summary.json", ec)) return CaseStatus::finished;
  if (fs::exists(dir / "checkpoint.bin", ec) && fs::exists(dir / "config.toml", ec)) return CaseStatus::resumable;
  if (fs::exists(dir / "config.toml", ec)) return CaseStatus::restart;
  return CaseStatus::not_started;
}

std::string_view to_string(CaseStatus status) {
  switch (status) {
    case CaseStatus::not_started: return "not started";
    case CaseStatus::restart: return "restart";
    case CaseStatus::resumable: return "resumable";
    case CaseStatus::finished: return "finished";
  }
  return "?";
}

}  // namespace sph
