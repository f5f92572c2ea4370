#pragma once
// What `mdesc explain` tells: for one grounded action, each precondition with its value in
// the current state, and each descriptor call with the geometry it used and its cost.

#include <optional>
#include <string>
#include <vector>

#include "mdesc/descriptor/cost.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"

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

}  // namespace mdesc::recognize
