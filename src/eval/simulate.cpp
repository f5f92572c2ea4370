#include "mdesc/eval/simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

using descriptor::AttributeValue;
using Eigen::Vector3d;

const Vector3d kUp_W = Vector3d::UnitZ();
constexpr double kPreGraspOffset = 0.12;     ///< m: where an approach's last straight leg starts
constexpr double kFinalTolerance = 0.008;    ///< m: close enough to grasp or set down
constexpr double kWaypointTolerance = 0.02;  ///< m: close enough to an intermediate waypoint
/// s: a movement of the bursting or assisted operator gives up after this, so that no
/// combination of options can loop for ever (a movement takes seconds).
constexpr double kPhaseLimit = 120;
/// s: the assistance slows down within max_speed times this of its goal (it arrives smoothly).
constexpr double kAssistTimeConstant = 0.5;
/// A stick axis is pushed when its share of the intended direction is at least this times the
/// largest one's: tan 22.5 deg, the boundary between an axis and a diagonal of a 2-axis stick.
constexpr double kStickShare = 0.41421356237309503;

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
  Vector3d target_W = Vector3d::Zero();   ///< move: where to (m)
  double tolerance = kWaypointTolerance;  ///< move: done within this (m)
  double speed_scale = 1.0;               ///< move: fraction of the operator's max speed
  double time_limit = 0;                  ///< move: give up after this (s); 0 = none
  double duration = 0;                    ///< hold (s)
  bool still = false;                     ///< hold: the hand off the device (exactly 0)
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

/// The hand off the device for `seconds`.
Phase still(double seconds) {
  Phase ph = hold(seconds);
  ph.still = true;
  return ph;
}

/// Thrown by Operator::emit past SimulationSpec::max_samples; simulate() turns it into an error.
struct SampleBudgetSpent {};

