#include "common/relations/vocabulary.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace tts::relations {
namespace {

TEST(Vocabulary, CodesAreTheDatasetOrder) {
  // The order is part of the dataset format (docs/dataset.md): it may only grow at the end.
  const std::vector<std::string> expected{"on",          "in",    "over",  "apart", "grasped",
                                          "not_grasped", "lower", "level", "higher"};
  EXPECT_EQ(Vocabulary(), expected);
  for (int i = 0; i < static_cast<int>(expected.size()); ++i) {
    EXPECT_EQ(Code(expected[i]), i);
    EXPECT_EQ(Name(i), expected[i]);
  }
}

TEST(Vocabulary, UnknownNamesAndCodesAreRefused) {
  EXPECT_THROW(Code("under"), std::invalid_argument);
  EXPECT_THROW(Name(-1), std::out_of_range);
  EXPECT_THROW(Name(static_cast<int>(Vocabulary().size())), std::out_of_range);
}

TEST(Vocabulary, PairKindsDecideTheFeasibleRelations) {
  EXPECT_EQ(KindOf(kGripper, "red_block"), PairKind::kGripperObject);
  EXPECT_EQ(KindOf(kLeftPan, kRightPan), PairKind::kScale);
  EXPECT_EQ(KindOf("red_block", "yellow_block"), PairKind::kObjectObject);
  EXPECT_EQ(KindOf("blue_weight", kRightPan), PairKind::kObjectObject);
  EXPECT_TRUE(IsFeasible(PairKind::kGripperObject, kOver));
  EXPECT_FALSE(IsFeasible(PairKind::kGripperObject, kOn));
  EXPECT_TRUE(IsFeasible(PairKind::kScale, kLevel));
  EXPECT_FALSE(IsFeasible(PairKind::kObjectObject, kGrasped));
  // Every relation is feasible for exactly the kinds that use it, and each kind's default first.
  EXPECT_EQ(Feasible(PairKind::kObjectObject).front(), kApart);
  EXPECT_EQ(Feasible(PairKind::kGripperObject).front(), kNotGrasped);
  EXPECT_EQ(Feasible(PairKind::kScale).front(), kLevel);
  for (const std::string& r : Vocabulary()) {
    const int kinds = IsFeasible(PairKind::kObjectObject, r) + IsFeasible(PairKind::kGripperObject, r) +
                      IsFeasible(PairKind::kScale, r);
    EXPECT_EQ(kinds, r == kOver ? 2 : 1) << r;
  }
}

}  // namespace
}  // namespace tts::relations
