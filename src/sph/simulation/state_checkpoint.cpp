#include "sph/simulation/state_checkpoint.hpp"

#include <fmt/format.h>

#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/io/case_loader.hpp"
#include "sph/io/checkpoint_file.hpp"
#include "sph/scenes/scene.hpp"

namespace sph {

std::string physics_fingerprint(const CaseConfig& config) {
  CaseConfig c = config;
  c.time.end = CaseConfig{}.time.end;
  c.output = CaseConfig{}.output;
  return case_to_toml(c, "fingerprint");
}


void save_checkpoint(const Simulation& sim, const std::filesystem::path& path) {
  CheckpointWriter w(fmt::format("sphlab {} ({})", version_string, git_revision));
  const Particles& p = sim.particles();
  w.add("scene", std::string(scene_name(sim.scene())));
  w.add("physics", physics_fingerprint(sim.config()));
  w.add("step", sim.step_index());
  w.add("n_fluid", p.n_fluid);
  w.add("mass", p.mass);
  w.add("x", std::span<const double>(p.x));
  w.add("y", std::span<const double>(p.y));
  w.add("vx", std::span<const double>(p.vx));
  w.add("vy", std::span<const double>(p.vy));
  w.add("x0", std::span<const double>(p.x0));
  w.add("y0", std::span<const double>(p.y0));
  w.add("wall_distance", std::span<const double>(p.wall_distance));
  w.add("wall", std::span<const std::int32_t>(p.wall));
  w.add("id", std::span<const std::int32_t>(p.id));
  w.write(path);
}

void load_checkpoint(Simulation& sim, const std::filesystem::path& path) {
  const CheckpointReader r = CheckpointReader::read(path);
  if (!r.has("scene"))
    throw RuntimeError(fmt::format(
        "checkpoint {} was written by an sphlab from before scenes (it names no scene and stores walls as left/right "
        "kinds): it cannot be resumed by this version; rerun the case from t = 0 (its timeseries up to the checkpoint "
        "are unchanged by the new version)",
        path.string()));
  if (r.get_string("scene") != scene_name(sim.scene()))
    throw RuntimeError(fmt::format("checkpoint {} belongs to the scene \"{}\", the case is \"{}\"", path.string(),
                                   r.get_string("scene"), scene_name(sim.scene())));
  if (r.get_string("physics") != physics_fingerprint(sim.config()))
    throw RuntimeError(fmt::format(
        "checkpoint {} belongs to a different case: only time.end and output.* may change on --resume", path.string()));
  Particles p;
  const std::vector<double> x = r.get_doubles("x");
  p.resize(x.size());
  p.n_fluid = static_cast<std::size_t>(r.get_int64("n_fluid"));
  p.mass = r.get_double("mass");
  p.x = x;
  p.y = r.get_doubles("y");
  p.vx = r.get_doubles("vx");
  p.vy = r.get_doubles("vy");
  p.x0 = r.get_doubles("x0");
  p.y0 = r.get_doubles("y0");
  p.wall_distance = r.get_doubles("wall_distance");
  p.wall = r.get_int32s("wall");
  p.id = r.get_int32s("id");
  const std::size_t n = x.size();
  if (p.y.size() != n || p.vx.size() != n || p.vy.size() != n || p.x0.size() != n || p.y0.size() != n ||
      p.wall_distance.size() != n || p.wall.size() != n || p.id.size() != n || p.n_fluid > n ||
      n != sim.particles().size())
    throw RuntimeError(fmt::format("checkpoint {} is inconsistent: its arrays do not match the case's {} particles",
                                   path.string(), sim.particles().size()));
  const auto n_walls = static_cast<std::int32_t>(sim.walls().size());
  for (std::size_t i = 0; i < n; ++i)
    if ((i < p.n_fluid) != (p.wall[i] < 0) || p.wall[i] >= n_walls)
      throw RuntimeError(fmt::format("checkpoint {} is inconsistent: particle {} names no wall of the scene",
                                     path.string(), i));
  sim.restore(std::move(p), r.get_int64("step"));
}

}  // namespace sph