/// The operator's hand on the device and the arm that integrates the command.
class Operator {
 public:
  Operator(const OperatorModel& op, Rng& rng, const Vector3d& p_WE,
           std::vector<trace::TraceRecord>& out, std::uint64_t max_samples)
      : op_(op), rng_(rng), p_WE_(p_WE), out_(out), dt_(1.0 / op.rate), max_samples_(max_samples) {}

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
      case Phase::Kind::kHold: {
        // A resting operator lets go of the device whenever it does not steer.
        const bool on = !ph.still && op_.rest_fraction <= 0;
        for (double t = 0; t < ph.duration; t += dt_) emit(Vector3d::Zero(), Vector3d::Zero(), on);
        break;
      }
      case Phase::Kind::kTilt: {
        if (op_.rest_fraction > 0 || op_.saturate) {
          tilt_bursts(ph);
          break;
        }
        const double seconds = ph.angle / ph.angular_speed;
        for (double t = 0; t < seconds; t += dt_)
          emit(Vector3d::Zero(), ph.axis_W * ph.angular_speed);
        break;
      }
      case Phase::Kind::kMove:
        if (op_.rest_fraction > 0 || op_.saturate || op_.autonomy > 0)
          move_bursts(ph);
        else
          move(ph);
        break;
    }
  }

 private:
  double noise(double level) const { return level * op_.noise; }

  /// The realistic operator's reaching: bursts of command toward the target (a bell-shaped
  /// sub-movement, or with `saturate` the stick held at its stop), each from a fresh aim,
  /// with rests (rest_fraction) or pauses between them; under shared control, assisted().
  void move_bursts(const Phase& ph) {
    if ((ph.target_W - p_WE_).norm() <= ph.tolerance) return;
    if (op_.autonomy > 0) {
      assisted(ph);
      return;
    }
    double elapsed = 0;
    int reaching = 0;  // bursts meant to end at the target; like move(), give up after 8
    for (;;) {
      if (ph.time_limit > 0 && elapsed >= ph.time_limit) return;
      if (elapsed >= kPhaseLimit || reaching >= 8) return;
      if ((ph.target_W - p_WE_).norm() <= ph.tolerance) return;
      // Without rests a burst lasts until the next re-aim: the stick is held, its direction
      // changes.
      const double T =
          op_.rest_fraction > 0 ? burst_duration() : rng_.uniform(op_.reaim_min, op_.reaim_max);
      if (burst(ph, T, elapsed)) ++reaching;
      if (op_.rest_fraction > 0)
        elapsed += rest();
      else if (rng_.chance(noise(op_.pause_rate) * T))
        elapsed += pause();
    }
  }

  /// One burst of command of about `T` seconds toward ph.target_W; true when it was meant to
  /// end there (it does not stop short of it on purpose). Advances `elapsed` (s).
  bool burst(const Phase& ph, double T, double& elapsed) {
    const Vector3d d_W = ph.target_W - p_WE_;
    const double D = d_W.norm();
    if (D <= 1e-9) return true;
    const Vector3d u_W = d_W / D;
    const Vector3d dir_W = perturbed(u_W);
    if (op_.saturate) {
      Vector3d v_W = op_.full_scale * stick(dir_W);
      double closing = v_W.dot(u_W);  // m/s toward the target
      if (closing <= 1e-9) {  // the aiming error turned the stick away: the operator sees it
        v_W = op_.full_scale * stick(u_W);
        closing = v_W.dot(u_W);
      }
      // Let go when the target should be reached along the line of sight, which the stick's
      // fixed speed makes a matter of timing alone.
      const bool reaching = D / closing <= T;
      const long n = std::max(1L, std::lround(std::min(T, D / closing) / dt_));
      for (long k = 0; k < n; ++k) {
        emit(v_W, Vector3d::Zero());
        elapsed += dt_;
        if ((ph.target_W - p_WE_).norm() <= ph.tolerance) break;
      }
      return reaching;
    }
    const double v_peak = op_.max_speed * ph.speed_scale * rng_.uniform(0.8, 1.2);
    const double D_sub = std::min(D, v_peak * T / 1.875);  // min-jerk: peak speed = 1.875 D / T
    const double T_sub = std::max(0.15, 1.875 * D_sub / v_peak);
    for (double t = 0; t < T_sub; t += dt_) {
      const double tau = t / T_sub;
      emit(D_sub / T_sub * 30.0 * tau * tau * (1 - tau) * (1 - tau) * dir_W, Vector3d::Zero());
      elapsed += dt_;
    }
    return D_sub >= D;
  }

  /// Shared control: the assistance moves the arm toward the goal it believes in, which with
  /// probability assist_error is off by 5 to 15 cm horizontally; the operator's hand rests
  /// but for corrections (Poisson, correction_rate), each a burst toward the true target that
  /// halves the assistance's error (it reads the operator's input as evidence).
  void assisted(const Phase& ph) {
    Vector3d error_W = Vector3d::Zero();
    if (rng_.chance(op_.assist_error)) {
      const double a = rng_.uniform(0, 2 * std::numbers::pi);
      error_W = rng_.uniform(0.05, 0.15) * Vector3d(std::cos(a), std::sin(a), 0);
    }
    assist_speed_ = op_.max_speed * ph.speed_scale;
    double elapsed = 0;
    while (!(ph.time_limit > 0 && elapsed >= ph.time_limit) && elapsed < kPhaseLimit &&
           (ph.target_W - p_WE_).norm() > ph.tolerance) {
      if (rng_.chance(op_.correction_rate * dt_)) {
        error_W *= 0.5;
        assist_goal_W_ = ph.target_W + error_W;
        burst(ph, burst_duration(), elapsed);
      } else {
        assist_goal_W_ = ph.target_W + error_W;
        emit(Vector3d::Zero(), Vector3d::Zero(), false);
        elapsed += dt_;
      }
    }
    assist_goal_W_.reset();  // holds and tilts are the operator's alone
  }

  /// A tilt in bursts with rests between them; with `saturate` at the stick's full angular
  /// speed about the quantised axis, for as long as the angle needs.
  void tilt_bursts(const Phase& ph) {
    Vector3d w_W = ph.axis_W * ph.angular_speed;
    if (op_.saturate) w_W = op_.full_scale_angular * stick(ph.axis_W);
    double left = ph.angle / w_W.norm();  // s
    while (left > 0) {
      const double T = op_.rest_fraction > 0 ? std::min(left, burst_duration()) : left;
      for (double t = 0; t < T; t += dt_) emit(Vector3d::Zero(), w_W);
      left -= T;
      if (left > 0 && op_.rest_fraction > 0) rest();
    }
  }

  /// Log-normal around burst_median (log std 0.5), cut to a factor of 4 either side (s).
  double burst_duration() {
    const double m = op_.burst_median;
    return std::clamp(m * std::exp(0.5 * rng_.normal()), m / 4, 4 * m);
  }

  /// The hand off the device after a burst, for long enough that the fraction of zero-command
  /// samples since the first input comes back to rest_fraction, times a uniform factor in
  /// [0.5, 1.5]: rests vary, and the next one makes up for this one, so that the fraction
  /// holds on average and does not drift. Returns its duration (s).
  double rest() {
    const double f = op_.rest_fraction;
    const double deficit =
        f / (1 - f) * static_cast<double>(inputs_) - static_cast<double>(rests_);  // samples
    const double n = std::round(std::max(0.0, deficit) * rng_.uniform(0.5, 1.5));
    for (double k = 0; k < n; ++k) emit(Vector3d::Zero(), Vector3d::Zero(), false);
    return n * dt_;
  }

  /// A pause between bursts, uniform in [0.2, pause_max] s like move()'s. Returns it (s).
  double pause() {
    const double seconds = rng_.uniform(0.2, std::max(0.2, op_.pause_max));
    for (double t = 0; t < seconds; t += dt_) emit(Vector3d::Zero(), Vector3d::Zero(), false);
    return seconds;
  }

  /// The stick pushed toward `u`: each axis at its stop (+-1) when its share of `u` is at
  /// least kStickShare of the largest, else centred: the 8 directions of a 2-axis stick.
  static Vector3d stick(const Vector3d& u) {
    const double m = u.cwiseAbs().maxCoeff();
    Vector3d s = Vector3d::Zero();
    if (!(m > 0)) return s;
    for (int i = 0; i < 3; ++i)
      if (std::abs(u[i]) >= kStickShare * m) s[i] = u[i] > 0 ? 1.0 : -1.0;
    return s;
  }

  /// A joystick's reading: centred (0) within the dead zone, else at its stop on the axes
  /// stick() picks. No cross-talk: a stick held at its stop or let go reads exactly that.
  Vector3d joystick(const Vector3d& v, double full_scale) const {
    if (v.norm() <= op_.dead_zone * full_scale || v.norm() <= 0) return Vector3d::Zero();
    return full_scale * stick(v);
  }

  /// The arm's own velocity under shared control: toward the assistance's goal at up to
  /// assist_speed_, slowing within kAssistTimeConstant of it (m/s).
  Vector3d assist_velocity() const {
    if (!assist_goal_W_) return Vector3d::Zero();
    const Vector3d d_W = *assist_goal_W_ - p_WE_;
    const double dist = d_W.norm();
    if (dist <= 1e-9) return Vector3d::Zero();
    return std::min(assist_speed_, dist / kAssistTimeConstant) / dist * d_W;
  }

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

  /// One sample: the command as the device reads it (`hand_on` false: the hand is off the
  /// device, exactly 0), and the arm moved by it (and by the assistance under shared control).
  void emit(const Vector3d& v_intended_W, const Vector3d& w_intended_W, bool hand_on = true) {
    if (k_ >= max_samples_) throw SampleBudgetSpent{};
    trace::TraceRecord r;
    r.t = now();
    r.has_sample = true;
    r.dt = dt_;
    // What the arm reports: 10 um resolution. The command is kept to 1 um/s, below any
    // device's resolution, so that traces stay short (shortest round-trip decimals).
    for (int i = 0; i < 3; ++i) r.position_W[i] = std::round(p_WE_[i] * 1e5) / 1e5;
    Vector3d w_W = Vector3d::Zero();
    if (!hand_on) {
      r.linear_W.setZero();
    } else if (op_.saturate) {
      r.linear_W = joystick(v_intended_W, op_.full_scale);
      w_W = joystick(w_intended_W, op_.full_scale_angular);
    } else {
      for (int i = 0; i < 3; ++i)
        r.linear_W[i] = std::round(device(v_intended_W[i], op_.full_scale) * 1e6) / 1e6;
      for (int i = 0; i < 3; ++i)
        w_W[i] = std::round(device(w_intended_W[i], op_.full_scale_angular) * 1e6) / 1e6;
    }
    if (!w_W.isZero()) r.angular_W = w_W;  // absent reads as 0: smaller traces
    // The rest fraction counts exact zeros from the first input on.
    if (r.linear_W != Vector3d::Zero() || r.angular_W) {
      ++inputs_;
    } else if (inputs_ > 0) {
      ++rests_;
    }
    if (pending_label_) {
      r.label_change = label_ ? trace::LabelChange::kAction : trace::LabelChange::kNull;
      if (label_) r.label = *label_;
      pending_label_ = false;
    }
    out_.push_back(std::move(r));
    if (op_.autonomy > 0) {  // shared control blends the command with the assistance's velocity
      p_WE_ += ((1 - op_.autonomy) * out_.back().linear_W + op_.autonomy * assist_velocity()) * dt_;
    } else {
      p_WE_ += out_.back().linear_W * dt_;  // the arm follows the command: p += v dt (m)
    }
    ++k_;
  }

  const OperatorModel& op_;
  Rng& rng_;
  Vector3d p_WE_;
  std::vector<trace::TraceRecord>& out_;
  double dt_;
  std::uint64_t max_samples_;
  std::uint64_t k_ = 0;
  bool pending_label_ = false;
  std::optional<std::string> label_;
  std::uint64_t inputs_ = 0;               ///< samples with a non-zero command
  std::uint64_t rests_ = 0;                ///< samples with a zero command after the first input
  std::optional<Vector3d> assist_goal_W_;  ///< shared control: where the assistance heads
  double assist_speed_ = 0;                ///< its top speed (m/s)
};

