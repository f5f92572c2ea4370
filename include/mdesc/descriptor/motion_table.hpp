#pragma once
// The compiled form of the grounded actions' :motion sections, for scoring every feasible
// action every sample (man/mdesc-descriptors.7, FROM DESCRIPTORS TO AN ACTION'S COST).
//
//   GeometryStore   attribute values by (object, attribute), each with its precomputed kernel
//                   values; a trace "objects" line updates one entry and re-prepares only it.
//   GroundedCall    one call of one grounded action: descriptor, weight, geometry entry, number.
//   MotionTable     the actions' calls, with identical calls shared, and cost_actions(), which
//                   costs a feasible set for one sample into a caller's array, allocating nothing.
//   CostPlan        a feasible set compiled once (MotionTable::plan) and costed sample after
//                   sample: its distinct calls grouped by kernel over columns of geometry.
//
// Example:
// ```
// GeometryStore geo;
// GeometryId axis = geo.add("sponge1", "axis", LineAttr{{.5, .2, 0}, {.5, .2, .04}});
// MotionTable table;
// GroundedCall calls[] = {{DescriptorId::kDirectionOf, 1.0, axis},
//                         {DescriptorId::kPerpendicularTo, 1.0, axis}};
// ActionIndex pick = table.add_action(calls);
// CostScratch scratch;
// std::vector<ActionCost> out(1);
// table.cost_actions(geo, sample, CostOptions{}, std::span(&pick, 1), out, scratch);
// ```

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mdesc/descriptor/cost.hpp"
#include "mdesc/descriptor/geometry.hpp"
#include "mdesc/diag/expected.hpp"

namespace mdesc::descriptor {

/// Index of an (object, attribute) entry of a GeometryStore; stable for the store's life.
using GeometryId = std::uint32_t;
/// Index of an action in a MotionTable (the order of add_action calls).
using ActionIndex = std::uint32_t;

class GeometryStore {
 public:
  /// Adds (or, if the pair exists, replaces) the value of object.attribute; returns its id.
  /// The value must be validated (parse_attribute_json) first.
  GeometryId add(std::string_view object, std::string_view attribute, const AttributeValue& v);
  std::optional<GeometryId> find(std::string_view object, std::string_view attribute) const;
  /// Whether any attribute of `object` is in the store.
  bool has_object(std::string_view object) const;

  /// Replaces one entry's value from now on and re-prepares only it. The kind must stay the
  /// same (compiled calls were checked against it): returns false, store unchanged, otherwise.
  bool update(GeometryId id, const AttributeValue& v);

  /// Sets the reachability model and recomputes every entry's gate.
  void set_reachability(const ReachabilityModel& m);
  const ReachabilityModel& reachability() const { return reach_; }

  std::size_t size() const { return entries_.size(); }
  const AttributeValue& value(GeometryId id) const { return entries_[id].value; }
  const PreparedGeometry& prepared(GeometryId id) const { return prepared_[id]; }
  /// All prepared entries, indexed by GeometryId (for batch loops).
  const PreparedGeometry* prepared_data() const { return prepared_.data(); }
  AttributeKind kind(GeometryId id) const { return prepared_[id].kind; }
  /// reachable X for this entry, under the current model (false for lines and planes).
  bool gate_open(GeometryId id) const { return gate_open_[id] != 0; }
  const std::string& object_name(GeometryId id) const { return entries_[id].object; }
  const std::string& attribute_name(GeometryId id) const { return entries_[id].attribute; }
  /// Incremented by every add/update/set_reachability: lets callers notice changes.
  std::uint64_t version() const { return version_; }

 private:
  struct Entry {
    std::string object, attribute;
    AttributeValue value;
  };
  static std::string key(std::string_view object, std::string_view attribute);
  void refresh(GeometryId id);

