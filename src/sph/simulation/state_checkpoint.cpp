#include "sph/simulation/state_checkpoint.hpp"

#include <fmt/format.h>

#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/io/case_loader.hpp"
#include "sph/io/checkpoint_file.hpp"

namespace sph {

std::string physics_fingerprint(const CaseConfig& config) {
  CaseConfig c = config;
  c.time.end = CaseConfig{}.time.end;
  c.output = CaseConfig{}.output;
  return case_to_toml(c, "fingerprint");
}

namespace {
std::span<const std::uint8_t> as_bytes(const std::vector<ParticleKind>& kinds) {
  return {reinterpret_cast<const std::uint8_t*>(kinds.data()), kinds.size()};
}


void add_particles(CheckpointWriter& w, const std::string& prefix, const Particles& p) {
  w.add(prefix + "n_fluid", p.n_fluid);
  w.add(prefix + "mass", p.mass);
  w.add(prefix + "x", std::span<const double>(p.x));
  w.add(prefix + "y", std::span<const double>(p.y));
  w.add(prefix + "vx", std::span<const double>(p.vx));
  w.add(prefix + "vy", std::span<const double>(p.vy));
  w.add(prefix + "y_wall0", std::span<const double>(p.y_wall0));
  w.add(prefix + "wall_distance", std::span<const double>(p.wall_distance));
  w.add(prefix + "kind", as_bytes(p.kind));
  w.add(prefix + "id", std::span<const std::int32_t>(p.id));
}

Particles read_particles(const CheckpointReader& r, const std::string& prefix, const std::filesystem::path& path,
                         std::size_t expected) {
  Particles p;
  const std::vector<double> x = r.get_doubles(prefix + "x");
  p.resize(x.size());
  p.n_fluid = static_cast<std::size_t>(r.get_int64(prefix + "n_fluid"));
  p.mass = r.get_double(prefix + "mass");
  p.x = x;
  p.y = r.get_doubles(prefix + "y");
  p.vx = r.get_doubles(prefix + "vx");
  p.vy = r.get_doubles(prefix + "vy");
  p.y_wall0 = r.get_doubles(prefix + "y_wall0");
  p.wall_distance = r.get_doubles(prefix + "wall_distance");
  const std::vector<std::uint8_t> kind = r.get_uint8s(prefix + "kind");
  p.id = r.get_int32s(prefix + "id");
  const std::size_t n = x.size();
  if (p.y.size() != n || p.vx.size() != n || p.vy.size() != n || p.y_wall0.size() != n ||
      p.wall_distance.size() != n || kind.size() != n || p.id.size() != n || p.n_fluid > n || n != expected)
    throw RuntimeError(fmt::format("checkpoint {} is inconsistent: its arrays do not match the case's {} particles",
                                   path.string(), expected));
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] > 2) throw RuntimeError(fmt::format("checkpoint {} is inconsistent: bad particle kind", path.string()));
    p.kind[i] = static_cast<ParticleKind>(kind[i]);
  }
  return p;
}

bool same_state(const Particles& a, const Particles& b) {
  return a.x == b.x && a.y == b.y && a.vx == b.vx && a.vy == b.vy && a.id == b.id;
}

}  // namespace

void save_checkpoint(const Simulation& sim, const std::filesystem::path& path, const ListBuildState* built) {
  CheckpointWriter w(fmt::format("sphlab {} ({})", version_string, git_revision));
  w.add("physics", physics_fingerprint(sim.config()));
  w.add("step", sim.step_index());
  add_particles(w, "", sim.particles());
  if (built != nullptr && built->step <= sim.step_index()) {
    w.add("built.step", built->step);
    add_particles(w, "built.", built->particles);
  }
  w.write(path);
}

std::string load_checkpoint(Simulation& sim, const std::filesystem::path& path, ListBuildState* built) {
  const CheckpointReader r = CheckpointReader::read(path);
  if (r.get_string("physics") != physics_fingerprint(sim.config()))
    throw RuntimeError(fmt::format(
        "checkpoint {} belongs to a different case: only time.end and output.* may change on --resume", path.string()));
  const std::size_t n = sim.particles().size();
  Particles p = read_particles(r, "", path, n);
  const std::int64_t step = r.get_int64("step");
  std::string note;
  if (built != nullptr && r.has("built.step")) {
    built->step = r.get_int64("built.step");
    built->particles = read_particles(r, "built.", path, n);
    if (built->step >= 0 && built->step <= step) {
      // Rebuild the lists of step M exactly, then take the same steps as the original run.
      sim.restore(built->particles, built->step);
      while (sim.step_index() < step) sim.step();
      if (same_state(sim.particles(), p)) return note;
      note = fmt::format("note: replaying checkpoint {} from its list build at step {} did not reproduce step {}; "
                         "resuming from the saved state (results may differ from an uninterrupted run in the last "
                         "digits)",
                         path.string(), built->step, step);
    }
  }
  sim.restore(std::move(p), step);
  if (built != nullptr) *built = {sim.particles(), step};
  return note;
}

}  // namespace sph
