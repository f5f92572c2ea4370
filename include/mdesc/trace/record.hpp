#pragma once
// One line of a trace (docs/formats.md, "Traces"): what the readers produce and the writer writes.
// All vectors are in the world frame W of the trace's world file; metres, seconds, radians.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/descriptor/geometry.hpp"

namespace mdesc::trace {

/// The optional first line `{"mdesc_trace": 1, "world": "kitchen.world.json", "period": 0.01}`.
struct TraceHeader {
  int version = 1;
  std::optional<std::string> world;  ///< the world file the trace was recorded in
  std::optional<double> period;      ///< nominal sample period (s), > 0
};

/// An operator event (docs/formats.md): commits the current intention.
enum class EventKind : std::uint8_t { kGrasp, kRelease };
std::string_view event_name(EventKind e);  ///< "grasp", "release"

/// `"label"`: ground truth for eval, holding until the next label.
enum class LabelChange : std::uint8_t {
  kNone,    ///< this line does not change the label
  kAction,  ///< from now on the intended action is `TraceRecord::label`
  kNull,    ///< `"label": null`: from now on no action is intended
};

/// One `"objects"` entry: object.attribute has a new value from this record's time on.
struct ObjectUpdate {
  std::string object;
  std::string attribute;
  descriptor::AttributeValue value;
};

/// One line of a trace. A line may combine parts (a CSV row with a sample and an event);
/// consumers apply them in this order: objects, label, sample, event, commit.
struct TraceRecord {
  std::size_t line = 0;  ///< 1-based line number in the input
  double t = 0.0;        ///< s; never less than the previous record's

  bool has_sample = false;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();  ///< end effector p_WE (m)
  Eigen::Vector3d linear_W = Eigen::Vector3d::Zero();    ///< commanded v (m/s)
  std::optional<Eigen::Vector3d> angular_W;              ///< commanded w (rad/s)
  std::optional<Eigen::Quaterniond> orientation_W;       ///< end effector R_WE (unit)
  /// For a sample: t minus the previous sample's t (s); the header's period (or 0) for the
  /// first sample.
  double dt = 0.0;
  /// For a sample: more than max_gap seconds since the previous sample. Not an error: the gap
  /// is reported and carries no evidence; the belief is kept.
  bool gap = false;

  LabelChange label_change = LabelChange::kNone;
  std::string label;  ///< the action, when label_change == kAction

  std::optional<EventKind> event;
  std::optional<std::string> commit;  ///< a grounded action, e.g. "pick sponge1 table1 jaco"
  std::vector<ObjectUpdate> objects;  ///< empty unless the line has "objects"

  /// Clears every part but keeps allocated capacity (the readers reuse one record).
  void clear();
};

}  // namespace mdesc::trace
