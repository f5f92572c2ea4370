// Applicable-in-state queries on the kitchen world (examples/kitchen), after preparation:
//  - FromScratch: every schema joined again (what a recognizer without the cache pays);
//  - AfterCommit: commit an action, re-query (only the schemas the commit touched re-join),
//    then commit its inverse so that the state cycles.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "mdesc/ground/grounder.hpp"
#include "mdesc/recognize/load.hpp"

namespace {

using namespace mdesc;

/// The bundled kitchen, loaded once for the whole run.
const recognize::LoadedTask& kitchen() {
  static const recognize::LoadedTask* k = [] {
    const std::string root = MDESC_SOURCE_DIR;
    diag::DiagnosticEngine diags;
    recognize::LoadOptions options;
    options.build_model = false;
    recognize::TaskInputs in;
    in.domain_path = root + "/domains/kitchen.pddl";
    in.world_path = root + "/examples/kitchen/kitchen.world.json";
    auto r = recognize::load_task(in, diags, options);
    if (!r.ok()) std::abort();
    return r.task.release();  // lives for the whole run
  }();
  return *k;
}

void BM_ApplicableFromScratch(benchmark::State& state) {
  ground::Grounder g(*kitchen().task);
  for (auto _ : state) {
    auto list = g.applicable_from_scratch();
    benchmark::DoNotOptimize(list.size());
  }
}
BENCHMARK(BM_ApplicableFromScratch);

void BM_CommitAndRequery(benchmark::State& state) {
  const ground::Task& task = *kitchen().task;
  ground::Grounder g(task);
  const auto pick = ground::parse_action(task, "pick sponge1 table1 jaco").value();
  const auto place = ground::parse_action(task, "place sponge1 table1 jaco").value();
  bool held = false;
  for (auto _ : state) {
    g.apply(held ? place : pick);
    held = !held;
    benchmark::DoNotOptimize(g.applicable().size());
  }
  state.counters["queries"] = static_cast<double>(g.stats().queries);
}
BENCHMARK(BM_CommitAndRequery);

void BM_RequeryUnchanged(benchmark::State& state) {
  ground::Grounder g(*kitchen().task);
  for (auto _ : state) benchmark::DoNotOptimize(g.applicable().size());
}
BENCHMARK(BM_RequeryUnchanged);

}  // namespace

BENCHMARK_MAIN();