  // What the cost loop reads is kept apart from names and source values, densely packed.
  std::vector<Entry> entries_;
  std::vector<PreparedGeometry> prepared_;
  std::vector<std::uint8_t> gate_open_;
  std::unordered_map<std::string, GeometryId> index_;
  std::unordered_set<std::string> objects_;
  ReachabilityModel reach_;
  std::uint64_t version_ = 0;
};

/// One descriptor call of one grounded action: `(* weight (id ?obj attr [number]))`.
struct GroundedCall {
  DescriptorId id = DescriptorId::kDirectionOf;
  double weight = 1.0;      ///< w_k >= 0 (man/mdesc-descriptors.7; default 1)
  GeometryId geometry = 0;  ///< the attribute value in the GeometryStore
  double number = 0.0;      ///< angle-between's degrees; 0 for the others
};

/// Success if a grounded call can be compiled, else why not: a geometry id out of range
/// (MD0615), a kind the descriptor does not accept (MD0306), a negative or non-finite weight
/// (MD0310) or a non-finite number (MD0309).
diag::Status check_call(const GeometryStore& geo, const GroundedCall& call);

/// Recognizer-level options of the combined cost.
struct CostOptions {
  MotionThresholds thresholds;
  /// Proximity term C += lambda * d / (d + d0), d = distance (m) from p to the action's first
  /// direction-of target; lambda = 0 turns it off.
  double lambda = 0.0;
  double d0 = 0.1;  ///< m
};

/// How an action fared in one sample.
enum class Evidence : std::uint8_t {
  kCost,      ///< `cost` is C_t(a) = sum w_k c_k / sum w_k over the defined calls (+ proximity)
  kNone,      ///< no call was defined in this sample (or no :motion): no motion evidence
  kExcluded,  ///< a reachable gate is closed: cost 1 and the action is out
};

struct ActionCost {
  double cost = 0.0;  ///< in [0, 1 + lambda]; 1 when excluded, 0 when no evidence
  Evidence evidence = Evidence::kNone;
};

class MotionTable;

/// A list of actions compiled for costing sample after sample: their distinct calls, grouped by
/// the kernel that costs them, with the geometry each group reads laid out column by column
/// (see cost()). Built by MotionTable::plan; self-contained afterwards (it copies what it needs
/// of the table), so a plan stays valid when the table grows or moves.
///
/// Example (the recognizer's loop: plan once per feasible set, cost every sample):
/// ```
/// CostPlan plan;
/// table.plan(feasible, plan);
/// for (const PreparedSample& s : samples) plan.cost(geo, s, CostOptions{}, out);
/// ```
class CostPlan {
 public:
  CostPlan() = default;

  std::size_t action_count() const { return actions_.size(); }
  /// Number of distinct calls among the planned actions (each is costed once per sample).
  std::size_t distinct_calls() const { return distinct_.size(); }

  /// Costs the planned actions for one sample into out[k] (out.size() >= action_count()), the
  /// same numbers, bit for bit, as costing each call with call_cost and combining them as
  /// man/mdesc-descriptors.7 says. Reads the current geometry of `geo`: when the store has changed
  /// since the last call (object updates) the columns are gathered again first; that, and the
  /// first call, are the only times it may allocate.
  void cost(const GeometryStore& geo, const PreparedSample& sample, const CostOptions& opt,
            std::span<ActionCost> out);

  /// After cost(): closest(X, p) (m) of action n's first direction-of target X under the
  /// sample's p, the same bits as MotionTable::goal_W; nullopt when the action has no
  /// direction-of call.
  std::optional<Eigen::Vector3d> goal_W(std::size_t n) const {
    const std::int32_t c = actions_[n].direction_call;
    if (c < 0) return std::nullopt;
    const std::uint32_t p = position_of_call_[static_cast<std::size_t>(c)];
    return Eigen::Vector3d(target_[0][p], target_[1][p], target_[2][p]);
  }
  /// The kernels of the batch loop; every distinct call is costed by exactly one. Public for
  /// tests that check each kernel is reached.
  enum class Kernel : std::uint8_t {
    kAngleUnsigned,    ///< parallel-to line/frame, perpendicular-to plane: uang(i, u)
    kAngleFromNormal,  ///< perpendicular-to line/frame, parallel-to plane: |pi/2 - ang(i, u)|
    kAngleToLine,      ///< angle-between line/frame
    kAngleToPlane,     ///< angle-between plane
    kTowardAnchor,     ///< direction-of point/frame
    kAwayFromAnchor,   ///< opposite-to point/frame
    kTowardLine,       ///< direction-of line
    kAwayFromLine,     ///< opposite-to line
    kOneByOne,         ///< the rest (planes as targets, rotate-around, tilt, gates): per call
  };
  static constexpr std::size_t kKernelCount = 9;
  /// How many distinct calls each kernel costs under the geometry of the last cost() call.
  std::array<std::size_t, kKernelCount> kernel_sizes() const;

 private:
  friend class MotionTable;
  struct Distinct {  // one distinct (descriptor, geometry, number)
    DescriptorId id;
    GeometryId geometry;
    double number;
  };
  struct Call {
    std::uint32_t distinct;  // index in distinct_
    bool gate;
    double weight;
  };
  struct Action {
    std::uint32_t begin = 0, count = 0;  // range in calls_ / position_of_call_
    std::int32_t direction_call = -1;    // the first direction-of call, index in calls_
  };
  void lay_out(const GeometryStore& geo);

