// The live loop at 100 Hz on the monotonic clock: cycle work time and wake-up jitter, with an
// engine that does what the recognizer does each cycle for 1,000 feasible actions (batch
// descriptor costs with MotionTable::cost_actions, then a Bayes belief update), the sim arm, and
// optionally the trace recorder. Each benchmark runs the real loop for MDESC_LIVE_BENCH_SECONDS
// (default 5) of wall time and reports the loop's own statistics as counters (microseconds):
//   work_p50/p99/max   wake-up to end of the cycle's work
//   jitter_p50/p99/max wake-up lateness after the absolute deadline
//   missed, overruns   skipped deadlines, cycles whose work exceeded the period
// BM_EngineStep times one engine step alone (Google Benchmark's own timing).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "mdesc/descriptor/motion_table.hpp"
#include "mdesc/live/loop.hpp"
#include "mdesc/live/record.hpp"
#include "mdesc/recognize/recognizer.hpp"

namespace {

using namespace mdesc;
using Eigen::Vector3d;

/// A stand-in for the recognizer engine: `n` feasible pick/place/pour/wipe-like actions over
/// distinct objects (the worst case: no call shared), costed and folded into a Bayes belief.
class CostingEngine : public live::IntentionEngine {
 public:
  explicit CostingEngine(int n)
      : recognizer_(recognize::make_recognizer(recognize::kDefaultRecognizer, {})) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    for (int i = 0; i < n; ++i) {
      const Vector3d c(u(rng), u(rng), std::abs(u(rng)));
      // append, not operator+: GCC 12 -Wrestrict false positive on "x" + string.
      const std::string object = std::string("o").append(std::to_string(i));
      descriptor::GeometryId g;
      std::vector<descriptor::GroundedCall> calls;
      using D = descriptor::DescriptorId;
      switch (i % 4) {
        case 0:
          g = geo_.add(object, "axis", descriptor::LineAttr{c, c + Vector3d(0, 0, 0.1)});
          calls = {{D::kDirectionOf, 1.0, g}, {D::kPerpendicularTo, 1.0, g}};
          break;
        case 2:
          g = geo_.add(object, "frame", descriptor::FrameAttr{c, Eigen::Quaterniond::Identity()});
          calls = {{D::kDirectionOf, 1.0, g}, {D::kTilt, 1.0, g}};
          break;
        default:
          g = geo_.add(object, "roi",
                       descriptor::PlaneAttr{c + Vector3d(0.3, 0, 0), c, c + Vector3d(0, 0.3, 0)});
          calls = {{D::kPerpendicularTo, 1.0, g}, {D::kDirectionOf, 1.0, g}};
          break;
      }
      feasible_.push_back(table_.add_action(calls, geo_));
    }
    costs_.resize(feasible_.size());
    evidence_.resize(feasible_.size());
    recognizer_->reset(feasible_.size());
  }

  live::Intention step(const live::CycleInput& in) override {
    descriptor::MotionSample s;
    s.p_WE = in.pose.p_BE;
    s.v_WE = in.velocity.v_B;
    s.w_WE = in.velocity.w_B;
    s.dt = 0.01;
    table_.cost_actions(geo_, s, {}, feasible_, costs_, scratch_);
    for (std::size_t i = 0; i < costs_.size(); ++i) {
      evidence_[i].cost = costs_[i].evidence == descriptor::Evidence::kNone
                              ? std::nullopt
                              : std::optional<double>(costs_[i].cost);
    }
    recognize::SampleEvidence e;
    e.dt = s.dt;
    e.p_WE = s.p_WE;
    e.v_WE = s.v_WE;
    e.linear_idle = s.v_WE.norm() < 1e-3;
    e.actions = evidence_;
    recognizer_->update(e);
    live::Intention out;
    if (const auto top = recognizer_->intention()) {
      out.action = names_[*top % names_.size()];
      out.p = recognizer_->probabilities()[*top];
    }
    return out;
  }

