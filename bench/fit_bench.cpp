// The unit of work of `mdesc fit`: one replay of a labelled trace with its labels scored
// (eval::score_labels), on the bundled study's traces, for every recognizer. A fit costs
// about (2 x parameters) x rounds of these per training trace; traces/s is the figure.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mdesc/eval/fit.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/world.hpp"

namespace {

using namespace mdesc;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Kitchen {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  syntax::ParsedFile parsed;
  std::unique_ptr<world::DomainSymbols> symbols;
  std::optional<world::World> world;
  std::optional<ground::Task> task;
  std::optional<recognize::MotionModel> model;
  std::vector<std::string> traces;

  Kitchen() {
    const std::filesystem::path root = MDESC_SOURCE_DIR;
    parsed = syntax::parse_file(
        sm, sm.add_buffer("kitchen.pddl", slurp(root / "domains/kitchen.pddl")), diags);
    std::vector<world::WorldIssue> issues;
    world = world::read_world_json(
        sm,
        sm.add_buffer("kitchen.world.json", slurp(root / "examples/kitchen/kitchen.world.json")),
        issues);
    symbols = std::make_unique<world::DomainSymbols>(*parsed.domain);
    task = ground::compile_task(*symbols, *world, diags);
    model = recognize::MotionModel::build(*parsed.domain, *task);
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
  for (const auto& t : k.traces) traces.push_back({&*k.task, &*k.model, t, nullptr});
  if (state.range(1)) eval::load_fit_traces(traces, o.max_gap);  // as mdesc fit replays them
  std::size_t i = 0, samples = 0;
  for (auto _ : state) {
    const eval::LabelScore s = eval::score_labels(traces[i++ % traces.size()], o);
    if (!s.error.empty()) state.SkipWithError(s.error.c_str());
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
