// Per-cycle latency of the recognition engine: one Engine::step over N feasible actions, each
// with two descriptor calls, for every recognizer (0 argmax, 1 bayes, 2 maxent, 3 fused).
// Reports p50/p99 of single steps.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <random>

#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/load.hpp"

namespace {

using namespace mdesc;

const char* kDomain = R"((define (domain bench)
  (:requirements :strips :typing :motion-descriptors)
  (:types item surface manipulator - object)
  (:predicates (free ?m - manipulator) (on ?o - item ?s - surface) (held ?o - item))
  (:attributes (axis ?o - item) - line (roi ?s - surface) - plane)
  (:action pick
    :parameters (?o - item ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?o ?s))
    :effect (and (held ?o) (not (on ?o ?s)) (not (free ?m)))
    :motion (and (perpendicular-to ?o axis) (direction-of ?o axis)))))";

/// `n` items on a table, each with a vertical axis: `n` feasible picks.
std::unique_ptr<recognize::LoadedTask> make_case(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.2, 0.9);
  std::string objects =
      R"({"name":"table1","type":"surface","attributes":{"roi":{"plane":[[0,-1,0],[0,1,0],[1,1,0]]}}},{"name":"arm","type":"manipulator"})";
  std::string init = "\"(free arm)\"";
  for (int k = 0; k < n; ++k) {
    double x = u(rng), y = u(rng) - 0.55;
    objects += fmt::format(
        R"(,{{"name":"o{}","type":"item","attributes":{{"axis":{{"line":[[{},{},0],[{},{},0.05]]}}}}}})",
        k, x, y, x, y);
    init += fmt::format(",\"(on o{} table1)\"", k);
  }
  diag::DiagnosticEngine diags;
  auto loaded = recognize::load_task(
      {"bench.pddl", "bench.world.json", "", kDomain,
       fmt::format(R"({{"domain":"bench","objects":[{}],"init":[{}]}})", objects, init)},
      diags);
  if (!loaded.ok()) std::abort();
  return std::move(loaded.task);
}

void BM_EngineStep(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  const auto kind = static_cast<recognize::RecognizerKind>(state.range(1));
  static std::map<int, std::unique_ptr<recognize::LoadedTask>> cases;
  auto& c = cases[n];
  if (!c) c = make_case(n);
  recognize::EngineOptions o;
  o.recognizer = kind;
  recognize::Engine engine(*c->task, *c->model, o);
  if (engine.feasible().size() != static_cast<std::size_t>(n))
    state.SkipWithError("feasible set size");
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 0.05);
  std::vector<double> ns;
  ns.reserve(1 << 16);
  recognize::Sample s;
  s.p_WE = Eigen::Vector3d(0.3, 0, 0.4);
  s.dt = 0.01;
  double t = 0;
  for (auto _ : state) {
    s.t = t += 0.01;
    s.v_WE = Eigen::Vector3d(0.05 + g(rng), g(rng), -0.02 + g(rng));
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(engine.step(s).data());
    auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  std::sort(ns.begin(), ns.end());
  auto q = [&](double f) {
    return ns.empty() ? 0.0
                      : ns[static_cast<std::size_t>(f * static_cast<double>(ns.size() - 1))] / 1e3;
  };
  state.counters["p50_us"] = q(0.5);
  state.counters["p99_us"] = q(0.99);
  state.counters["action_samples_per_s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.SetLabel(std::string(recognize::recognizer_name(kind)));
}

BENCHMARK(BM_EngineStep)->ArgsProduct({{1000, 2000}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
