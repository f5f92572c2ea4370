// How long after an edit the language server has published a document's diagnostics, in
// process: from handing it the didChange (an incremental edit, as an editor sends for a
// keystroke) to the publishDiagnostics message leaving it, the debounce left out (add
// --debounce-ms, 5 by default, for what an editor sees). Every iteration changes the text, so
// each one lints the whole document again. p50 and p99 are counters, in milliseconds.
//
//   MDESC_BENCH_DOMAIN=/path/to/generated-50kb.pddl build/bin/mdesc_lsp_bench
//
// Without MDESC_BENCH_DOMAIN, domains/kitchen.pddl is measured. bench/lsp.sh generates the
// 50 KB motion domain (bench/gen_motion_domain.py) and runs this.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mdesc/lsp/server.hpp"

namespace {

using nlohmann::json;

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string rpc(const std::string& method, json params, int id = 0) {
  json m = {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
  if (id) m["id"] = id;
  return m.dump();
}

void diagnostics_after_edit(benchmark::State& state, const std::string& text) {
  const std::string uri = "file:///bench/domain.pddl";
  std::size_t published = 0, diagnostics = 0;
  mdesc::lsp::Server server({std::chrono::milliseconds(0)}, [&](std::string body) {
    if (body.find("\"textDocument/publishDiagnostics\"") == std::string::npos) return;
    ++published;
    diagnostics = json::parse(body)["params"]["diagnostics"].size();
  });
  server.receive(rpc("initialize", {{"capabilities", json::object()}}, 1));
  server.receive(rpc("initialized", json::object()));
  server.receive(rpc(
      "textDocument/didOpen",
      {{"textDocument", {{"uri", uri}, {"languageId", "pddl"}, {"version", 1}, {"text", text}}}}));
  server.tick(mdesc::lsp::Clock::now() + std::chrono::hours(1));
  // The edit: a ';' typed at the start of line 0 and deleted, in turn. Both domains start with
  // a comment, so the text stays lint-clean and every lint takes the normal path.
  const json at = {{"line", 0}, {"character", 0}};
  int version = 1;
  bool typed = false;
  std::vector<double> ms;
  for (auto _ : state) {
    typed = !typed;
    json change = typed ? json{{"range", {{"start", at}, {"end", at}}}, {"text", ";"}}
                        : json{{"range", {{"start", at}, {"end", {{"line", 0}, {"character", 1}}}}},
                               {"text", ""}};
    const std::string message =
        rpc("textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", ++version}}},
                                       {"contentChanges", json::array({change})}});
    const auto t0 = std::chrono::steady_clock::now();
    server.receive(message);
    server.tick();
    const auto t1 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(seconds);
    ms.push_back(seconds * 1e3);
  }
  if (published < ms.size()) state.SkipWithError("a change was not published");
  if (diagnostics != 0)
    state.SkipWithError("the domain has diagnostics; the benchmark wants it clean");
  std::sort(ms.begin(), ms.end());
  auto pct = [&](double p) {
    return ms.empty() ? 0.0
                      : ms[std::min(ms.size() - 1,
                                    static_cast<std::size_t>(p * static_cast<double>(ms.size())))];
  };
  state.counters["p50_ms"] = pct(0.50);
  state.counters["p99_ms"] = pct(0.99);
  state.counters["max_ms"] = ms.empty() ? 0.0 : ms.back();
  state.counters["KB"] = static_cast<double>(text.size()) / 1024.0;
  state.counters["diagnostics"] = static_cast<double>(diagnostics);
}

const std::string& kitchen() {
  static const std::string text = read_all(MDESC_SOURCE_DIR "/domains/kitchen.pddl");
  return text;
}

void BM_LspDiagnosticsKitchen(benchmark::State& state) { diagnostics_after_edit(state, kitchen()); }
BENCHMARK(BM_LspDiagnosticsKitchen)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_LspDiagnosticsGenerated(benchmark::State& state) {
  const char* path = std::getenv("MDESC_BENCH_DOMAIN");
  if (!path || !*path) return state.SkipWithError("set MDESC_BENCH_DOMAIN (bench/lsp.sh does)");
  static const std::string text = read_all(path);
  diagnostics_after_edit(state, text);
}
BENCHMARK(BM_LspDiagnosticsGenerated)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
