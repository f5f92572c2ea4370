#include "mdesc/eval/simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "mdesc/descriptor/geometry.hpp"

namespace mdesc::eval {

std::optional<ApproachStyle> parse_approach_style(std::string_view s) {
  if (s == "auto") return ApproachStyle::kAuto;
  if (s == "above") return ApproachStyle::kAbove;
  if (s == "side") return ApproachStyle::kSide;
  return std::nullopt;
}

namespace {

using Eigen::Vector3d;
using descriptor::AttributeValue;

const Vector3d kUp_W = Vector3d::UnitZ();
constexpr double kPreGraspOffset = 0.12;  ///< m: where an approach's last straight leg starts
constexpr double kFinalTolerance = 0.008;  ///< m: close enough to grasp or set down
constexpr double kWaypointTolerance = 0.02;  ///< m: close enough to an intermediate waypoint

// Reproducible random numbers: mt19937_64's sequence is fixed by the standard, the standard
// distributions are not, so the few needed are written out here.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  int uniform_int(int a, int b) { return a + static_cast<int>(uniform() * (b - a + 1)); }
  bool chance(double p) { return uniform() < p; }
  double normal() {  // Box-Muller, both values used
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0) u1 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * uniform();
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 g_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// One piece of the operator's plan.
struct Phase {
  enum class Kind { kMove, kHold, kTilt } kind = Kind::kMove;
  Vector3d target_W = Vector3d::Zero();  ///< move: where to (m)
  double tolerance = kWaypointTolerance;  ///< move: done within this (m)
  double speed_scale = 1.0;               ///< move: fraction of the operator's max speed
  double time_limit = 0;                  ///< move: give up after this (s); 0 = none
  double duration = 0;                    ///< hold (s)
  Vector3d axis_W = Vector3d::UnitX();    ///< tilt: unit rotation axis
  double angle = 0, angular_speed = 0;    ///< tilt: rad, rad/s
};

Phase move_to(const Vector3d& p_W, double tolerance = kWaypointTolerance, double speed = 1.0) {
  Phase ph;
  ph.target_W = p_W;
  ph.tolerance = tolerance;
  ph.speed_scale = speed;
  return ph;
}

Phase hold(double seconds) {
  Phase ph;
  ph.kind = Phase::Kind::kHold;
  ph.duration = seconds;
  return ph;
}

/// The operator's hand on the device and the arm that integrates the command.
class Operator {
 public:
  Operator(const OperatorModel& op, Rng& rng, const Vector3d& p_WE, std::vector<trace::TraceRecord>& out)
      : op_(op), rng_(rng), p_WE_(p_WE), out_(out), dt_(1.0 / op.rate) {}

  const Vector3d& position() const { return p_WE_; }
  double now() const { return static_cast<double>(k_) / op_.rate; }
  /// The time of the latest sample (commit lines carry it).
  double last_t() const { return k_ ? static_cast<double>(k_ - 1) / op_.rate : 0.0; }
  void set_label(std::optional<std::string> label) {
    pending_label_ = true;
    label_ = std::move(label);
  }

  void run(const Phase& ph) {
    switch (ph.kind) {
      case Phase::Kind::kHold:
        for (double t = 0; t < ph.duration; t += dt_) emit(Vector3d::Zero(), Vector3d::Zero());
        break;
      case Phase::Kind::kTilt: {
        const double seconds = ph.angle / ph.angular_speed;
        for (double t = 0; t < seconds; t += dt_) emit(Vector3d::Zero(), ph.axis_W * ph.angular_speed);
        break;
      }
      case Phase::Kind::kMove: move(ph); break;
    }
  }

 private:
  double noise(double level) const { return level * op_.noise; }

