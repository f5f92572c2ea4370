#pragma once
// The recognition engine: what `score`, `explain`, `eval`, `simulate` and `live` run. It keeps
// the symbolic state (a ground::Grounder), the feasible set, the attribute geometry and one
// recognizer; each sample costs every feasible action's motion (descriptor::MotionTable) and
// folds the costs into the belief. Commits apply an action's effects, re-query the feasible
// set incrementally and restart the belief (docs/recognition.md).
//
// Example:
// ```
// auto model = recognize::MotionModel::build(task);      // once per (domain, world)
// recognize::Engine engine(task, model, {});
// engine.step({.t = 0.01, .p_WE = p, .v_WE = v});
// if (auto i = engine.intention()) std::cout << engine.name(*i) << '\n';
// engine.commit(*engine.parse_action("pick sponge1 table1 jaco"));
// ```

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mdesc/descriptor/motion_table.hpp"
#include "mdesc/diag/expected.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/recognizer.hpp"
#include "mdesc/syntax/ast.hpp"
#include "mdesc/trace/record.hpp"

namespace mdesc::recognize {

/// One descriptor call of an action schema, resolved against the task: the object comes
/// from parameter `parameter`, the value from attribute `attribute` of that object.
struct SchemaCall {
  descriptor::DescriptorId id = descriptor::DescriptorId::kDirectionOf;
  double weight = 1.0;
  std::uint32_t parameter = 0;
  ground::AttributeId attribute = 0;
  double number = 0.0;
  source::SourceRange range;  ///< the call in the domain file
};

/// The :motion of every schema, and the attribute geometry of every object. Built once per
/// (domain, task); shared read-only by every engine (one per trace with `-j`).
class MotionModel {
 public:
  /// From the task alone: its schemas carry their resolved :motion calls (ground::MotionCall),
  /// so the syntax tree is not needed. Calls on a constant are left out; lint reports them.
  static MotionModel build(const ground::Task& task);

  std::span<const SchemaCall> calls(ground::SchemaId s) const { return schemas_[s]; }
  bool has_motion(ground::SchemaId s) const { return !schemas_[s].empty(); }
  /// The geometry every engine starts from: each (object, attribute) value of the world.
  const descriptor::GeometryStore& initial_geometry() const { return geometry_; }

 private:
  std::vector<std::vector<SchemaCall>> schemas_;
  descriptor::GeometryStore geometry_;
};

struct EngineOptions {
  RecognizerKind recognizer = kDefaultRecognizer;
  RecognizerParams params;
  descriptor::MotionThresholds thresholds;
  /// A time step longer than this (s) is a gap: it is reported and carries no evidence (the
  /// sample after it stands for one usual period); the belief is kept. The trace readers flag
  /// it too.
  double max_gap = 0.5;
};

/// One sample in the world frame W.
struct Sample {
  double t = 0;                                    ///< s
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();  ///< end-effector position (m)
  Eigen::Vector3d v_WE = Eigen::Vector3d::Zero();  ///< commanded linear velocity (m/s)
  Eigen::Vector3d w_WE = Eigen::Vector3d::Zero();  ///< commanded angular velocity (rad/s)
  /// s since the previous sample; nullopt: computed from t (the first sample uses 0.01).
  std::optional<double> dt;
  bool gap = false;  ///< a gap precedes this sample (also detected from t and max_gap)
};

/// How one feasible action fared in the latest sample.
struct ActionScore {
  std::optional<double> cost;  ///< C_t(a); nullopt: no motion evidence in this sample
  double p = 0;                ///< belief after the sample
};

/// What a commit did.
struct CommitResult {
  ground::GroundAction action;
  ground::StateChange change;
  std::size_t feasible_after = 0;
};

class Engine {
 public:
  /// `task` and `model` must outlive the engine. The state starts at the task's init.
  Engine(const ground::Task& task, const MotionModel& model, EngineOptions options);
  ~Engine();
  Engine(Engine&&) noexcept;

  /// Folds one sample into the belief and returns the scores of the feasible actions, in
  /// feasible() order. Allocates nothing in the steady state.
  std::span<const ActionScore> step(const Sample& s);

  /// The feasible grounded actions, sorted by action name then arguments.
  const ground::GroundActionList& feasible() const { return feasible_; }
  std::span<const ActionScore> scores() const { return scores_; }
  /// The recognized intention (index into feasible()), or nullopt for "uncertain": no
  /// evidence since the belief restarted, a tie at the top, or below the threshold.
  std::optional<std::size_t> intention() const;
  /// True when the belief rests on evidence: at least one sample since the last restart
  /// carried motion evidence (or a single action is feasible: recognized symbolically).
  bool evidence_backed() const { return feasible_.size() == 1 || evidence_samples_ > 0; }
  /// True when the latest step() carried motion evidence (some action had a defined cost).
  bool sample_had_evidence() const { return sample_had_evidence_; }
  /// True when the top action strictly leads every other (no tie at the top).
  bool top_is_strict() const;
  /// The most probable feasible action, whatever its probability.
  std::optional<std::size_t> top() const;
  /// "pick sponge1 table1 jaco".
  std::string name(std::size_t feasible_index) const;
  std::string name(ground::ActionRef a) const;

