#include "study/sweep.h"

#include <gtest/gtest.h>

#include "model/util/error.h"

namespace hbal {
namespace {

TEST(SweepTest, EveryBracePairInTheValueIsFilled) {
  EXPECT_EQ(FillTemplate("pushes.0.force=[{}, 0, 0]", "150"), "pushes.0.force=[150, 0, 0]");
  EXPECT_EQ(FillTemplate("a.b=[{}, {}]", "-1"), "a.b=[-1, -1]");
  // a value that itself holds {} is put in once, not filled again
  EXPECT_EQ(FillTemplate("a={}", "{}"), "a={}");
}

TEST(SweepTest, ATemplateWithoutBracesInItsValueIsAnError) {
  EXPECT_THROW(FillTemplate("duration=1", "2"), Error);
  EXPECT_THROW(FillTemplate("{}=1", "2"), Error);  // in the key, not the value
  EXPECT_THROW(FillTemplate("duration", "2"), Error);
}

}  // namespace
}  // namespace hbal
