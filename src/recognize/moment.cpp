#include "mdesc/recognize/moment.hpp"

#include <fmt/format.h>

namespace mdesc::recognize {
namespace {

/// Runs the trace up to `at` and keeps the sample there.
class StopAt final : public TraceListener {
 public:
  explicit StopAt(double at) : at_(at) {}
  void on_sample(const Engine&, const trace::TraceRecord& r) override {
    if (r.t < at_ - 1e-9) return;
    Sample s;
    s.t = r.t;
    s.p_WE = r.position_W;
    s.v_WE = r.linear_W;
    s.w_WE = r.angular_W.value_or(Eigen::Vector3d::Zero());
    s.dt = r.dt > 0 ? r.dt : 0.01;
    sample_ = s;
  }
  bool done() const override { return sample_.has_value(); }
  std::optional<Sample> sample_;

 private:
  double at_;
};

}  // namespace

TraceMoment moment_from_trace(Engine& engine, const std::string& path, double at,
                              const ReplayOptions& options) {
  StopAt stop(at);
  if (auto out = replay_trace(engine, path, options, stop); out.error)
    return {diag::failure(out.error->id, out.error->message), std::move(out.error)};
  if (!stop.sample_)
    return {diag::failure(diag::DiagId::BadOptionValue,
                          fmt::format("'{}' has no sample at or after t = {} s", path, at))};
  return {*stop.sample_};
}

bool moment_from_command(Engine& engine, const world::World& world, const Command& command,
                         Sample& sample) {
  if (command.position)
    sample.p_WE = *command.position;
  else if (world.manipulator)
    sample.p_WE = world.manipulator->p_WE;
  if (command.linear) sample.v_WE = *command.linear;
  if (command.angular) sample.w_WE = *command.angular;
  if (!sample.p_WE.allFinite() || !sample.v_WE.allFinite() || !sample.w_WE.allFinite())
    return false;
  sample.dt = 0.01;
  engine.step(sample);
  return true;
}

}  // namespace mdesc::recognize
