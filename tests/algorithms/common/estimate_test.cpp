#include "algorithms/common/estimate.h"

#include <gtest/gtest.h>

#include <iterator>
#include <set>
#include <string>

namespace posebench::common {
namespace {

TEST(EstimateTest, FailureNamesAreDistinctPhrasesWithoutParentheses) {
  std::set<std::string> names;
  for (const Failure f : kAllFailures) {
    const std::string name = FailureName(f);
    EXPECT_TRUE(names.insert(name).second) << name << " twice";
    // Results split "NAME (detail)" at the parenthesis.
    EXPECT_EQ(name.find('('), std::string::npos) << name;
    EXPECT_FALSE(name.empty());
  }
  // Every kind is listed once: the list is as long as the enum, whose last kind it ends with.
  EXPECT_EQ(names.size(), std::size(kAllFailures));
  EXPECT_EQ(static_cast<std::size_t>(kAllFailures[std::size(kAllFailures) - 1]) + 1, std::size(kAllFailures));
  EXPECT_EQ(kAllFailures[std::size(kAllFailures) - 1], Failure::kImplausible);
}

TEST(EstimateTest, FailSetsTheKindAndDetailAndTextShowsThem) {
  Estimate e;
  e.valid = true;
  EXPECT_EQ(FailureText(e), "");
  e.Fail(Failure::kTooFewPoints, "12 < 50");
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(FailureText(e), "too few points (12 < 50)");
  e.Fail(Failure::kNoPersonFound);
  EXPECT_EQ(FailureText(e), "no person found");
  EXPECT_EQ(FailureText(Estimate{}), "no reason given");
}

}  // namespace
}  // namespace posebench::common
