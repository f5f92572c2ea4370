// Throughput of MotionTable::cost_actions: 2,000 grounded actions with 2 descriptor calls
// each, costed for one sample per iteration. items_per_second = action-samples per second,
// ns_per_action_sample its inverse. BM_CostActions_* plan the list and run the batch kernels
// every sample (MotionTable::cost_actions), BM_Batch_* run the kernels of a plan made once (as
// the engine does), BM_Scalar_* cost the same calls one at a time (call_cost), the reference.
//   Distinct: every action has its own object (4,000 distinct calls, nothing shared): the
//             worst case.
//   Shared:   pick/place-like actions over 50 objects x 40 surfaces, as grounding produces
//             them: calls repeat across actions and are costed once per sample.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "mdesc/descriptor/motion_table.hpp"

namespace {

using namespace mdesc::descriptor;
using Eigen::Vector3d;
constexpr int kActions = 2000;

struct Setup {
  GeometryStore geo;
  MotionTable table;
  std::vector<ActionIndex> feasible;
  std::vector<MotionSample> samples;
};

// prefix + n (append, not operator+: GCC 12 -Wrestrict false positive on "x" + string).
std::string name(char prefix, int n) { return std::string(1, prefix).append(std::to_string(n)); }

Vector3d random_vec(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

void add_samples(Setup& s, std::mt19937& rng) {
  for (int n = 0; n < 256; ++n) {
    MotionSample m;
    m.p_WE = random_vec(rng, 0.8);
    m.v_WE = random_vec(rng, 0.1);
    m.w_WE = n % 4 == 0 ? random_vec(rng, 0.5) : Vector3d::Zero();
    s.samples.push_back(m);
  }
}

// Action n: 0 pick-like (direction-of + perpendicular-to a line), 1 place-like (plane),
// 2 pour-like (direction-of + tilt a frame), 3 wipe-like (parallel-to + direction-of a plane).
std::vector<GroundedCall> calls_for(int n, GeometryId g) {
  switch (n % 4) {
    case 0:
      return {{DescriptorId::kDirectionOf, 1.0, g}, {DescriptorId::kPerpendicularTo, 1.0, g}};
    case 1:
      return {{DescriptorId::kPerpendicularTo, 1.0, g}, {DescriptorId::kDirectionOf, 1.0, g}};
    case 2:
      return {{DescriptorId::kDirectionOf, 1.0, g}, {DescriptorId::kTilt, 1.0, g}};
    default:
      return {{DescriptorId::kParallelTo, 1.0, g}, {DescriptorId::kDirectionOf, 1.0, g}};
  }
}

AttributeValue attribute_for(int n, std::mt19937& rng) {
  const Vector3d c = random_vec(rng, 0.8);
  switch (n % 4) {
    case 0:
      return LineAttr{c, c + Vector3d(0, 0, 0.1)};
    case 2:
      return FrameAttr{c, Eigen::Quaterniond::Identity()};
    default:
      return PlaneAttr{c + Vector3d(0.3, 0, 0), c, c + Vector3d(0, 0.3, 0)};
  }
}

Setup distinct_setup() {
  Setup s;
  std::mt19937 rng(1);
  for (int n = 0; n < kActions; ++n) {
    const GeometryId g = s.geo.add(name('o', n), "x", attribute_for(n, rng));
    s.feasible.push_back(s.table.add_action(calls_for(n, g), s.geo));
  }
  add_samples(s, rng);
  return s;
}

// pick ?o ?s: (direction-of ?o axis) (perpendicular-to ?s roi); 50 objects x 40 surfaces.
Setup shared_setup() {
  Setup s;
  std::mt19937 rng(2);
  std::vector<GeometryId> objects, surfaces;
  for (int n = 0; n < 50; ++n)
    objects.push_back(s.geo.add(name('o', n), "axis", attribute_for(0, rng)));
  for (int n = 0; n < 40; ++n)
    surfaces.push_back(s.geo.add(name('s', n), "roi", attribute_for(1, rng)));
  for (GeometryId o : objects)
    for (GeometryId r : surfaces) {
      const GroundedCall calls[] = {{DescriptorId::kDirectionOf, 1.0, o},
                                    {DescriptorId::kPerpendicularTo, 1.0, r}};
      s.feasible.push_back(s.table.add_action(calls, s.geo));
    }
  add_samples(s, rng);
  return s;
}

void count(benchmark::State& state, const Setup& s) {
  const auto n = static_cast<double>(s.feasible.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.feasible.size()));
  state.counters["distinct_calls"] = static_cast<double>(s.table.distinct_calls());
  state.counters["ns_per_action_sample"] = benchmark::Counter(
      n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The batch path: every distinct call once per kernel over columns, then one combine pass.
void run(benchmark::State& state, Setup s) {
  std::vector<ActionCost> out(s.feasible.size());
  CostScratch scratch;
  const CostOptions opt;
  std::size_t k = 0;
  for (auto _ : state) {
    s.table.cost_actions(s.geo, s.samples[k++ % s.samples.size()], opt, s.feasible, out, scratch);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  count(state, s);
}

// The batch path as the engine runs it: the feasible set planned once, every sample costed
// from the plan (cost_actions above plans the list again every call).
void run_plan(benchmark::State& state, Setup s) {
  std::vector<ActionCost> out(s.feasible.size());
  CostPlan plan;
  s.table.plan(s.feasible, plan);
  std::vector<PreparedSample> prepared;
  for (const MotionSample& m : s.samples) prepared.push_back(prepare(m));
  const CostOptions opt;
  std::size_t k = 0;
  for (auto _ : state) {
    plan.cost(s.geo, prepared[k++ % prepared.size()], opt, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  count(state, s);
}

// The scalar reference: each call of each action costed on its own (call_cost, a switch on
// the descriptor and the kind per call), combined as man/mdesc-descriptors.7 says.
void run_scalar(benchmark::State& state, Setup s) {
  std::vector<double> out(s.feasible.size());
  std::vector<PreparedSample> prepared;
  for (const MotionSample& m : s.samples) prepared.push_back(prepare(m));
  std::size_t k = 0;
  for (auto _ : state) {
    const PreparedSample& sample = prepared[k++ % prepared.size()];
    for (std::size_t a = 0; a < s.feasible.size(); ++a) {
      double sum = 0, sum_w = 0;
      for (const GroundedCall& c : s.table.calls(s.feasible[a])) {
        if (const auto cost = call_cost(c.id, s.geo.prepared(c.geometry), c.number, sample)) {
          sum += c.weight * *cost;
          sum_w += c.weight;
        }
      }
      out[a] = sum_w > 0 ? sum / sum_w : 0.0;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  count(state, s);
}

void BM_CostActions_Distinct(benchmark::State& state) { run(state, distinct_setup()); }
void BM_CostActions_Shared(benchmark::State& state) { run(state, shared_setup()); }
void BM_Batch_Distinct(benchmark::State& state) { run_plan(state, distinct_setup()); }
void BM_Batch_Shared(benchmark::State& state) { run_plan(state, shared_setup()); }
void BM_Scalar_Distinct(benchmark::State& state) { run_scalar(state, distinct_setup()); }
void BM_Scalar_Shared(benchmark::State& state) { run_scalar(state, shared_setup()); }
BENCHMARK(BM_CostActions_Distinct);
BENCHMARK(BM_CostActions_Shared);
BENCHMARK(BM_Batch_Distinct);
BENCHMARK(BM_Batch_Shared);
BENCHMARK(BM_Scalar_Distinct);
BENCHMARK(BM_Scalar_Shared);

}  // namespace

BENCHMARK_MAIN();