  /// Parses "pick sponge1 table1 jaco" / "(pick ...)", or says why not (ground::parse_action).
  diag::Expected<ground::GroundAction> parse_action(std::string_view text) const;
  /// Index of `a` in feasible(), if it is feasible now.
  std::optional<std::size_t> feasible_index(ground::ActionRef a) const;

  /// Applies `a`'s effects, re-queries the feasible set and restarts the belief. The caller
  /// checks applicable() first where a wrong commit is an input error (the trace replay does).
  CommitResult commit(ground::ActionRef a);
  /// Whether `a` is applicable in the current state (types and precondition).
  bool applicable(ground::ActionRef a) const { return grounder_.is_applicable(a); }
  /// A grasp or release: commits what the operator was doing, the last evidence-backed
  /// intention since the belief restarted that such an event can end (a grasp: an action whose
  /// effects bind an object to the manipulator; a release: one that frees it) and that is still
  /// feasible. nullopt (nothing changes) when there is none: the event is unresolved.
  std::optional<CommitResult> commit_event(trace::EventKind event);
  /// The action commit_event(event) would commit now, if any.
  std::optional<ground::GroundAction> event_candidate(trace::EventKind event) const;
  /// The last intention that an evidence-carrying sample produced since the belief restarted.
  const std::optional<ground::GroundAction>& last_intention() const { return last_intention_; }
  /// Whether `event` can end the feasible action `feasible_index` (see commit_event).
  bool event_ends(std::size_t feasible_index, trace::EventKind event) const;
  /// True when the latest step() followed a gap (more than max_gap since the previous sample).
  bool after_gap() const { return after_gap_; }
  /// Seconds since the previous sample at the latest step().
  double last_dt() const { return last_dt_; }

  /// Object moved (a trace "objects" line): replaces object.attribute from now on. Geometric
  /// gates are re-evaluated; if that changes the feasible set the belief restarts.
  /// Fails, changing nothing, when the object is unknown (MD0608), it has no such attribute
  /// (MD0613) or the value is of another kind (MD0614).
  diag::Status update_attribute(std::string_view object, std::string_view attribute,
                                const descriptor::AttributeValue& value);

  /// Restarts the belief uniform over the current feasible set (and forgets the intentions
  /// that events could commit).
  void reset_belief();

  const ground::Task& task() const { return *task_; }
  const MotionModel& model() const { return *model_; }
  const ground::Grounder& grounder() const { return grounder_; }
  const descriptor::GeometryStore& geometry() const { return geometry_; }
  const descriptor::MotionTable& motion_table() const { return table_; }
  /// MotionTable index of a feasible action (for explain).
  descriptor::ActionIndex table_index(std::size_t feasible_index) const {
    return table_ids_[feasible_index];
  }
  const EngineOptions& options() const { return options_; }
  const Recognizer& recognizer() const { return *recognizer_; }

 private:
  void refresh_feasible();
  descriptor::ActionIndex table_action(ground::ActionRef a);
  bool gates_open(descriptor::ActionIndex a) const;

  const ground::Task* task_;
  const MotionModel* model_;
  EngineOptions options_;
  ground::Grounder grounder_;
  descriptor::GeometryStore geometry_;
  descriptor::MotionTable table_;
  std::unordered_map<std::string, descriptor::ActionIndex> table_index_;  // key: ids of the action
  ground::GroundActionList feasible_;
  std::vector<descriptor::ActionIndex> table_ids_;  // parallel to feasible_
  std::unique_ptr<Recognizer> recognizer_;
  // Per-sample scratch, sized with the feasible set.
  std::vector<descriptor::ActionCost> costs_;
  std::vector<ActionEvidence> evidence_;
  std::vector<ActionScore> scores_;
  descriptor::CostPlan plan_;  // the feasible set's calls, compiled once per refresh
  std::optional<double> last_t_;
  std::size_t evidence_samples_ = 0;  // evidence-carrying samples since the belief restarted
  bool sample_had_evidence_ = false;
  bool after_gap_ = false;
  double last_dt_ = 0;
  double nominal_dt_ = 0.01;  // the latest regular sample period: what a sample after a gap weighs
  // Per MotionTable index: bit 0 a grasp can end the action, bit 1 a release can.
  std::vector<std::uint8_t> table_ends_;
  std::vector<std::uint8_t> ends_;  // parallel to feasible_
  std::optional<ground::GroundAction> last_intention_;
  std::optional<ground::GroundAction> last_endable_[2];  // per trace::EventKind
};

/// The grounded actions `mdesc ground` lists, sorted: with `reachable`, those the relaxed task
/// can ever apply (ground::Grounder::reachable(); `model` is not used and may be null); else
/// those an engine finds feasible in the task's init (Engine::feasible(): an action whose
/// `reachable` gate is closed is left out, as score, explain and eval leave it out). A
/// `schema` name keeps only its actions; one the domain lacks is an MD0900 BadOptionValue
/// failure (ground::find_schema_or_explain). Grounding one schema may take ground::max_work()
/// steps; past them the result is an MD0803 GroundingLimit failure naming the schema.
diag::Expected<ground::GroundActionList> grounded_actions(const ground::Task& task,
                                                          const MotionModel* model, bool reachable,
                                                          std::string_view schema = {});

}  // namespace mdesc::recognize