 private:
  descriptor::GeometryStore geo_;
  descriptor::MotionTable table_;
  descriptor::CostScratch scratch_;
  std::vector<descriptor::ActionIndex> feasible_;
  std::vector<descriptor::ActionCost> costs_;
  std::vector<recognize::ActionEvidence> evidence_;
  std::unique_ptr<recognize::Recognizer> recognizer_;
  std::vector<std::string> names_{"pick", "place", "pour", "wipe"};
};

/// An operator sweeping the knob: a command that turns slowly, always fresh.
class SweepInput : public live::Input {
 public:
  std::string describe() const override { return "sweep"; }
  void poll(live::Clock::time_point now, live::InputPoll& out) override {
    const double a = 0.5 * std::chrono::duration<double>(now.time_since_epoch()).count();
    out.has_command = true;
    out.command.v_B = Vector3d(0.1 * std::cos(a), 0.1 * std::sin(a), -0.02);
    out.last_heard = now;
  }
};

double bench_seconds() {
  const char* s = std::getenv("MDESC_LIVE_BENCH_SECONDS");
  const double v = s ? std::atof(s) : 5.0;
  return v > 0 ? v : 5.0;
}

// Args: feasible actions, realtime (SCHED_FIFO + mlockall), record to a file.
void BM_Loop100Hz(benchmark::State& state) {
  const int actions = static_cast<int>(state.range(0));
  CostingEngine engine(actions);
  SweepInput input;
  live::SimArmOptions sim;
  sim.workspace = Eigen::AlignedBox3d(Vector3d(-10, -10, -10), Vector3d(10, 10, 10));
  live::LoopOptions o;
  o.rate_hz = 100;
  o.duration = bench_seconds();
  o.realtime = state.range(1) != 0;
  o.safety.max_lateness = 1.0;  // measure, don't zero
  live::LoopReport r;
  for (auto _ : state) {
    auto arm = live::make_sim_arm(sim);
    std::FILE* f = state.range(2) ? std::tmpfile() : nullptr;
    std::unique_ptr<live::TraceRecorder> rec;
    std::vector<live::CycleSink*> sinks;
    if (f) {
      rec = std::make_unique<live::TraceRecorder>(f, live::TraceHeader{});
      sinks.push_back(rec.get());
    }
    std::atomic<int> stop{0};
    r = live::run_loop(input, *arm, engine, sinks, o, stop);
    if (f) std::fclose(f);
  }
  auto us = [](double s) { return s * 1e6; };
  state.counters["work_p50_us"] = us(r.work.p50);
  state.counters["work_p99_us"] = us(r.work.p99);
  state.counters["work_max_us"] = us(r.work.max);
  state.counters["jitter_p50_us"] = us(r.jitter.p50);
  state.counters["jitter_p99_us"] = us(r.jitter.p99);
  state.counters["jitter_max_us"] = us(r.jitter.max);
  state.counters["cycles"] = static_cast<double>(r.cycles);
  state.counters["missed"] = static_cast<double>(r.missed_deadlines);
  state.counters["overruns"] = static_cast<double>(r.overruns);
  state.counters["rt"] = r.realtime_granted ? 1 : 0;
}
BENCHMARK(BM_Loop100Hz)
    ->ArgNames({"actions", "realtime", "record"})
    ->Args({0, 0, 0})
    ->Args({1000, 0, 0})
    ->Args({1000, 0, 1})
    ->Args({1000, 1, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_EngineStep(benchmark::State& state) {
  CostingEngine engine(static_cast<int>(state.range(0)));
  live::CycleInput in;
  in.pose.p_BE = Vector3d(0.2, 0, 0.4);
  double a = 0;
  for (auto _ : state) {
    a += 0.01;
    in.velocity.v_B = Vector3d(0.1 * std::cos(a), 0.1 * std::sin(a), -0.02);
    benchmark::DoNotOptimize(engine.step(in));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EngineStep)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