/// `v` moved by `d_W` (m); a frame keeps its orientation.
AttributeValue translated(const AttributeValue& v, const Vector3d& d_W) {
  return std::visit(
      [&](const auto& x) -> AttributeValue {
        using T = std::decay_t<decltype(x)>;
        T y = x;
        if constexpr (std::is_same_v<T, descriptor::PointAttr>)
          y.p_W += d_W;
        else if constexpr (std::is_same_v<T, descriptor::LineAttr>)
          y.a_W += d_W, y.b_W += d_W;
        else if constexpr (std::is_same_v<T, descriptor::PlaneAttr>)
          y.a_W += d_W, y.b_W += d_W, y.c_W += d_W;
        else
          y.o_W += d_W;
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

diag::Diagnostic unsupported(std::string message) {
  return diag::failure(diag::DiagId::UnsupportedConstruct, std::move(message));
}

diag::Diagnostic bad_option(std::string message) {
  return diag::failure(diag::DiagId::BadOptionValue, std::move(message));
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
      : task_(task),
        model_(model),
        world_(world),
        spec_(spec),
        sim_(sim),
        rng_(spec.seed),
        attributes_(task.attributes),
        hand_(spec.op, rng_, world.manipulator ? world.manipulator->p_WE : Vector3d(0.3, 0, 0.4),
              sim.records, spec.max_samples) {
    if (world.manipulator) manipulator_ = task.find_object(world.manipulator->name);
  }

  diag::Status run() {
    ground::Grounder grounder(task_);
    hand_.set_label(std::nullopt);
    hand_.run(hold(rng_.uniform(0.2, 0.5)));  // the operator gets ready
    for (std::size_t i = 0; i < spec_.actions.size(); ++i) {
      const SimulatedAction& a = spec_.actions[i];
      const std::string text = action_text(task_, a.action);
      if (!grounder.is_applicable(a.action))
        return diag::failure(
            diag::DiagId::BadOptionValue,
            fmt::format("action {} '{}' is not applicable {}", i + 1, text,
                        i ? "after the actions before it" : "in the initial state"));
      hand_.set_label(text);
      diag::Status played;
      try {
        played = play(a);
      } catch (const SampleBudgetSpent&) {
        played = diag::failure(
            diag::DiagId::BadOptionValue,
            fmt::format("its motion did not end within {} samples ({:g} s of the trace); the "
                        "operator model's options never let it finish (a --max-samples budget "
                        "guards against that)",
                        spec_.max_samples, static_cast<double>(spec_.max_samples) / spec_.op.rate));
      }
      if (!played) {
        diag::Diagnostic d = std::move(played).error();
        d.message = fmt::format("action {} '{}': {}", i + 1, text, d.message);
        return d;
      }
      const ground::StateChange change = grounder.apply(a.action);
      trace::TraceRecord c;
      const double t_end = hand_.last_t();
      c.t = t_end;
      const auto event =
          spec_.op.events && manipulator_ ? binding_event(change, *manipulator_) : std::nullopt;
      // With events the trace holds what a gripper tells and nothing more: an action no event
      // can end (a wipe, a pour) is not committed at all. A commit line after a grasp that the
      // recognizer resolved differently could name an action that is not applicable then.
      if (event)
        c.event = *event;
      else
        c.commit = text;
      if (event || !spec_.op.events) sim_.records.push_back(std::move(c));
      if (moved_) {
        moved_->t = t_end;  // the hand may have stayed still after letting go (events)
        sim_.records.push_back(std::move(*moved_));
        moved_.reset();
      }
      if (i + 1 < spec_.actions.size()) {
        hand_.set_label(std::nullopt);
        hand_.run(hold(rng_.uniform(0.1, 0.3)));  // between actions: nothing intended
      }
    }
    return {};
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

  /// Plays one action; MD0800 when its :motion gives the operator nothing to steer toward.
  diag::Status play(const SimulatedAction& sa) {
    const ground::GroundAction& a = sa.action;
    const auto* dir = find_call(a.schema, descriptor::DescriptorId::kDirectionOf);
    const auto* rot = find_call(a.schema, descriptor::DescriptorId::kRotateAround);
    if (!dir && !rot)
      return unsupported("its :motion has no direction-of or rotate-around target to steer toward");
    if (dir) {
      const ground::ObjectId o = a.args[dir->parameter];
      const AttributeValue* target = attribute(o, dir->attribute);
      if (!target)
        return unsupported(fmt::format("{} has no attribute {}", task_.object_names[o],
                                       task_.attribute_names[dir->attribute]));
      const auto* par = find_call(a.schema, descriptor::DescriptorId::kParallelTo);
      if (const auto* plane = std::get_if<descriptor::PlaneAttr>(target)) {
        if (par)
          wipe(*plane);
        else
          place(*plane);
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
      if (!axis) return unsupported("its rotate-around target has no axis");
      circles(*axis);
    }
    // People stop before they close or open the gripper; the event comes after the stop.
    if (spec_.op.events) hand_.run(still(std::max(rng_.uniform(0.1, 0.25), 2.5 / spec_.op.rate)));
    return {};
  }

  void grasp(ground::ObjectId o, ground::AttributeId attr, const descriptor::LineAttr& line,
             ApproachStyle style) {
    maybe_hesitate(o, attr, line);
    const Vector3d u = descriptor::line_direction_W(line).normalized();
    const bool standing = std::abs(u.z()) > std::cos(std::numbers::pi / 4);
    if (style == ApproachStyle::kAuto)
      style = standing ? ApproachStyle::kSide : ApproachStyle::kAbove;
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
  /// same attribute), then notice and switch; with hesitate_switches, back and forth between
  /// the closest such object and the target before they commit.
  void maybe_hesitate(ground::ObjectId o, ground::AttributeId attr,
                      const descriptor::LineAttr& line) {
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
    if (spec_.op.hesitate_switches > 0) {
      switch_between(line, attr, pool);
      return;
    }
    const ground::ObjectId d =
        pool[static_cast<std::size_t>(rng_.uniform() * static_cast<double>(pool.size()))];
    const AttributeValue* v = attribute(d, attr);
    Phase ph = move_to(descriptor::closest_W(*v, hand_.position()) + kPreGraspOffset * kUp_W);
    ph.time_limit = rng_.uniform(0.4, 1.0);
    hand_.run(ph);
    hand_.run(hold(rng_.uniform(0.1, 0.3)));  // noticing
  }

  /// Toward the similar object closest to the target, back toward the target,
  /// hesitate_switches times, and a last time toward that object; each leg a short reach
  /// aimed above the object (as a grasp from above would be), a short stop between legs.
  void switch_between(const descriptor::LineAttr& line, ground::AttributeId attr,
                      const std::vector<ground::ObjectId>& pool) {
    const Vector3d g_W = descriptor::closest_on_segment_W(line.a_W, line.b_W, hand_.position());
    ground::ObjectId d = pool.front();
    double best = std::numeric_limits<double>::infinity();
    for (ground::ObjectId x : pool) {  // ties: the first in object order
      const double dist = (descriptor::closest_W(*attribute(x, attr), g_W) - g_W).norm();
      if (dist < best) best = dist, d = x;
    }
    // A leg ends when the operator thinks again, after 0.6 to 1.2 s: it is a reach sized to
    // end by then (a bell toward the object itself would barely leave the dead zone so soon).
    auto leg = [&](const Vector3d& p_W) {
      const Vector3d d_W = p_W + kPreGraspOffset * kUp_W - hand_.position();
      const double T = rng_.uniform(0.6, 1.2);
      const double reach = std::min(d_W.norm(), spec_.op.max_speed * T / 1.875);  // min-jerk
      if (reach > 1e-3) {
        Phase ph = move_to(hand_.position() + reach / d_W.norm() * d_W, 0.3 * reach);
        ph.time_limit = 1.5 * T;
        hand_.run(ph);
      }
      hand_.run(hold(rng_.uniform(0.1, 0.3)));  // noticing
    };
    for (int k = 0; k < spec_.op.hesitate_switches; ++k) {
      leg(descriptor::closest_W(*attribute(d, attr), hand_.position()));
      leg(descriptor::closest_on_segment_W(line.a_W, line.b_W, hand_.position()));
    }
    leg(descriptor::closest_W(*attribute(d, attr), hand_.position()));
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
  std::optional<ground::ObjectId> manipulator_;  ///< the world's manipulator, for events
};

}  // namespace

diag::Status validate(const OperatorModel& op) {
  const bool valid = std::isfinite(op.rate) && op.rate > 0 && op.max_speed > 0 &&
                     op.reaim_min > 0 && op.reaim_max >= op.reaim_min && op.full_scale > 0 &&
                     op.full_scale_angular > 0 && op.levels > 0 && op.dead_zone >= 0 &&
                     op.dead_zone < 1 && op.noise >= 0;
  if (!valid) return bad_option("the operator model's parameters are out of range");
  auto in = [](double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; };
  if (!in(op.rest_fraction, 0, 0.99)) return bad_option("rest_fraction must be in [0, 0.99]");
  if (!in(op.burst_median, 1e-3, 60)) return bad_option("burst_median must be in [0.001, 60] s");
  if (op.hesitate_switches < 0 || op.hesitate_switches > 20)
    return bad_option("hesitate_switches must be in [0, 20]");
  if (!in(op.autonomy, 0, 1)) return bad_option("autonomy must be in [0, 1]");
  if (!in(op.assist_error, 0, 1)) return bad_option("assist_error must be in [0, 1]");
  if (!in(op.correction_rate, 1e-3, 100))
    return bad_option("correction_rate must be in [0.001, 100] per second");
  return {};
}

std::optional<trace::EventKind> binding_event(const ground::StateChange& change,
                                              ground::ObjectId manipulator) {
  auto binds = [&](const std::vector<ground::GroundAtom>& atoms) {
    return std::any_of(atoms.begin(), atoms.end(), [&](const ground::GroundAtom& a) {
      const bool hand = std::find(a.args.begin(), a.args.end(), manipulator) != a.args.end();
      return hand && std::any_of(a.args.begin(), a.args.end(),
                                 [&](ground::ObjectId o) { return o != manipulator; });
    });
  };
  const bool grasp = binds(change.added), release = binds(change.deleted);
  if (grasp == release) return std::nullopt;  // neither, or a hand-over: a plain commit
  return grasp ? trace::EventKind::kGrasp : trace::EventKind::kRelease;
}

diag::Expected<Simulation> simulate(const ground::Task& task, const recognize::MotionModel& model,
                                    const world::World& world, const SimulationSpec& spec) {
  if (auto valid = validate(spec.op); !valid) return std::move(valid).error();
  if (spec.actions.empty()) return bad_option("no actions to simulate");
  Simulation sim;
  sim.header.period = 1.0 / spec.op.rate;
  if (!spec.world_name.empty()) sim.header.world = spec.world_name;
  try {
    if (auto played = Planner(task, model, world, spec, sim).run(); !played)
      return std::move(played).error();
  } catch (const SampleBudgetSpent&) {  // spent before the first action (its approach)
    return bad_option(
        fmt::format("the trace would pass {} samples before its first action", spec.max_samples));
  }
  return sim;
}

}  // namespace mdesc::eval
