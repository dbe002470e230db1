// SPDX-License-Identifier: MIT
// Engine micro-benchmarks: standard atmosphere and airspeed conversions.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "aerocalc/airspeed.hpp"
#include "aerocalc/atmosphere.hpp"

namespace {

using aerocalc::atmosphere::Model;
namespace atm = aerocalc::atmosphere;
namespace air = aerocalc::airspeed;

// Uniform random geometric altitudes over the model's whole range, so that
// every layer (and both pressure branches) is hit in unpredictable order.
std::vector<double> random_altitudes(Model model, std::size_t n) {
  const double lo = atm::geometric_from_geopotential(atm::kMinGeopotentialAltitude);
  const double hi = atm::geometric_from_geopotential(atm::max_geopotential_altitude(model));
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> dist(lo, hi);
  std::vector<double> h(n);
  for (double& x : h) x = dist(rng);
  return h;
}

Model model_of(const benchmark::State& state) {
  return state.range(0) == 0 ? Model::Handbook : Model::US1976;
}

// One at_geometric call per iteration (ns per evaluation).
void BM_AtGeometricScalar(benchmark::State& state) {
  const Model model = model_of(state);
  const std::vector<double> h = random_altitudes(model, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    atm::State s = atm::at_geometric(h[i], model);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(model == Model::Handbook ? "handbook" : "us1976");
}
BENCHMARK(BM_AtGeometricScalar)->Arg(0)->Arg(1);

// A 100,000-altitude sweep per iteration (items/s = evaluations per second).
void BM_AtGeometricArray(benchmark::State& state) {
  const Model model = model_of(state);
  constexpr std::size_t kN = 100000;
  const std::vector<double> h = random_altitudes(model, kN);
  std::vector<atm::State> out(kN);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = atm::at_geometric(h[i], model);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kN));
  state.SetLabel(model == Model::Handbook ? "handbook" : "us1976");
}
BENCHMARK(BM_AtGeometricArray)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Density altitude with a temperature offset (Newton in gradient layers).
void BM_DensityAltitude(benchmark::State& state) {
  const Model model = model_of(state);
  const std::vector<double> h = random_altitudes(model, 4096);
  std::vector<double> rho(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) rho[i] = atm::at_geometric(h[i], model, 15.0).density;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(atm::geopotential_density_altitude(rho[i], model, 15.0));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DensityAltitude)->Arg(0)->Arg(1);

// airspeed::from for each kind: random speeds 0-700 m/s (sub- and
// supersonic) at random altitudes.
void BM_AirspeedFrom(benchmark::State& state) {
  const auto kind = static_cast<air::Kind>(state.range(0));
  const std::vector<double> h = random_altitudes(Model::Handbook, 4096);
  std::vector<atm::State> states;
  states.reserve(h.size());
  for (double x : h) states.push_back(atm::at_geometric(x, Model::Handbook));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dist(0.0, 700.0);
  std::vector<double> v(h.size());
  for (double& x : v) x = dist(rng);
  std::size_t i = 0;
  for (auto _ : state) {
    air::Airspeeds a = air::from(v[i], kind, states[i]);
    benchmark::DoNotOptimize(a);
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(kind == air::Kind::True ? "true" : kind == air::Kind::Equivalent ? "equivalent"
                                                                                   : "calibrated");
}
BENCHMARK(BM_AirspeedFrom)
    ->Arg(static_cast<int>(air::Kind::True))
    ->Arg(static_cast<int>(air::Kind::Equivalent))
    ->Arg(static_cast<int>(air::Kind::Calibrated));

}  // namespace

BENCHMARK_MAIN();
