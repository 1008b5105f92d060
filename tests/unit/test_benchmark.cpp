// The `sphlab bench` runner returns sane fields (no timing assertions: the machine is shared),
// and its case is the paper's resolution in a lengthened channel.
#include <gtest/gtest.h>

#include "sph/particles/couette_lattice.hpp"
#include "sph/simulation/benchmark.hpp"

namespace {

TEST(Benchmark, CaseKeepsThePapersResolutionAndLengthensTheChannel) {
  const sph::CaseConfig c760 = sph::benchmark_case(760);
  EXPECT_DOUBLE_EQ(c760.domain.spacing, 0.3);
  EXPECT_NEAR(c760.domain.length, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(c760.time.dt, 0.02);
  EXPECT_EQ(sph::couette_fluid_count(c760), 760u);
  const sph::CaseConfig c4800 = sph::benchmark_case(4800);
  EXPECT_DOUBLE_EQ(c4800.domain.spacing, 0.12);  // the paper's 4800 case
  EXPECT_NEAR(c4800.domain.length, 6.0, 1e-12);
  EXPECT_NEAR(c4800.time.dt, 0.02 * 0.4 * 0.4, 1e-15);  // dt ~ h^2 with the viscous limit
  EXPECT_EQ(sph::couette_fluid_count(c4800), 4800u);
  const sph::CaseConfig big = sph::benchmark_case(1200000);
  EXPECT_DOUBLE_EQ(big.domain.width, 10.0);
  EXPECT_NEAR(big.domain.length, 1500.0, 1e-9);
  EXPECT_EQ(sph::couette_fluid_count(big), 1200000u);
}

TEST(Benchmark, ReportsSaneFields) {
  sph::BenchmarkOptions options;
  options.particles = 760;
  options.steps = 6;
  options.warmup_steps = 1;
  options.repeats = 3;
  const sph::BenchmarkResult r = sph::run_benchmark(options);
  EXPECT_EQ(r.particles, 760u);
  EXPECT_EQ(r.boundary_particles, 160u);
  EXPECT_EQ(r.steps, 6);
  EXPECT_GE(r.threads, 1);
  EXPECT_GT(r.seconds, 0.0);
  EXPECT_GT(r.ns_per_particle_step, 0.0);
  EXPECT_LE(r.ns_per_particle_step_min, r.ns_per_particle_step);
  EXPECT_LE(r.ns_per_particle_step, r.ns_per_particle_step_max);
  // On the lattice (spacing 0.3, r_c = 1) about 36 particles are within r_c of a fluid one
  // (fewer next to the walls); the half lists hold each pair within 1.1 r_c once.
  EXPECT_GT(r.neighbours_per_particle, 30.0);
  EXPECT_LT(r.neighbours_per_particle, 42.0);
  EXPECT_GT(r.list_entries_per_particle, 0.5 * r.neighbours_per_particle);
  EXPECT_GT(r.ns_per_neighbour, 0.0);
  EXPECT_GT(r.peak_rss_bytes, 1'000'000);
  const nlohmann::json j = sph::to_json(r);
  for (const char* key : {"particles", "neighbours_per_particle", "ns_per_particle_step", "ns_per_neighbour", "threads",
                          "peak_rss_bytes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["particles"].get<std::size_t>(), 760u);
  EXPECT_FALSE(sph::format_benchmark(r).empty());
}

}  // namespace
