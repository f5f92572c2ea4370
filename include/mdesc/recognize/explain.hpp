#pragma once
// What `mdesc explain` tells: for one grounded action, each precondition with its value in
// the current state, and each descriptor call with the geometry it used and its cost; the whole
// of it as one value (Explanation), and its text and JSON renderings.
//
// Example:
//   auto r = recognize::explain(engine, sm, sample, "pick sponge1 table1 jaco");
//   if (r) std::cout << recognize::render_explanation_text(*r);

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mdesc/descriptor/cost.hpp"
#include "mdesc/diag/expected.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/recognizer.hpp"
#include "mdesc/source/source.hpp"

namespace mdesc::recognize {

/// One conjunct of the precondition (or the whole precondition when it is not a conjunction).
struct ConditionValue {
  std::string text;           ///< grounded, e.g. "(on cup1 table1)", "(not (bound cup1 jaco))"
  bool value = false;         ///< true in the current state
  source::SourceRange range;  ///< where it is written in the domain
};

/// The precondition of `action`, conjunct by conjunct, evaluated in the grounder's state
/// (quantifiers over the task's objects, derived atoms, geometric gates against the world's
/// reachability model). An action without precondition gives an empty list.
std::vector<ConditionValue> explain_precondition(const ground::Task& task,
                                                 const ground::Grounder& grounder,
                                                 ground::ActionRef action);

/// One descriptor call of a grounded action in one sample.
struct CallExplanation {
  descriptor::DescriptorId id{};
  std::string object, attribute;
  descriptor::AttributeKind kind{};
  double weight = 1.0;
  double number = 0.0;              ///< angle-between's degrees
  descriptor::CallEvaluation eval;  ///< cost (or why undefined), angle, reference, target
  bool gate_open = true;            ///< reachable calls
  source::SourceRange range;
};

/// The action's calls evaluated for sample `s` against the engine's current geometry.
std::vector<CallExplanation> explain_motion(const Engine& engine, ground::ActionRef action,
                                            const Sample& s);

/// The combined cost C_t of explained calls (weighted mean of the defined ones, plus the
/// proximity term of the engine's options); nullopt when no call is defined.
std::optional<double> combined_cost(const Engine& engine, const std::vector<CallExplanation>& calls,
                                    const Sample& s);

/// Where a condition is written: file name, 1-based line and column (empty file: unknown).
struct SourcePlace {
  std::string file;
  std::uint32_t line = 0, column = 0;
};

/// A precondition conjunct, its value and its place in the domain.
struct ExplainedCondition {
  std::string text;
  bool value = false;
  SourcePlace at;
};

/// Why the action is, or is not, feasible (its preconditions, then its reachable gates).
enum class Feasibility {
  kNoPrecondition,  ///< it has no precondition
  kHolds,           ///< its precondition holds and it is feasible
  kGateClosed,      ///< its precondition holds but a reachable gate in :motion is closed
  kFails,           ///< a conjunct of its precondition is false
};

/// A feasible action and its probability.
struct RankedAction {
  std::string action;
  double p = 0;
};

/// Everything `mdesc explain` shows for one grounded action at one moment.
struct Explanation {
  std::string action;           ///< as the engine spells it, "pick sponge1 table1 jaco"
  Sample sample;                ///< the moment: t, the hand's position, the command
  RecognizerKind recognizer{};  ///< the engine's recognizer
  std::vector<ExplainedCondition> conditions;
  std::size_t failing = 0;  ///< conditions that are false
  bool applicable = false;  ///< the precondition holds in the engine's state
  bool feasible = false;    ///< among the engine's feasible actions
  Feasibility feasibility = Feasibility::kFails;
  std::vector<CallExplanation> calls;    ///< its :motion's calls in the sample
  std::optional<double> total_cost;      ///< C_t of the calls (nullopt: none defined)
  std::size_t feasible_count = 0;        ///< how many actions are feasible
  std::optional<std::size_t> rank;       ///< 1-based by p among the feasible (ties: earlier first)
  double p = 0;                          ///< its probability; 0 when it is not feasible
  std::optional<RankedAction> top;       ///< the most probable feasible action
  std::optional<std::string> intention;  ///< the recognized intention; nullopt: uncertain
};

/// Explains `action` (spelled as in a trace's commit line) in the engine's current state and
/// belief, its :motion evaluated for sample `s`; `sm` places the preconditions. Fails with
/// MD0900 BadOptionValue when the action does not parse or does not exist (parse_action).
diag::Expected<Explanation> explain(const Engine& engine, const source::SourceManager& sm,
                                    const Sample& s, std::string_view action);

/// One plain sentence on what a call measured ("the move makes 90 deg with the axis ...").
std::string describe_call(const CallExplanation& call);

/// The explanation as `mdesc explain` prints it: plain text, ending with a newline.
std::string render_explanation_text(const Explanation& e);
/// The explanation as `mdesc explain --format json` prints it (numbers to six significant
/// digits, indented by 2), ending with a newline.
std::string render_explanation_json(const Explanation& e);

}  // namespace mdesc::recognize
