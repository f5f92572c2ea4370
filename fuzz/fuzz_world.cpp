// libFuzzer harness: the JSON world reader and its validation against a domain, as
// `mdesc ground` and `mdesc lint --world` run them, on arbitrary bytes.
//
// The input is a domain, kPairSeparator and a JSON world; without a separator it is a world
// checked against a small domain compiled in below (so that the harness needs no files), parsed
// and checked once per process: only the world is new in each such input. Properties: issues name a
// JSON pointer that is empty or starts with '/', their messages are not empty, and the diagnostics
// they become render as valid JSON.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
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

/// A domain parsed and checked, with the symbols a world is validated against.
struct CheckedDomain {
  source::SourceManager sm;
  diag::DiagnosticEngine engine;
  syntax::ParsedFile parsed;
  std::optional<world::DomainSymbols> symbols;

  explicit CheckedDomain(std::string_view text) {
    parsed = syntax::parse_file(sm, sm.add_buffer("domain.pddl", std::string(text)), engine);
    if (!parsed.domain) return;
    sema::check_domain(sm, *parsed.domain, engine);
    symbols.emplace(*parsed.domain);
  }
};

void check_world(const world::DomainSymbols& symbols, std::string_view world_text) {
  source::SourceManager sm;
  diag::DiagnosticEngine engine;
  std::vector<world::WorldIssue> issues;
  const source::FileId world_file = sm.add_buffer("world.json", std::string(world_text));
  std::optional<world::World> w = world::read_world_json(sm, world_file, issues);
  if (w && !world::has_errors(issues)) world::validate_world(symbols, *w, issues);
  for (const world::WorldIssue& issue : issues) {
    fuzz::require(!issue.message.empty(), "a world issue without a message");
    fuzz::require(issue.where.path.empty() || issue.where.path[0] == '/',
                  "a world issue whose path is not a JSON pointer");
  }
  world::report_issues(sm, issues, engine);
  engine.sort_by_location();
  fuzz::consume(diag::render_text(sm, engine.diagnostics()));
  fuzz::require(fuzz::is_valid_json(diag::render_json(sm, engine.diagnostics())),
                "render_json produced invalid JSON");
}

/// The domain of a pair input, parsed and checked once per distinct text. Most mutations of a
/// pair change its world, not its domain: checking the same domain again for each of them was
/// half of this harness's time, and the domain reader has a harness of its own (fuzz_pddl).
/// The last kCachedDomains texts are kept (about as many as a merged corpus has inputs, as
/// libFuzzer picks the input to mutate at random); the result does not depend on the cache.
const CheckedDomain& checked_domain(std::string_view text) {
  constexpr std::size_t kCachedDomains = 1024;
  static std::unordered_map<std::string, std::unique_ptr<CheckedDomain>> cache;
  static std::deque<std::string> order;  // oldest first
  if (auto it = cache.find(std::string(text)); it != cache.end()) return *it->second;
  if (order.size() == kCachedDomains) {
    cache.erase(order.front());
    order.pop_front();
  }
  order.emplace_back(text);
  return *cache.emplace(order.back(), std::make_unique<CheckedDomain>(text)).first->second;
}

}  // namespace

void mdesc::fuzz::one_world_input(std::string_view input) {
  auto [first, second, has_second] = split_pair(input);
  if (!has_second) {
    static const CheckedDomain kDefault(kDefaultDomain);  // never destroyed before exit
    check_world(*kDefault.symbols, first);
    return;
  }
  const CheckedDomain& domain = checked_domain(first);
  if (domain.symbols) check_world(*domain.symbols, second);
}

#ifndef MDESC_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mdesc::fuzz::one_world_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

/// Mutations of a domain + world pair go to the world, which is what this harness is for (the
/// domain reader has fuzz_pddl): seven in eight mutate only the bytes after the separator, so
/// the domain's check comes from checked_domain()'s cache; one in eight mutates the whole input,
/// domain and separator included, so that worlds still meet changed domains. Inputs without a
/// separator are mutated whole.
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t at = input.find(mdesc::fuzz::kPairSeparator);
  if (at == std::string_view::npos || seed % 8 == 0) return LLVMFuzzerMutate(data, size, max_size);
  const std::size_t world = at + mdesc::fuzz::kPairSeparator.size();
  if (world >= max_size) return LLVMFuzzerMutate(data, size, max_size);
  return world + LLVMFuzzerMutate(data + world, size - world, max_size - world);
}
#endif