  // What MotionTable::plan fills.
  std::vector<Distinct> distinct_;
  std::vector<Call> calls_;
  std::vector<Action> actions_;
  // Built from those by lay_out() for one state of one store: position p of every distinct
  // call in kernel order, the kernels' ranges of positions, the columns they read at p.
  const GeometryStore* laid_out_for_ = nullptr;
  std::uint64_t laid_out_version_ = 0;
  std::vector<std::uint32_t> order_;                 // distinct index at position p
  std::vector<std::uint32_t> position_of_distinct_;  // its inverse
  std::vector<std::uint32_t> position_of_call_;      // parallel to calls_
  std::array<std::uint32_t, kKernelCount + 1> kernel_begin_{};
  static constexpr std::size_t kColumns = 7;
  std::array<std::vector<double>, kColumns> column_;
  // Per-sample results by position.
  std::vector<double> value_, distance_;
  std::array<std::vector<double>, 3> target_;  // closest(X, p) of the direction forms (m)
  std::vector<std::uint8_t> defined_;
  // plan()'s working memory: the position of a table slot in distinct_, valid when stamped.
  std::vector<std::uint32_t> slot_stamp_, distinct_of_slot_;
  std::uint32_t generation_ = 0;
};

/// Working memory of cost_actions(span): the plan of the last list. Reuse one per thread;
/// it allocates only while the table or the list grows past what it has seen.
class CostScratch {
 public:
  CostScratch() = default;

 private:
  friend class MotionTable;
  CostPlan plan_;
};

class MotionTable {
 public:
  /// Adds one grounded action's calls (in :motion order; gates included) and returns its
  /// index. Calls must pass check_call against the store used later (std::invalid_argument
  /// otherwise: a broken invariant, the caller validates first).
  ActionIndex add_action(std::span<const GroundedCall> calls, const GeometryStore& geo);

  std::size_t action_count() const { return actions_.size(); }
  /// Number of distinct calls (identical calls of different actions are costed once).
  std::size_t distinct_calls() const { return slots_.size(); }
  std::span<const GroundedCall> calls(ActionIndex a) const;
  /// The geometry of the action's first direction-of call: the proximity target and
  /// maxent's goal (its closest point to p). nullopt when the action has none.
  std::optional<GeometryId> first_direction_target(ActionIndex a) const;
  /// maxent's goal g_W (m): closest(X, p) of the first direction-of target X under the
  /// store's current geometry; nullopt when the action has no direction-of call.
  std::optional<Eigen::Vector3d> goal_W(const GeometryStore& geo, ActionIndex a,
                                        const Eigen::Vector3d& p_WE) const;

  /// Compiles `actions` (indices of this table, repeats allowed) into `plan`, reusing its
  /// memory; plan.cost(...) then costs them in this order.
  void plan(std::span<const ActionIndex> actions, CostPlan& plan) const;

  /// Costs the actions `actions` for one sample into out[k] (out.size() >= actions.size()).
  /// Reads the current geometry of `geo`, so object updates apply at once. Plans the list
  /// every call: a caller that costs the same list many times keeps a CostPlan instead.
  void cost_actions(const GeometryStore& geo, const PreparedSample& sample, const CostOptions& opt,
                    std::span<const ActionIndex> actions, std::span<ActionCost> out,
                    CostScratch& scratch) const;

  /// Convenience: prepares the sample with opt.thresholds, then as above.
  void cost_actions(const GeometryStore& geo, const MotionSample& sample, const CostOptions& opt,
                    std::span<const ActionIndex> actions, std::span<ActionCost> out,
                    CostScratch& scratch) const;

 private:
  struct Slot {  // a distinct (descriptor, geometry, number)
    DescriptorId id;
    GeometryId geometry;
    double number;
  };
  struct ActionCalls {
    std::uint32_t begin = 0, count = 0;  // range in calls_ / compiled_
    std::int32_t direction_call = -1;    // first direction-of call's index in calls_
  };
  std::uint32_t intern(const GroundedCall& c);

  std::vector<Slot> slots_;
  std::unordered_map<std::string, std::uint32_t> slot_index_;
  struct CompiledCall {
    std::uint32_t slot;
    bool gate;
    double weight;
  };
  std::vector<GroundedCall> calls_;     // as given, for calls()
  std::vector<CompiledCall> compiled_;  // parallel to calls_, what the hot loop reads
  std::vector<ActionCalls> actions_;
};

}  // namespace mdesc::descriptor
