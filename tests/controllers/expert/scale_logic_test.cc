// The expert's scale-balancing logic on hand-set ground truth, no simulator: which weights it
// aims at, the order it moves them in, and how the scale's observed response and new frogs
// change the plan.

#include <gtest/gtest.h>

#include "controllers/expert/task_logic.h"
#include "tests/controllers/expert/fake_ground_truth.h"

namespace tts::controllers::expert {
namespace {

const Triplet kGoal{"left_pan", "level", "right_pan"};

ObjectTruth Box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double mass_kg) {
  ObjectTruth o;
  o.name = name;
  o.geometry.type = robots::Geometry::Type::kBox;
  o.geometry.box_size_m = size;
  o.mass_kg = mass_kg;
  o.world_T_object.translation() = centre;
  return o;
}

// Pans at y = +-0.16 (left at +y), frogs in the left pan, weights on the table.
struct Scale {
  FakeGroundTruth truth;
  Scale(const std::vector<double>& frogs_kg, const std::vector<double>& weights_kg) {
    truth.objects = {Box("left_pan", {0.05, 0.12, 0.03}, {0.58, 0.16, 0.215}, 0.0),
                     Box("right_pan", {0.05, 0.12, 0.03}, {0.58, -0.16, 0.215}, 0.0)};
    for (size_t i = 0; i < frogs_kg.size(); ++i)
      truth.objects.push_back(
          Box("frog_" + std::to_string(i), Eigen::Vector3d::Constant(0.02), {0.58, 0.16, 0.21}, frogs_kg[i]));
    for (size_t i = 0; i < weights_kg.size(); ++i)
      truth.objects.push_back(Box("w" + std::to_string(i), Eigen::Vector3d::Constant(0.03),
                                  {0.35, -0.2 + 0.1 * static_cast<double>(i), 0.015}, weights_kg[i]));
    Say("lower");
  }
  void Say(const std::string& relation) { truth.relations = {{"left_pan", relation, "right_pan"}}; }
  ObjectTruth& Get(const std::string& name) {
    for (ObjectTruth& o : truth.objects)
      if (o.name == name) return o;
    throw std::out_of_range(name);
  }
  void IntoRightPan(const std::string& name) { Get(name).world_T_object.translation() << 0.58, -0.16, 0.22; }
};

TEST(ScaleLogic, AimsAtTheWeightsMatchingTheFrogsHeaviestFirst) {
  Scale s({0.1, 0.1}, {0.05, 0.15, 0.12});
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({kGoal});
  // 0.05 + 0.15 = 0.2 kg, the frogs' mass: the heavier of the two goes first.
  std::optional<MoveDecision> next = logic->Next(s.truth, 0.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "w1");
  EXPECT_EQ(next->destination, "right_pan");
  s.IntoRightPan("w1");
  next = logic->Next(s.truth, 1.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "w0");
}

TEST(ScaleLogic, HoldsStillWhenLevelAndWhileTheScaleSettles) {
  Scale s({0.1}, {0.1, 0.3});
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({kGoal});
  ASSERT_TRUE(logic->Next(s.truth, 0.0));
  s.IntoRightPan("w0");
  EXPECT_FALSE(logic->Next(s.truth, 0.5)) << "the planned set is in the pan: let it swing out";
  s.Say("level");
  EXPECT_FALSE(logic->Next(s.truth, 10.0)) << "level: nothing to do";
}

TEST(ScaleLogic, ASettledTiltBoundsTheTotalAndReplans) {
  // The frogs weigh 0.1 kg but the scale, settled with the 0.1 kg weight in, still reads left
  // lower (an unmodelled tilt): more is needed, and 0.1 is taken out for the 0.13.
  Scale s({0.1}, {0.1, 0.13});
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({kGoal});
  std::optional<MoveDecision> next = logic->Next(s.truth, 0.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "w0");
  s.IntoRightPan("w0");
  EXPECT_FALSE(logic->Next(s.truth, 1.0));
  EXPECT_FALSE(logic->Next(s.truth, 4.5)) << "settled and lower: the bound is recorded";
  const std::vector<std::string> events = logic->TakeEvents();
  ASSERT_FALSE(events.empty());
  EXPECT_NE(events.back().find("replan: scale lower"), std::string::npos) << events.back();
  next = logic->Next(s.truth, 4.6);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "w0") << "taken out first";
  EXPECT_EQ(next->destination, "") << "back to the table";
  const std::optional<PlaceTarget> p = logic->Place(s.truth, *next);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->point_world.z(), 0.0, 1e-12);
}

