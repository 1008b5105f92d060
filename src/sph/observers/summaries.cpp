// Each scene's part of summary.json, from the files its run wrote (docs/flows/README.md).
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <numbers>

#include "sph/analysis/advice.hpp"
#include "sph/analysis/run_summary.hpp"
#include "sph/observers/scene_observer.hpp"
#include "sph/scenes/scene.hpp"

namespace sph {

namespace fs = std::filesystem;

std::unique_ptr<SceneObserver> make_scene_observer(const Simulation& sim) {
  switch (sim.scene()) {
    case SceneType::couette: return make_couette_observer(sim);
    case SceneType::poiseuille: return make_poiseuille_observer(sim);
    case SceneType::taylor_green: return make_taylor_green_observer(sim);
    case SceneType::cavity: return make_cavity_observer(sim);
  }
  return make_couette_observer(sim);
}

namespace {

/// What every summary has: the scene, the paper's number with the scene's shear rate, Re, Ma.
nlohmann::json common_keys(const CaseConfig& config) {
  const Advice a = advise(config);
  const FlowScales scales = flow_scales(config);
  nlohmann::json s;
  s["scene"] = std::string(scene_name(config.scene.type));
  s["ratio"] = a.ratio;
  s["mach"] = a.mach;
  s["reynolds"] = a.reynolds;
  s["density_fluctuation_estimate"] = a.density_fluctuation;
  s["nominal_viscosity"] = config.fluid.density * config.fluid.viscosity;
  s["shear_rate"] = {{"value", scales.shear_rate}, {"definition", scales.shear_rate_definition}};
  s["effective_viscosity"] = nullptr;
  return s;
}

double column_max(const CsvTable& table, const std::string& column) {
  double m = 0.0;
  for (double v : table.column(column))
    if (std::isfinite(v)) m = std::max(m, v);
  return m;
}

/// Least-squares slope of y against t over rows [first, last), with its standard error.
struct Slope {
  double slope = NAN, stderr_ = NAN;
  std::size_t points = 0;
};
Slope fit_slope(const std::vector<double>& t, const std::vector<double>& y, std::size_t first, std::size_t last) {
  Slope s;
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t k = first; k < last; ++k) {
    if (!std::isfinite(y[k])) continue;
    n += 1;
    st += t[k];
    sy += y[k];
    stt += t[k] * t[k];
    sty += t[k] * y[k];
  }
  s.points = static_cast<std::size_t>(n);
  const double var = n * stt - st * st;
  if (n < 3 || !(var > 0.0)) return s;
  s.slope = (n * sty - st * sy) / var;
  const double intercept = (sy - s.slope * st) / n;
  double res2 = 0.0;
  for (std::size_t k = first; k < last; ++k)
    if (std::isfinite(y[k])) res2 += std::pow(y[k] - intercept - s.slope * t[k], 2);
  s.stderr_ = std::sqrt(res2 / (n - 2) * n / var);
  return s;
}

}  // namespace

nlohmann::json summarize_couette(const CaseConfig& config, const CsvTable& table) {
  nlohmann::json s = summarize_timeseries(config, table);
  s["scene"] = "couette";
  const FlowScales scales = flow_scales(config);
  s["shear_rate"] = {{"value", scales.shear_rate}, {"definition", scales.shear_rate_definition}};
  s["effective_viscosity"]["method"] = "wall shear stress: mu/mu0 = (F_y / H) / (gamma_dot mu0) (eq. 12)";
  return s;
}

nlohmann::json summarize_poiseuille(const CaseConfig& config, const CsvTable& table) {
  nlohmann::json s = common_keys(config);
  const AveragingWindow w = averaging_window(config, table, "mu_ratio");
  nlohmann::json ev = averaged(table, "mu_ratio", w);
  if (ev.is_null()) ev = nlohmann::json::object();
  ev["window"] = window_json(w);
  ev["unit"] = "mu/mu0";
  ev["method"] = "least-squares parabola v = A x (L - x) through the binned profile: mu/mu0 = g / (2 A nu0)";
  s["effective_viscosity"] = ev;
  s["steady"] = w.steady;
  const double L = config.domain.width, g = config.fluid.body_force[1], nu = config.fluid.viscosity;
  const nlohmann::json centre = averaged(table, "centreline_velocity", w);
  const double theory = g * L * L / (8.0 * nu);
  s["centreline_velocity"] = {{"measured", centre.is_null() ? nlohmann::json(nullptr) : centre["mean"]},
                              {"stderr", centre.is_null() ? nlohmann::json(nullptr) : centre["stderr"]},
                              {"newtonian", theory},
                              {"method", "A L^2 / 4 of the least-squares parabola, averaged over the window"}};
  if (!table.rows.empty()) {
    const auto& last = table.rows.back();
    s["profile_error_final"] = last[table.index("profile_error")];
    s["density_deviation_max"] = column_max(table, "density_deviation");
    s["t_end"] = last[table.index("t")];
  }
  return s;
}

