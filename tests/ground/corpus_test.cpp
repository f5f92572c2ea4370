// `mdesc ground --reachable --count` against Fast Downward's translator on the IPC corpus
// ($MDESC_SHARED_DIR/corpus/ipc/fd-translator-reference.tsv): equal on every STRIPS pair (the
// relaxed-reachable actions FD instantiates); never more on ADL pairs, where FD counts one
// action per split disjunct (docs/grounding.md has the numbers side by side).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

struct Pair {
  std::string domain, problem;
  long instantiated = -1;  // -1: FD rejected the pair
};

std::vector<Pair> reference_pairs(const std::filesystem::path& corpus) {
  std::vector<Pair> pairs;
  std::ifstream in(corpus / "fd-translator-reference.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, '\t');) cells.push_back(c);
    if (cells.size() < 6) continue;
    Pair p{cells[0], cells[1], cells[5] == "-" ? -1 : std::stol(cells[5])};
    pairs.push_back(p);
  }
  return pairs;
}

/// STRIPS (with typing, equality, negative preconditions, action costs): requirements that
/// add no disjunction, quantifier, conditional effect or derived predicate.
bool is_strips(const std::string& domain_text) {
  std::string lower;
  for (char c : domain_text)
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* adl :
       {":adl", ":conditional-effects", ":disjunctive-preconditions", ":existential-preconditions",
        ":universal-preconditions", ":quantified-preconditions", ":derived-predicates"})
    if (lower.find(adl) != std::string::npos) return false;
  return true;
}

long ground_count(const std::filesystem::path& corpus, const Pair& p, std::string& err) {
  ProcessOptions options;
  options.timeout = std::chrono::milliseconds(120000);
  const auto r = run_process({mdesc_binary().string(), "ground", "--reachable", "--count",
                              (corpus / p.domain).string(), (corpus / p.problem).string()},
                             options);
  err = r.err;
  if (r.exit_code != 0) return -1;
  return std::stol(r.out);
}

/// Runs `check(pair, count, stderr)` on the accepted pairs that are (or are not) STRIPS;
/// returns how many.
template <class Check>
std::size_t for_each_grounded(const std::filesystem::path& corpus, bool strips, Check check) {
  std::size_t compared = 0;
  for (const Pair& p : reference_pairs(corpus)) {
    const auto text = read_text(corpus / p.domain);
    EXPECT_TRUE(text) << p.domain;
    if (!text || p.instantiated < 0 || is_strips(*text) != strips) continue;
    std::string err;
    const long got = ground_count(corpus, p, err);
    check(p, got, err);
    ++compared;
  }
  return compared;
}

TEST(CorpusGrounding, StripsPairsMatchFastDownwardInstantiated) {
  const auto corpus = ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR/corpus/ipc not available";
  const std::size_t compared =
      for_each_grounded(*corpus, true, [](const Pair& p, long got, const std::string& err) {
        EXPECT_EQ(got, p.instantiated) << p.problem << "\n" << err;
      });
  EXPECT_GE(compared, 50u);
}

TEST(CorpusGrounding, AdlPairsNeverExceedFastDownward) {
  const auto corpus = ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR/corpus/ipc not available";
  const std::size_t compared =
      for_each_grounded(*corpus, false, [](const Pair& p, long got, const std::string& err) {
        EXPECT_GE(got, 1) << p.problem << "\n" << err;
        EXPECT_LE(got, p.instantiated) << p.problem;
      });
  EXPECT_GE(compared, 10u);
}

TEST(CorpusGrounding, PairsFastDownwardRejectsAreInputErrors) {
  const auto corpus = ipc_corpus();
  if (!corpus) GTEST_SKIP() << "MDESC_SHARED_DIR/corpus/ipc not available";
  for (const Pair& p : reference_pairs(*corpus)) {
    if (p.instantiated >= 0) continue;
    std::string err;
    EXPECT_EQ(ground_count(*corpus, p, err), -1) << p.problem;
    EXPECT_NE(err.find("error:"), std::string::npos) << p.problem;
  }
}

}  // namespace
}  // namespace mdesc::testing
