// In-process cost of what `mdesc lint` does to a domain: parse, then the semantic checks
// (one thread), and the two side by side as `mdesc lint` runs them.
// bench/lint.sh generates the large motion domain and times the whole process as well.
//
//   MDESC_BENCH_DOMAIN=/path/to/generated.pddl build/bin/mdesc_lint_bench
//
// Without MDESC_BENCH_DOMAIN only domains/kitchen.pddl is measured.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// A parsed domain, with the source manager its ranges point into.
struct Parsed {
  mdesc::source::SourceManager sm;
  mdesc::diag::DiagnosticEngine diags;
  mdesc::syntax::ParsedFile file;
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  auto id = p->sm.add_buffer("bench.pddl", text);
  p->file = mdesc::syntax::parse_file(p->sm, id, p->diags);
  return p;
}

void parse_and_check(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    auto p = parse(text);
    if (!p->file.domain) return state.SkipWithError("the file holds no domain");
    mdesc::sema::check_domain(p->sm, *p->file.domain, p->diags);
    if (p->diags.has_errors())
      return state.SkipWithError("the domain has lint errors; the benchmark wants the normal path");
    benchmark::DoNotOptimize(p->diags.diagnostics().size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(text.size()));
}

// What `mdesc lint` runs: sema::parse_and_check, which checks a large domain on a second
// thread while the parser reads its actions. Real time is the figure (two threads).
void parse_beside_check(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    mdesc::source::SourceManager sm;
    mdesc::diag::DiagnosticEngine diags;
    auto id = sm.add_buffer("bench.pddl", text);
    bool beside = false;
    auto file = mdesc::sema::parse_and_check(sm, id, diags, {}, &beside);
    if (!file.domain) return state.SkipWithError("the file holds no domain");
    if (diags.has_errors())
      return state.SkipWithError("the domain has lint errors; the benchmark wants the normal path");
    state.counters["beside"] = beside;
    benchmark::DoNotOptimize(diags.diagnostics().size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(text.size()));
}

// Sema alone: the domain is parsed once outside the timed loop.
void check_only(benchmark::State& state, const std::string& text) {
  auto p = parse(text);
  if (!p->file.domain) return state.SkipWithError("the file holds no domain");
  for (auto _ : state) {
    mdesc::diag::DiagnosticEngine diags;
    mdesc::sema::check_domain(p->sm, *p->file.domain, diags);
    benchmark::DoNotOptimize(diags.diagnostics().size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(text.size()));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string kitchen = read_all(std::string(MDESC_SOURCE_DIR) + "/domains/kitchen.pddl");
  benchmark::RegisterBenchmark("lint/kitchen/parse+check", parse_and_check, kitchen);
  benchmark::RegisterBenchmark("lint/kitchen/check", check_only, kitchen);
  std::string generated;
  if (const char* path = std::getenv("MDESC_BENCH_DOMAIN"); path && *path) {
    generated = read_all(path);
    benchmark::RegisterBenchmark("lint/generated/parse+check", parse_and_check, generated)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("lint/generated/check", check_only, generated)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("lint/generated/parse_and_check", parse_beside_check, generated)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
