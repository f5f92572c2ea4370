// The :motion calls a task carries: resolved once when the task is compiled (descriptor,
// object slot, attribute id), so that the recognizer's motion model is built from the task
// alone, without the syntax tree.
#include <gtest/gtest.h>

#include <memory>
#include <optional>

#include "ground/fixture.hpp"
#include "mdesc/recognize/engine.hpp"

namespace mdesc::testing {
namespace {

using descriptor::DescriptorId;

// One action whose :motion has every shape of call: on a parameter, weighted, with a number,
// on a constant, and two that cannot be costed (an undeclared attribute, a missing number).
const char* kDomain = R"(
(define (domain calls)
  (:requirements :strips :typing :motion-descriptors)
  (:types item surface - object)
  (:constants shelf - surface)
  (:predicates (ready ?o - item))
  (:attributes (axis ?o - item) - line (roi ?s - surface) - plane)
  (:action move
    :parameters (?s - surface ?o - item)
    :precondition (ready ?o)
    :effect (not (ready ?o))
    :motion (and (perpendicular-to ?o axis)
                 (* 2.5 (angle-between ?o axis 30))
                 (direction-of shelf roi)
                 (direction-of ?o handle)
                 (angle-between ?o axis))))
)";

const char* kWorld = R"json({"domain": "calls",
  "objects": [{"name": "cup", "type": "item",
               "attributes": {"axis": {"line": [[0.4, 0, 0], [0.4, 0, 0.1]]}}}],
  "init": ["(ready cup)"]})json";

TEST(SchemaMotion, CallsAreResolvedToSlotsObjectsAndAttributeIds) {
  auto f = load(kDomain, kWorld);
  ASSERT_TRUE(f->task) << f->rendered();
  const ground::Task& task = *f->task;
  const auto s = task.find_schema("move");
  ASSERT_TRUE(s);
  const auto& calls = task.schemas[*s].motion;
  ASSERT_EQ(calls.size(), 3u) << "the undeclared attribute and the missing number are left out";
  const auto axis = task.find_attribute("axis");
  const auto roi = task.find_attribute("roi");
  const auto shelf = task.find_object("shelf");
  ASSERT_TRUE(axis && roi && shelf);

  EXPECT_EQ(calls[0].descriptor, DescriptorId::kPerpendicularTo);
  EXPECT_EQ(calls[0].object, (ground::Term{1, true})) << "?o is the second parameter";
  EXPECT_EQ(calls[0].attribute, *axis);
  EXPECT_DOUBLE_EQ(calls[0].weight, 1.0);

  EXPECT_EQ(calls[1].descriptor, DescriptorId::kAngleBetween);
  EXPECT_EQ(calls[1].object, (ground::Term{1, true}));
  EXPECT_DOUBLE_EQ(calls[1].weight, 2.5);
  EXPECT_DOUBLE_EQ(calls[1].number, 30.0);

  EXPECT_EQ(calls[2].descriptor, DescriptorId::kDirectionOf);
  EXPECT_EQ(calls[2].object, (ground::Term{*shelf, false})) << "a constant is an object";
  EXPECT_EQ(calls[2].attribute, *roi);
  EXPECT_TRUE(calls[2].range.valid());
}

TEST(SchemaMotion, TheModelResolvesTheCallsOnceForWorldAndGround) {
  auto f = load(kDomain, kWorld);
  ASSERT_TRUE(f->task) << f->rendered();
  const sema::DomainModel& model = f->symbols->model();
  const auto calls = model.motion_calls(0);
  ASSERT_EQ(calls.size(), 5u) << "every call on a parameter or constant, costed or not";
  EXPECT_EQ(calls[2].object, (sema::CallObject{sema::CallObject::Kind::kConstant, 0}));
  EXPECT_EQ(calls[3].attribute, "handle");
  EXPECT_TRUE(calls[3].complete);
  EXPECT_FALSE(calls[4].complete) << "angle-between without its number";
  // The world's needs are the calls on parameters: the constant's is not an action's need.
  EXPECT_EQ(f->symbols->attribute_needs().size(), 4u);
  for (const auto& need : f->symbols->attribute_needs()) EXPECT_EQ(need.parameter, 1u);
}

TEST(SchemaMotion, TheMotionModelNeedsOnlyTheTask) {
  std::optional<ground::Task> task;
  {
    auto f = load(kDomain, kWorld);
    ASSERT_TRUE(f->task) << f->rendered();
    task = std::move(f->task);
  }  // the domain's syntax tree, its model and the world are gone
  const auto model = recognize::MotionModel::build(*task);
  const auto s = task->find_schema("move");
  ASSERT_TRUE(s);
  const auto calls = model.calls(*s);
  ASSERT_EQ(calls.size(), 2u) << "the call on a constant has no argument to ground through";
  EXPECT_EQ(calls[0].id, DescriptorId::kPerpendicularTo);
  EXPECT_EQ(calls[0].parameter, 1u);
  EXPECT_EQ(calls[1].id, DescriptorId::kAngleBetween);
  EXPECT_DOUBLE_EQ(calls[1].weight, 2.5);
  EXPECT_DOUBLE_EQ(calls[1].number, 30.0);
  recognize::Engine engine(*task, model, {});
  EXPECT_EQ(engine.feasible().size(), 1u);
}

}  // namespace
}  // namespace mdesc::testing