TEST(ScaleLogic, NewFrogsAreFrogsAndReplan) {
  Scale s({0.1}, {0.1, 0.2});
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({kGoal});
  std::optional<MoveDecision> next = logic->Next(s.truth, 0.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "w0");
  // A perturbation drops another 0.1 kg frog in: now the 0.2 kg weight matches, even though
  // the new object lies where no weight started.
  s.truth.objects.push_back(Box("frog_new", Eigen::Vector3d::Constant(0.02), {0.58, 0.16, 0.21}, 0.1));
  next = logic->Next(s.truth, 1.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "w1");
  const std::vector<std::string> events = logic->TakeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].find("replan: frogs now 0.2"), std::string::npos) << events[0];
}

TEST(ScaleLogic, PlacesOnThePansCentreLineWithTheFingersAlongTheBeam) {
  Scale s({0.1}, {0.1});
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({kGoal});
  const std::optional<MoveDecision> next = logic->Next(s.truth, 0.0);
  ASSERT_TRUE(next);
  const std::optional<PlaceTarget> p = logic->Place(s.truth, *next);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->placed, (Triplet{"w0", "in", "right_pan"}));
  EXPECT_NEAR(p->point_world.y(), -0.16, 1e-12) << "on the pan's centre line";
  EXPECT_NEAR(p->point_world.x(), 0.58, 0.0125);
  EXPECT_NEAR(p->point_world.z(), 0.2, 1e-12) << "the pan's floor";
  ASSERT_TRUE(p->tcp_yaw_rad);
  EXPECT_NEAR(p->release_opening_m, 0.03 + 0.016, 1e-12);
}

TEST(ScaleLogic, ATrialPutsEveryWeightInWatchesAndTakesTheUnneededOut) {
  // Frogs 0.1 kg; weights 0.05, 0.1, 0.06: the plan is w1 alone. As a person not knowing the
  // masses: all three go in, in an order whose partial sums stay clear of 0.1 kg (w0 + w2 =
  // 0.11 would level it on the way; w0, w1 = 0.15 does not), the scale is watched, then w0 and
  // w2 come out.
  Scale s({0.1}, {0.05, 0.1, 0.06});
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({kGoal}, /*scale_trial=*/true);
  std::vector<std::string> in;
  for (int k = 0; k < 3; ++k) {
    std::optional<MoveDecision> next = logic->Next(s.truth, k);
    ASSERT_TRUE(next) << k;
    EXPECT_EQ(next->destination, "right_pan");
    in.push_back(next->object);
    s.IntoRightPan(next->object);
  }
  EXPECT_EQ(in, (std::vector<std::string>{"w0", "w1", "w2"}));
  s.Say("higher");
  EXPECT_FALSE(logic->Next(s.truth, 3.5)) << "all in: watch the scale settle";
  std::optional<MoveDecision> next = logic->Next(s.truth, 10.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->destination, "") << "out to the table";
  EXPECT_NE(next->object, "w1") << "the planned weight stays";
}

TEST(ScaleLogic, NoTrialWhenEveryWeightIsNeeded) {
  Scale s({0.1, 0.1}, {0.05, 0.15});
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({kGoal}, /*scale_trial=*/true);
  std::optional<MoveDecision> next = logic->Next(s.truth, 0.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "w1") << "as without the trial: heaviest first";
}

}  // namespace
}  // namespace tts::controllers::expert
