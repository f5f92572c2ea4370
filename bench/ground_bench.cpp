// Applicable-in-state queries on the kitchen world (examples/kitchen), after preparation:
//  - FromScratch: every schema joined again (what a recognizer without the cache pays);
//  - AfterCommit: commit an action, re-query (only the schemas the commit touched re-join),
//    then commit its inverse so that the state cycles.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "mdesc/ground/grounder.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/world.hpp"

namespace {

using namespace mdesc;

struct Kitchen {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  syntax::ParsedFile domain;
  std::unique_ptr<world::DomainSymbols> symbols;
  std::optional<world::World> world;
  std::optional<ground::Task> task;
};

Kitchen& kitchen() {
  static Kitchen* k = [] {
    auto* made = new Kitchen;  // lives for the whole run
    Kitchen& out = *made;
    const std::string root = MDESC_SOURCE_DIR;
    out.domain = syntax::parse_file(out.sm, out.sm.read_file(root + "/domains/kitchen.pddl").file,
                                    out.diags);
    out.symbols = std::make_unique<world::DomainSymbols>(*out.domain.domain);
    auto loaded =
        world::load_world(out.sm, root + "/examples/kitchen/kitchen.world.json", "", out.diags);
    out.world = std::move(loaded.world);
    out.task = ground::compile_task(*out.symbols, *out.world, out.diags);
    if (!out.task) std::abort();
    return made;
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
  const auto pick = ground::parse_action(task, "pick sponge1 table1 jaco").action.value();
  const auto place = ground::parse_action(task, "place sponge1 table1 jaco").action.value();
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
