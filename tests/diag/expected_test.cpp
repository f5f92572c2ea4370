// diag::Expected and diag::Status: the one result type of library calls that can fail.

#include "mdesc/diag/expected.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace mdesc::diag {
namespace {

Expected<int> half(int n) {
  if (n % 2 != 0) return failure(DiagId::BadOptionValue, std::to_string(n) + " is odd");
  return n / 2;
}

TEST(DiagExpected, HoldsTheValueOrTheFailure) {
  auto ok = half(8);
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(*ok, 4);
  auto bad = half(7);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().id, DiagId::BadOptionValue);
  EXPECT_EQ(bad.error().message, "7 is odd");
  EXPECT_FALSE(bad.error().range.valid());
}

TEST(DiagExpected, AFailureTakesItsSeverityFromTheTable) {
  for (DiagId id : {DiagId::FileUnavailable, DiagId::WorldQuaternionNormalised})
    EXPECT_EQ(failure(id, "x").severity, info(id).default_severity);
}

TEST(DiagExpected, MovesAValueThatCannotBeCopied) {
  Expected<std::unique_ptr<int>> p = std::make_unique<int>(3);
  ASSERT_TRUE(p);
  std::unique_ptr<int> owned = std::move(p).value();
  EXPECT_EQ(*owned, 3);
}

TEST(DiagStatus, IsSuccessUnlessAFailureIsGiven) {
  EXPECT_TRUE(Status::ok());
  Status s = failure(DiagId::DeviceUnavailable, "spacenavd does not answer");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().id, DiagId::DeviceUnavailable);
}

}  // namespace
}  // namespace mdesc::diag