  /// Closed-loop reaching: bell-shaped (minimum-jerk) sub-movements toward the target, the
  /// heading re-aimed every reaim_min..reaim_max seconds with a fresh aiming error, and a
  /// corrective sub-movement whenever one ends outside the tolerance.
  void move(const Phase& ph) {
    double elapsed = 0, next_aim = 0, sub_t = 0, sub_T = 0, sub_D = 0, pause_left = 0;
    int subs = 0;
    Vector3d dir_W = Vector3d::Zero();
    auto aim = [&] {
      const Vector3d d = ph.target_W - p_WE_;
      dir_W = d.norm() > 1e-9 ? perturbed(d.normalized()) : Vector3d::Zero();
      next_aim = elapsed + rng_.uniform(op_.reaim_min, op_.reaim_max);
    };
    auto start_sub = [&] {
      sub_D = (ph.target_W - p_WE_).norm();
      const double v_peak = op_.max_speed * ph.speed_scale * rng_.uniform(0.8, 1.2);
      sub_T = std::max(0.3, 1.875 * sub_D / v_peak);  // min-jerk: peak speed = 1.875 D / T
      sub_t = 0;
      ++subs;
      aim();
    };
    if ((ph.target_W - p_WE_).norm() <= ph.tolerance) return;
    start_sub();
    for (;;) {
      if (ph.time_limit > 0 && elapsed >= ph.time_limit) return;
      if (pause_left > 0) {
        pause_left -= dt_;
        emit(Vector3d::Zero(), Vector3d::Zero());
        elapsed += dt_;
        continue;
      }
      if (rng_.chance(noise(op_.pause_rate) * dt_)) {
        pause_left = rng_.uniform(0.2, std::max(0.2, op_.pause_max));
        continue;
      }
      if (sub_t >= sub_T) {
        if ((ph.target_W - p_WE_).norm() <= ph.tolerance || subs >= 8) return;
        start_sub();
      }
      if (elapsed >= next_aim) aim();
      const double tau = sub_t / sub_T;
      const double speed = sub_D / sub_T * 30.0 * tau * tau * (1 - tau) * (1 - tau);  // m/s
      emit(speed * dir_W, Vector3d::Zero());
      sub_t += dt_;
      elapsed += dt_;
    }
  }

  /// `u` (unit) turned by a normal aiming error about a random axis perpendicular to it.
  Vector3d perturbed(const Vector3d& u) {
    const double sigma = noise(op_.heading_noise);
    if (sigma <= 0) return u;
    Vector3d r(rng_.normal(), rng_.normal(), rng_.normal());
    Vector3d side = r - r.dot(u) * u;
    if (side.norm() < 1e-9) return u;
    side.normalize();
    const double a = sigma * rng_.normal();
    return (std::cos(a) * u + std::sin(a) * side).normalized();
  }

  /// The device: cross-talk noise per axis, dead zone, quantisation to `levels` counts.
  double device(double value, double full_scale) {
    double x = value / full_scale + noise(op_.crosstalk) * rng_.normal();
    x = std::clamp(x, -1.0, 1.0);
    if (std::abs(x) < op_.dead_zone) return 0.0;
    return std::round(x * op_.levels) / op_.levels * full_scale;
  }

  void emit(const Vector3d& v_intended_W, const Vector3d& w_intended_W) {
    trace::TraceRecord r;
    r.t = now();
    r.has_sample = true;
    r.dt = dt_;
    // What the arm reports: 10 um resolution. The command is kept to 1 um/s, below any
    // device's resolution, so that traces stay short (shortest round-trip decimals).
    for (int i = 0; i < 3; ++i) r.position_W[i] = std::round(p_WE_[i] * 1e5) / 1e5;
    for (int i = 0; i < 3; ++i)
      r.linear_W[i] = std::round(device(v_intended_W[i], op_.full_scale) * 1e6) / 1e6;
    Vector3d w_W;
    for (int i = 0; i < 3; ++i) w_W[i] = std::round(device(w_intended_W[i], op_.full_scale_angular) * 1e6) / 1e6;
    if (!w_W.isZero()) r.angular_W = w_W;  // absent reads as 0: smaller traces
    if (pending_label_) {
      r.label_change = label_ ? trace::LabelChange::kAction : trace::LabelChange::kNull;
      if (label_) r.label = *label_;
      pending_label_ = false;
    }
    out_.push_back(std::move(r));
    p_WE_ += out_.back().linear_W * dt_;  // the arm follows the command: p += v dt (m)
    ++k_;
  }

