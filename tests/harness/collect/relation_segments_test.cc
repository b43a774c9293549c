// Transitions from a relation table: debounced changes, chained segments.

#include "harness/collect/relation_segments.h"

#include <gtest/gtest.h>

namespace tts::collect {
namespace {

const std::vector<std::string> kVocabulary{"apart", "over", "on"};
const std::vector<dataset::RelationPair> kPairs{{"red", "blue"}, {"gripper", "red"}};

TEST(RelationSegments, ChangesChainIntoSegments) {
  // red: apart until frame 3, over 3..5, on from 6; gripper pair: apart -> over at frame 2.
  std::vector<std::vector<int>> codes;
  for (int t = 0; t < 10; ++t) codes.push_back({t < 3 ? 0 : t < 6 ? 1 : 2, t < 2 ? 0 : 1});
  const auto got = FindTransitions(codes, kPairs, kVocabulary, 1);
  const std::vector<dataset::Transition> want{{0, 2, "gripper", "apart", "over", "red"},
                                              {2, 3, "red", "apart", "over", "blue"},
                                              {3, 6, "red", "over", "on", "blue"}};
  EXPECT_EQ(got, want);
}

TEST(RelationSegments, FlickerShorterThanTheHoldIsIgnored) {
  // A one-frame "over" at frame 4 (a hand passing by) and a real change at frame 6.
  std::vector<std::vector<int>> codes;
  for (int t = 0; t < 12; ++t) codes.push_back({t == 4 ? 1 : t >= 6 ? 2 : 0, 0});
  const auto got = FindTransitions(codes, kPairs, kVocabulary, 3);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], (dataset::Transition{0, 6, "red", "apart", "on", "blue"}));
  // With no debouncing the flicker is two changes.
  EXPECT_EQ(FindTransitions(codes, kPairs, kVocabulary, 1).size(), 3u);
}

TEST(RelationSegments, ChangeAtTheEndThatDidNotHoldLongEnoughIsNotAChange) {
  std::vector<std::vector<int>> codes(5, {0, 0});
  codes[4] = {2, 0};
  EXPECT_TRUE(FindTransitions(codes, kPairs, kVocabulary, 2).empty());
}

TEST(RelationSegments, BadTablesAreRefused) {
  EXPECT_THROW(FindTransitions({{0}}, kPairs, kVocabulary, 1), std::invalid_argument);
  EXPECT_THROW(FindTransitions({{0, 7}}, kPairs, kVocabulary, 1), std::invalid_argument);
  EXPECT_TRUE(FindTransitions({}, kPairs, kVocabulary, 1).empty());
}

}  // namespace
}  // namespace tts::collect
