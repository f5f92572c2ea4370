// The one table of recognizer parameters (recognize/params.hpp).
#include "mdesc/recognize/params.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>

namespace mdesc::recognize {
namespace {

std::set<std::string> fitted_names(RecognizerKind k) {
  std::set<std::string> out;
  for (const ParamSpec* p : fitted_params(k)) out.emplace(p->name);
  return out;
}

TEST(RecognizeParams, EachRecognizerFitsItsOwnParameters) {
  EXPECT_EQ(fitted_names(RecognizerKind::kArgmax), (std::set<std::string>{"beta"}));
  EXPECT_EQ(fitted_names(RecognizerKind::kBayes), (std::set<std::string>{"beta", "tau"}));
  EXPECT_EQ(fitted_names(RecognizerKind::kMaxent),
            (std::set<std::string>{"maxent-beta", "horizon"}));
  EXPECT_EQ(fitted_names(RecognizerKind::kFused),
            (std::set<std::string>{"fused-beta", "fused-beta-g", "fused-horizon", "switch-time",
                                   "fused-floor", "fused-lambda"}));
}

TEST(RecognizeParams, TheFitAxisOffsetComesFromTheTable) {
  // Seconds whose useful range starts near 0 get a wider offset than scales; the floor, a
  // small share, a narrower one.
  EXPECT_EQ(find_param("horizon")->fit_offset, 0.05);
  EXPECT_EQ(find_param("fused-horizon")->fit_offset, 0.05);
  EXPECT_EQ(find_param("switch-time")->fit_offset, 0.05);
  EXPECT_EQ(find_param("fused-floor")->fit_offset, 1e-4);
  EXPECT_EQ(find_param("beta")->fit_offset, 1e-3);
  EXPECT_EQ(find_param("threshold")->fit_offset, std::nullopt);  // not fitted
  for (const ParamSpec& p : param_specs()) {
    if (p.fit_offset) {
      EXPECT_GT(*p.fit_offset, 0) << p.name;
    }
  }
}

TEST(RecognizeParams, AParameterWithoutUsersNamedIsReadByEveryRecognizer) {
  const ParamSpec* d0 = find_param("d0");
  ASSERT_NE(d0, nullptr);
  for (const RecognizerKind k : kAllRecognizers) EXPECT_TRUE(d0->used_by & recognizer_bit(k));
  EXPECT_FALSE(find_param("tau")->used_by & recognizer_bit(RecognizerKind::kFused));
}

TEST(RecognizeParams, RangesRefuseWhatTheTableSays) {
  EXPECT_TRUE(find_param("threshold")->accepts(1.0));
  EXPECT_FALSE(find_param("threshold")->accepts(1.01));
  EXPECT_TRUE(find_param("beta")->accepts(0));
  EXPECT_FALSE(find_param("tau")->accepts(0));  // strictly positive
  EXPECT_FALSE(find_param("beta")->accepts(-1));
  EXPECT_FALSE(find_param("beta")->accepts(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(find_param("temperature"), nullptr);
}

TEST(RecognizeParams, EveryNameRefersToItsOwnOption) {
  EngineOptions o;
  std::set<const double*> seen;
  for (const ParamSpec& p : param_specs()) EXPECT_TRUE(seen.insert(&p.ref(o)).second) << p.name;
  find_param("switch-time")->ref(o) = 1.25;
  EXPECT_EQ(o.params.switch_time, 1.25);
}

}  // namespace
}  // namespace mdesc::recognize
