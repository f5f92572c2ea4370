// libFuzzer harness: the JSON world reader and its validation against a domain, as
// `mdesc ground` and `mdesc lint --world` run them, on arbitrary bytes.
//
// The input is a domain, kPairSeparator and a JSON world; without a separator it is a world
// checked against domains/kitchen.pddl's text (compiled in below, so that the harness needs
// no files). Properties: issues name a JSON pointer that is empty or starts with '/', their
// messages are not empty, and the diagnostics they become render as valid JSON.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/symbols.hpp"
#include "mdesc/world/world.hpp"

namespace {

using namespace mdesc;

// A small domain with every attribute kind, for worlds that come without one.
constexpr std::string_view kDefaultDomain = R"((define (domain fuzz)
  (:requirements :strips :typing :motion-descriptors)
  (:types graspable surface manipulator - object cup - graspable table - surface)
  (:predicates (free ?m - manipulator) (on ?o - graspable ?s - surface))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane
               (top ?c - cup) - point (pouring-frame ?c - cup) - frame)
  (:action pick
    :parameters (?o - graspable ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?o ?s))
    :effect (not (on ?o ?s))
    :motion (and (perpendicular-to ?o axis) (direction-of ?o axis) (reachable ?s roi))))
)";

}  // namespace

void mdesc::fuzz::one_world_input(std::string_view input) {
  auto [first, second, has_second] = split_pair(input);
  const std::string_view domain_text = has_second ? first : kDefaultDomain;
  const std::string_view world_text = has_second ? second : first;

  source::SourceManager sm;
  diag::DiagnosticEngine engine;
  syntax::ParsedFile parsed = syntax::parse_file(sm, sm.add_buffer("domain.pddl", std::string(domain_text)), engine);
  if (!parsed.domain) return;
  sema::check_domain(sm, *parsed.domain, engine);

  std::vector<world::WorldIssue> issues;
  const source::FileId world_file = sm.add_buffer("world.json", std::string(world_text));
  std::optional<world::World> w = world::read_world_json(sm, world_file, issues);
  if (w && !world::has_errors(issues)) {
    const world::DomainSymbols symbols(*parsed.domain);
    world::validate_world(symbols, *w, issues);
  }
  for (const world::WorldIssue& issue : issues) {
    require(!issue.message.empty(), "a world issue without a message");
    require(issue.where.path.empty() || issue.where.path[0] == '/',
            "a world issue whose path is not a JSON pointer");
  }
  world::report_issues(sm, issues, engine);
  engine.sort_by_location();
  consume(diag::render_text(sm, engine.diagnostics()));
  require(nlohmann::json::accept(diag::render_json(sm, engine.diagnostics())),
          "render_json produced invalid JSON");
}

#ifndef MDESC_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mdesc::fuzz::one_world_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
#endif
