// The unit of work of `mdesc fit`: one replay of a labelled trace with its labels scored
// (eval::score_labels), on the bundled study's traces, for every recognizer. A fit costs
// about (2 x parameters) x rounds of these per training trace; traces/s is the figure.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "mdesc/eval/fit.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/load.hpp"

namespace {

using namespace mdesc;

struct Kitchen {
  std::unique_ptr<recognize::LoadedTask> loaded;
  std::vector<std::string> traces;

  Kitchen() {
    const std::filesystem::path root = MDESC_SOURCE_DIR;
    diag::DiagnosticEngine diags;
    recognize::TaskInputs in;
    in.domain_path = (root / "domains/kitchen.pddl").string();
    in.world_path = (root / "examples/kitchen/kitchen.world.json").string();
    auto r = recognize::load_task(in, diags);
    if (!r.ok()) std::abort();
    loaded = std::move(r.task);
    for (const auto& e : std::filesystem::directory_iterator(root / "examples/kitchen/study"))
      traces.push_back(e.path().string());
    std::sort(traces.begin(), traces.end());
  }
};

void BM_ScoreLabels(benchmark::State& state) {
  static Kitchen k;
  recognize::EngineOptions o;
  o.recognizer = static_cast<recognize::RecognizerKind>(state.range(0));
  std::vector<eval::FitTrace> traces;
  for (const auto& t : k.traces)
    traces.push_back({&*k.loaded->task, &*k.loaded->model, t, nullptr});
  if (state.range(1)) eval::load_fit_traces(traces, o.max_gap);  // as mdesc fit replays them
  std::size_t i = 0, samples = 0;
  for (auto _ : state) {
    const eval::LabelScore s = eval::score_labels(traces[i++ % traces.size()], o);
    if (s.error) state.SkipWithError(s.error->to_string().c_str());
    samples += s.samples;
  }
  state.counters["traces_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(recognize::recognizer_name(o.recognizer)) +
                 (state.range(1) ? " in memory" : " from the file"));
}

BENCHMARK(BM_ScoreLabels)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