  const OperatorModel& op_;
  Rng& rng_;
  Vector3d p_WE_;
  std::vector<trace::TraceRecord>& out_;
  double dt_;
  std::uint64_t k_ = 0;
  bool pending_label_ = false;
  std::optional<std::string> label_;
};

/// `v` moved by `d_W` (m); a frame keeps its orientation.
AttributeValue translated(const AttributeValue& v, const Vector3d& d_W) {
  return std::visit(
      [&](const auto& x) -> AttributeValue {
        using T = std::decay_t<decltype(x)>;
        T y = x;
        if constexpr (std::is_same_v<T, descriptor::PointAttr>) y.p_W += d_W;
        else if constexpr (std::is_same_v<T, descriptor::LineAttr>) y.a_W += d_W, y.b_W += d_W;
        else if constexpr (std::is_same_v<T, descriptor::PlaneAttr>) y.a_W += d_W, y.b_W += d_W, y.c_W += d_W;
        else y.o_W += d_W;
        return y;
      },
      v);
}

/// Unit normal of a plane, pointing up (+z) where it can.
Vector3d up_normal(const descriptor::PlaneAttr& s) {
  Vector3d n = descriptor::plane_normal_W(s).normalized();
  return n.z() < 0 ? Vector3d(-n) : n;
}

/// Unit horizontal direction from `from` toward `to`; +x when they are above each other.
Vector3d horizontal_toward(const Vector3d& from, const Vector3d& to) {
  Vector3d d = to - from;
  d.z() = 0;
  return d.norm() > 1e-6 ? d.normalized() : Vector3d::UnitX();
}

std::string action_text(const ground::Task& task, ground::ActionRef a) {
  std::string s = task.schemas[a.schema].name;
  for (ground::ObjectId o : a.args) s += " " + task.object_names[o];
  return s;
}

class Planner {
 public:
  Planner(const ground::Task& task, const recognize::MotionModel& model, const world::World& world,
          const SimulationSpec& spec, Simulation& sim)
      : task_(task), model_(model), world_(world), spec_(spec), sim_(sim), rng_(spec.seed),
        attributes_(task.attributes),
        hand_(spec.op, rng_, world.manipulator ? world.manipulator->p_WE : Vector3d(0.3, 0, 0.4), sim.records) {}

  void run() {
    ground::Grounder grounder(task_);
    hand_.set_label(std::nullopt);
    hand_.run(hold(rng_.uniform(0.2, 0.5)));  // the operator gets ready
    for (std::size_t i = 0; i < spec_.actions.size(); ++i) {
      const SimulatedAction& a = spec_.actions[i];
      const std::string text = action_text(task_, a.action);
      if (!grounder.is_applicable(a.action)) {
        sim_.error = fmt::format("action {} '{}' is not applicable {}", i + 1, text,
                                 i ? "after the actions before it" : "in the initial state");
        return;
      }
      hand_.set_label(text);
      if (auto e = play(a); !e.empty()) {
        sim_.error = fmt::format("action {} '{}': {}", i + 1, text, e);
        return;
      }
      grounder.apply(a.action);
      trace::TraceRecord c;
      c.t = hand_.last_t();
      c.commit = text;
      sim_.records.push_back(std::move(c));
      if (moved_) {
        sim_.records.push_back(std::move(*moved_));
        moved_.reset();
      }
      if (i + 1 < spec_.actions.size()) {
        hand_.set_label(std::nullopt);
        hand_.run(hold(rng_.uniform(0.1, 0.3)));  // between actions: nothing intended
      }
    }
  }

 private:
  const AttributeValue* attribute(ground::ObjectId o, ground::AttributeId a) const {
    const auto& v = attributes_[o * task_.attribute_names.size() + a];
    return v ? &*v : nullptr;
  }

  const recognize::SchemaCall* find_call(ground::SchemaId s, descriptor::DescriptorId id) const {
    for (const auto& c : model_.calls(s))
      if (c.id == id) return &c;
    return nullptr;
  }

  std::string play(const SimulatedAction& sa) {
    const ground::GroundAction& a = sa.action;
    const auto* dir = find_call(a.schema, descriptor::DescriptorId::kDirectionOf);
    const auto* rot = find_call(a.schema, descriptor::DescriptorId::kRotateAround);
    if (!dir && !rot) return "its :motion has no direction-of or rotate-around target to steer toward";
    if (dir) {
      const ground::ObjectId o = a.args[dir->parameter];
      const AttributeValue* target = attribute(o, dir->attribute);
      if (!target) return fmt::format("{} has no attribute {}", task_.object_names[o], task_.attribute_names[dir->attribute]);
      const auto* par = find_call(a.schema, descriptor::DescriptorId::kParallelTo);
      if (const auto* plane = std::get_if<descriptor::PlaneAttr>(target)) {
        if (par) wipe(*plane);
        else place(*plane);
      } else if (const auto* frame = std::get_if<descriptor::FrameAttr>(target)) {
        pour(*frame);
      } else if (const auto* line = std::get_if<descriptor::LineAttr>(target)) {
        grasp(o, dir->attribute, *line, sa.style);
      } else {
        hand_.run(move_to(std::get<descriptor::PointAttr>(*target).p_W, kFinalTolerance));
      }
    }
    if (rot) {
      const AttributeValue* around = attribute(a.args[rot->parameter], rot->attribute);
      const auto axis = around ? descriptor::axis_of(*around) : std::nullopt;
      if (!axis) return "its rotate-around target has no axis";
      circles(*axis);
    }
    return {};
  }