nlohmann::json summarize_taylor_green(const CaseConfig& config, const CsvTable& table) {
  nlohmann::json s = common_keys(config);
  constexpr double pi = std::numbers::pi;
  const double L = config.domain.width, nu = config.fluid.viscosity;
  const std::vector<double> t = table.column("t"), ke = table.column("kinetic_energy"), ratio = table.column("ratio");
  std::vector<double> log_ke(ke.size());
  for (std::size_t k = 0; k < ke.size(); ++k) log_ke[k] = ke[k] > 0.0 ? std::log(ke[k]) : NAN;
  // The window of the decay fit: from analysis.average_from (or t = 0) to the end.
  const double from = std::max(0.0, config.analysis.average_from);
  std::size_t first = 0;
  while (first < t.size() && t[first] < from) ++first;
  // ln KE = const - 16 pi^2 nu_eff t / L^2: nu_eff / nu0 = -slope L^2 / (16 pi^2 nu0).
  const double to_ratio = -L * L / (16.0 * pi * pi * nu);
  auto effective = [&](std::size_t a, std::size_t b) -> nlohmann::json {
    const Slope f = fit_slope(t, log_ke, a, b);
    if (!std::isfinite(f.slope)) return nullptr;
    return {{"mean", f.slope * to_ratio}, {"stderr", std::abs(f.stderr_ * to_ratio)}, {"samples", f.points},
            {"t_begin", t[a]}, {"t_end", t[b - 1]}};
  };
  nlohmann::json ev = effective(first, t.size());
  if (!ev.is_null()) {
    ev["unit"] = "mu/mu0";
    ev["method"] =
        "decay rate: least-squares slope of ln(kinetic energy) against t, nu_eff = -slope L^2 / (16 pi^2); stderr "
        "is the regression's (rows are correlated: a lower bound)";
    ev["window"] = {{"t_begin", ev["t_begin"]}, {"t_end", ev["t_end"]}, {"rows", ev["samples"]}};
  }
  s["effective_viscosity"] = ev;
  // When the paper's number, with the measured amplitude, falls below 3e-3, and whether the
  // decay changes there.
  std::size_t cross = t.size();
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(ratio[k]) && ratio[k] <= newtonian_ratio_threshold) {
      cross = k;
      break;
    }
  nlohmann::json crossing = nullptr;
  if (cross < t.size()) {
    if (cross == 0) crossing = t[0];
    else {
      const double r0 = ratio[cross - 1], r1 = ratio[cross];
      crossing = t[cross - 1] + (t[cross] - t[cross - 1]) * (r0 - newtonian_ratio_threshold) / (r0 - r1);
    }
  }
  s["ratio_crosses_3e-3_at"] = crossing;
  s["ratio_initial"] = ratio.empty() ? nlohmann::json(nullptr) : nlohmann::json(ratio.front());
  s["decay_before_crossing"] = cross > first + 2 ? effective(first, cross) : nlohmann::json(nullptr);
  s["decay_after_crossing"] = cross + 3 < t.size() ? effective(std::max(cross, first), t.size()) : nlohmann::json(nullptr);
  if (!table.rows.empty()) {
    const auto& last = table.rows.back();
    const double ke_series = last[table.index("kinetic_energy_series")];
    s["kinetic_energy_over_series_final"] = ke_series > 0.0 ? nlohmann::json(last[table.index("kinetic_energy")] / ke_series)
                                                             : nlohmann::json(nullptr);
    s["velocity_error_final"] = last[table.index("velocity_error")];
    s["density_deviation_max"] = column_max(table, "density_deviation");
    s["t_end"] = last[table.index("t")];
  }
  s["steady"] = nullptr;  // a decaying flow has no steady state
  return s;
}

nlohmann::json summarize_cavity(const CaseConfig& config, const CsvTable& table, const fs::path& dir) {
  nlohmann::json s = common_keys(config);
  const AveragingWindow w = averaging_window(config, table, "kinetic_energy");
  s["steady"] = w.steady;
  s["steady_window"] = window_json(w);
  s["steady_window"]["column"] = "kinetic_energy";
  std::ifstream in(dir / "ghia.json");
  s["ghia"] = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json(nullptr);
  if (!table.rows.empty()) {
    s["density_deviation_max"] = column_max(table, "density_deviation");
    s["t_end"] = table.rows.back()[table.index("t")];
  }
  return s;
}

nlohmann::json summarize_scene(const CaseConfig& config, const CsvTable& table, const fs::path& dir) {
  switch (config.scene.type) {
    case SceneType::couette: return summarize_couette(config, table);
    case SceneType::poiseuille: return summarize_poiseuille(config, table);
    case SceneType::taylor_green: return summarize_taylor_green(config, table);
    case SceneType::cavity: return summarize_cavity(config, table, dir);
  }
  return summarize_couette(config, table);
}

}  // namespace sph