  void grasp(ground::ObjectId o, ground::AttributeId attr, const descriptor::LineAttr& line, ApproachStyle style) {
    maybe_hesitate(o, attr);
    const Vector3d u = descriptor::line_direction_W(line).normalized();
    const bool standing = std::abs(u.z()) > std::cos(std::numbers::pi / 4);
    if (style == ApproachStyle::kAuto) style = standing ? ApproachStyle::kSide : ApproachStyle::kAbove;
    const Vector3d g_W = descriptor::closest_on_segment_W(line.a_W, line.b_W, hand_.position());
    hand_.run(move_to(pre_grasp(g_W, style)));
    hand_.run(move_to(g_W, kFinalTolerance, 0.6));
    hand_.run(hold(rng_.uniform(0.2, 0.4)));  // closing the gripper
    held_ = Held{o, hand_.position()};
  }

  Vector3d pre_grasp(const Vector3d& g_W, ApproachStyle style) const {
    if (style == ApproachStyle::kAbove) return g_W + kPreGraspOffset * kUp_W;
    return g_W + kPreGraspOffset * horizontal_toward(g_W, hand_.position());
  }

  /// People sometimes head for a similar object first (same type if any, else one with the
  /// same attribute), then notice and switch.
  void maybe_hesitate(ground::ObjectId o, ground::AttributeId attr) {
    if (!rng_.chance(std::min(1.0, spec_.op.hesitation * spec_.op.noise))) return;
    const world::WorldObject* self = world_.find_object(task_.object_names[o]);
    std::vector<ground::ObjectId> same_type, same_attribute;
    for (ground::ObjectId x = 0; x < task_.object_names.size(); ++x) {
      if (x == o || !attribute(x, attr)) continue;
      same_attribute.push_back(x);
      const world::WorldObject* other = world_.find_object(task_.object_names[x]);
      if (self && other && other->types == self->types) same_type.push_back(x);
    }
    const auto& pool = same_type.empty() ? same_attribute : same_type;
    if (pool.empty()) return;
    const ground::ObjectId d = pool[static_cast<std::size_t>(rng_.uniform() * static_cast<double>(pool.size()))];
    const AttributeValue* v = attribute(d, attr);
    Phase ph = move_to(descriptor::closest_W(*v, hand_.position()) + kPreGraspOffset * kUp_W);
    ph.time_limit = rng_.uniform(0.4, 1.0);
    hand_.run(ph);
    hand_.run(hold(rng_.uniform(0.1, 0.3)));  // noticing
  }

  void place(const descriptor::PlaneAttr& roi) {
    const Vector3d n = up_normal(roi);
    Vector3d base_W = descriptor::closest_on_region_W(roi, hand_.position());
    double height = 0.05;
    if (held_) {
      base_W = descriptor::closest_on_region_W(roi, held_->grasp_W);
      height = std::max(0.02, (held_->grasp_W - base_W).dot(n));
    }
    const double a = rng_.uniform(0, 2 * std::numbers::pi);
    const Vector3d spot_W = descriptor::closest_on_region_W(
        roi, base_W + rng_.uniform(0.05, 0.15) * Vector3d(std::cos(a), std::sin(a), 0));
    const Vector3d down_W = spot_W + height * n;
    hand_.run(move_to(down_W + kPreGraspOffset * n));
    hand_.run(move_to(down_W, kFinalTolerance, 0.6));
    hand_.run(hold(rng_.uniform(0.2, 0.4)));  // opening the gripper
    if (held_) release();
  }

  /// The placed object is where the hand let go of it: its attributes move with it, and the
  /// trace says so in an "objects" line after the commit.
  void release() {
    const Vector3d d_W = hand_.position() - held_->grasp_W;
    trace::TraceRecord r;
    r.t = hand_.last_t();
    const std::size_t na = task_.attribute_names.size();
    for (std::size_t k = 0; k < na; ++k) {
      auto& v = attributes_[held_->object * na + k];
      if (!v) continue;
      v = translated(*v, d_W);
      r.objects.push_back({task_.object_names[held_->object], task_.attribute_names[k], *v});
    }
    if (!r.objects.empty()) moved_ = std::move(r);
    held_.reset();
  }

  void wipe(const descriptor::PlaneAttr& roi) {
    const Vector3d n = up_normal(roi);
    constexpr double height = 0.03;  // m: the sponge under the hand
    const Vector3d start_W = descriptor::closest_on_region_W(roi, hand_.position()) + height * n;
    hand_.run(move_to(start_W, 0.015));
    const double a = rng_.uniform(0, std::numbers::pi);
    Vector3d e = Vector3d(std::cos(a), std::sin(a), 0);
    e = (e - e.dot(n) * n).normalized();
    const int strokes = rng_.uniform_int(4, 6);
    const double half = 0.5 * rng_.uniform(0.10, 0.18);
    for (int s = 0; s < strokes; ++s) {
      const Vector3d aim_W = start_W + (s % 2 ? -half : half) * e;
      hand_.run(move_to(descriptor::closest_on_region_W(roi, aim_W) + height * n, 0.02));
    }
  }

  void pour(const descriptor::FrameAttr& frame) {
    const Vector3d from_W = hand_.position();
    hand_.run(move_to(frame.o_W, 0.015));
    Vector3d axis_W = horizontal_toward(from_W, frame.o_W).cross(kUp_W);
    axis_W = axis_W.norm() > 1e-6 ? axis_W.normalized() : Vector3d::UnitX();
    Phase tilt;
    tilt.kind = Phase::Kind::kTilt;
    tilt.axis_W = axis_W;
    tilt.angle = rng_.uniform(1.3, 1.8);
    tilt.angular_speed = rng_.uniform(0.6, 0.9);
    hand_.run(tilt);
    hand_.run(hold(rng_.uniform(0.5, 1.2)));  // the liquid runs
  }

  /// Stirring / turning around an axis: two circles of 5 cm radius, 12 waypoints a turn.
  void circles(const descriptor::Axis& axis) {
    const Vector3d& u = axis.unit_W;
    const Vector3d p = hand_.position();
    const Vector3d c_W = axis.origin_W + (p - axis.origin_W).dot(u) * u;
    Vector3d e1 = p - c_W;
    e1 = e1.norm() > 1e-6 ? Vector3d(e1.normalized()) : u.unitOrthogonal();
    const Vector3d e2 = u.cross(e1);
    constexpr double kRadius = 0.05;
    for (int k = 0; k <= 24; ++k) {
      const double a = 2 * std::numbers::pi * k / 12.0;
      hand_.run(move_to(c_W + kRadius * (std::cos(a) * e1 + std::sin(a) * e2), 0.015));
    }
  }

  struct Held {
    ground::ObjectId object;
    Vector3d grasp_W;  ///< where the hand was when it grasped it (m)
  };

  const ground::Task& task_;
  const recognize::MotionModel& model_;
  const world::World& world_;
  const SimulationSpec& spec_;
  Simulation& sim_;
  Rng rng_;
  std::vector<std::optional<AttributeValue>> attributes_;  ///< the world as it is now
  Operator hand_;
  std::optional<Held> held_;
  std::optional<trace::TraceRecord> moved_;
};

}  // namespace

Simulation simulate(const ground::Task& task, const recognize::MotionModel& model, const world::World& world,
                    const SimulationSpec& spec) {
  Simulation sim;
  sim.header.period = 1.0 / spec.op.rate;
  if (!spec.world_name.empty()) sim.header.world = spec.world_name;
  const OperatorModel& op = spec.op;
  const bool valid = std::isfinite(op.rate) && op.rate > 0 && op.max_speed > 0 && op.reaim_min > 0 &&
                     op.reaim_max >= op.reaim_min && op.full_scale > 0 && op.full_scale_angular > 0 &&
                     op.levels > 0 && op.dead_zone >= 0 && op.dead_zone < 1 && op.noise >= 0;
  if (!valid) {
    sim.error = "the operator model's parameters are out of range";
    return sim;
  }
  if (spec.actions.empty()) {
    sim.error = "no actions to simulate";
    return sim;
  }
  Planner(task, model, world, spec, sim).run();
  return sim;
}

}  // namespace mdesc::eval
