// Scripted perturbations fire on their triggers, change the world through World's API, keep
// the episode solvable and describe themselves for the trace.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/config/data_path.h"

#include "robots/bullet/bullet_robot.h"
#include "scenarios/balance.h"
#include "scenarios/task.h"
#include "tests/scenarios/episode_world.h"

namespace tts::scenarios {
namespace {

using testing::EpisodeWorld;
using testing::Setting;

int PresentFrogs(const Task& task, const world::World& w) {
  int n = 0;
  for (int o = 0; o < w.num_objects(); ++o)
    n += !w.ObjectRemoved(o) && task.objects()[o].role == TaskObject::Role::kFrog;
  return n;
}

// Puts `object` between the finger pads, the fingers closed on it, the arm where it is (the
// ready pose, 0.3 m or more above the table): a grasped object in the air, by hand.
void PutBetweenFingers(EpisodeWorld* ew, int object) {
  const world::ObjectSpec& spec = ew->world.object_spec(object);
  const robots::BulletRobot& robot = ew->world.robot();
  const Eigen::Isometry3d hand = robot.LinkPose(robot.description().LinkIndex("panda_hand"));
  Eigen::Isometry3d pose = hand;
  double width = 0;
  switch (spec.geometry.type) {
    case robots::Geometry::Type::kBox:
      width = spec.geometry.box_size_m.y();
      break;
    case robots::Geometry::Type::kCapsule:
    case robots::Geometry::Type::kCylinder:
      // Its axis along the hand's x, across the pads.
      pose.linear() = hand.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      width = 2 * spec.geometry.radius_m;
      break;
    default:
      width = 2 * spec.geometry.radius_m;
  }
  ew->backend.Reset(ew->backend.ReadState().q, width);
  pose.translation() = GripperTcp(ew->world.SceneSnapshot().gripper);
  ew->world.SetObjectPose(object, pose);
}

TEST(Perturbation, DsbAddsFrogsAtItsTimeOnce) {
  const ScenarioSpec spec = Setting("dsb_perturbed");
  Task task(spec, spec.EpisodeSeed(0));
  EpisodeWorld ew(&task);
  const int before = PresentFrogs(task, ew.world);
  ew.Simulate(2.0);
  EXPECT_TRUE(task.Perturb(&ew.world, 2.0).empty());
  EXPECT_TRUE(task.Perturb(&ew.world, 5.9).empty());
  const std::vector<PerturbationEvent> events = task.Perturb(&ew.world, 6.0);
  ASSERT_EQ(events.size(), 1u);
  const PerturbationEvent& e = events[0];
  EXPECT_EQ(e.name, "more_frogs");
  EXPECT_EQ(e.effect, "add_frogs");
  EXPECT_EQ(e.trigger, "time 6.0 s");
  EXPECT_DOUBLE_EQ(e.t_s, 6.0);
  ASSERT_GE(e.added.size(), 1u);
  ASSERT_LE(e.added.size(), 2u);
  EXPECT_EQ(PresentFrogs(task, ew.world), before + static_cast<int>(e.added.size()));
  EXPECT_NE(e.description.find("added"), std::string::npos) << e.description;
  EXPECT_NE(e.description.find("left_pan"), std::string::npos) << e.description;
  EXPECT_EQ(task.objects().back().spec.name, e.added.back());
  EXPECT_TRUE(task.Perturb(&ew.world, 7.0).empty()) << "fires once";
  ew.Simulate(2.0);
  for (const std::string& frog : e.added)
    EXPECT_EQ(CurrentRelation(ew.world.SceneSnapshot(), task.relation_scene(), frog, "left_pan"), "in") << frog;
  EXPECT_EQ(ew.world.HealthProblem(), "");
}

// A level scale is the balancing goal only with a weight in the right pan: the frogs moved off
// the left pan onto the table level it with no weight (as an arm pressing the right pan would),
// and that is not the task done.
TEST(Perturbation, ALevelScaleWithoutAWeightInTheRightPanIsNotTheGoal) {
  const ScenarioSpec spec = Setting("dsb_seen");
  Task task(spec, spec.EpisodeSeed(0));
  EpisodeWorld ew(&task);
  ew.Simulate(1.0);
  int k = 0;
  for (int o = 0; o < ew.world.num_objects(); ++o) {
    if (task.objects()[o].role != TaskObject::Role::kFrog) continue;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.35 + 0.05 * k++, -0.35, 0.03);
    ew.world.SetObjectPose(o, pose);
  }
  ew.Simulate(3.0);
  ASSERT_EQ(CurrentRelation(ew.world.SceneSnapshot(), task.relation_scene(), "left_pan", "right_pan"), "level");
  EXPECT_FALSE(task.GoalHolds(ew.world.SceneSnapshot()));
}

// dsb_perturbed: two frogs are added at 6 s (the tray always has the slots for them) and two
// are taken away the moment the goal first holds; the episode stays solvable.
TEST(Perturbation, DsbAddsFrogsOnTimeAndRemovesThemWhenTheScaleFirstBalances) {
  const ScenarioSpec spec = Setting("dsb_perturbed");
  for (int episode = 0; episode < 3; ++episode) {
    Task task(spec, spec.EpisodeSeed(episode));
    EpisodeWorld ew(&task);
    ew.Simulate(2.0);
    const int initial = PresentFrogs(task, ew.world);
    EXPECT_TRUE(task.Perturb(&ew.world, 2.0).empty());
    std::vector<PerturbationEvent> events = task.Perturb(&ew.world, 6.0);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].name, "more_frogs");
    EXPECT_EQ(events[0].added.size(), 2u) << events[0].description;
    EXPECT_TRUE(events[0].complete);
    ew.Simulate(1.0);
    const int after_adding = PresentFrogs(task, ew.world);
    EXPECT_EQ(after_adding, initial + 2);
    // Weights that balance the frogs now into the right tray, side by side across it.
    std::vector<double> masses;
    for (const auto& w : task.balance()->weights) masses.push_back(w.second);
    const std::optional<std::vector<int>> subset =
        BalancingSubset(spec.balance, after_adding * task.balance()->frog_mass_kg, masses, 0.02);
    ASSERT_TRUE(subset.has_value()) << "seed " << task.seed();
    for (size_t k = 0; k < subset->size(); ++k) {
      const std::string weight = task.balance()->weights[(*subset)[k]].first;
      Eigen::Isometry3d pose = InteriorPose(ew.world.SceneSnapshot(), task.relation_scene().Get("right_pan"));
      pose.translation() += pose.linear() * Eigen::Vector3d(-0.05 + 0.05 * k, 0, 0.022);
      ew.world.SetObjectPose(ew.world.ObjectIndex(weight), pose);
    }
    EXPECT_TRUE(task.Perturb(&ew.world, 7.5).empty()) << "not balanced yet: the weights have not settled";
    ew.Simulate(3.0);
    ASSERT_TRUE(task.GoalHolds(ew.world.SceneSnapshot())) << "seed " << task.seed();
    events = task.Perturb(&ew.world, 10.5);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].name, "fewer_frogs");
    EXPECT_EQ(events[0].trigger, "goal_holds");
    EXPECT_EQ(events[0].removed.size(), 2u);
    EXPECT_EQ(PresentFrogs(task, ew.world), after_adding - 2);
    EXPECT_TRUE(task.Perturb(&ew.world, 10.6).empty());
    for (const PerturbationOutcome& o : task.PerturbationOutcomes()) EXPECT_EQ(o.realized, Realized::kFull) << o.name;
    EXPECT_TRUE(
        BalancingSubset(spec.balance, PresentFrogs(task, ew.world) * task.balance()->frog_mass_kg, masses, 0.02))
        << "seed " << task.seed();
  }
}

// Every frog count the tray must hold fits: frogs go into slots, never left out for want of
// room, even with the tray as full as the perturbations can make it.
TEST(Perturbation, AddedFrogsAlwaysFindASlot) {
  ScenarioSpec spec = Setting("dsb_perturbed");
  for (int episode = 0; episode < 20; ++episode) {
    Task task(spec, spec.EpisodeSeed(episode));
    EpisodeWorld ew(&task);
    ew.Simulate(0.5);
    const int before = PresentFrogs(task, ew.world);
    const std::vector<PerturbationEvent> events = task.Perturb(&ew.world, 6.0);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_TRUE(events[0].complete) << "seed " << task.seed() << ": " << events[0].description;
    EXPECT_EQ(PresentFrogs(task, ew.world), before + 2);
  }
}

// Before anything fires, every perturbation is "none"; a record says so.
TEST(Perturbation, OutcomesStartAsNone) {
  const ScenarioSpec spec = Setting("dsb_perturbed");
  Task task(spec, spec.EpisodeSeed(0));
  const std::vector<PerturbationOutcome> outcomes = task.PerturbationOutcomes();
  ASSERT_EQ(outcomes.size(), spec.perturbations.size());
  for (const PerturbationOutcome& o : outcomes) {
    EXPECT_EQ(o.realized, Realized::kNone);
    EXPECT_EQ(o.firings, 0);
    EXPECT_EQ(ToString(o.realized), "none");
  }
}

TEST(Perturbation, DppTakesTheGraspedTargetOutOfTheGripper) {
  const ScenarioSpec spec = Setting("dpp_perturbed");
  for (int episode = 0; episode < 12; ++episode) {
    Task task(spec, spec.EpisodeSeed(episode));
    EpisodeWorld ew(&task);
    EXPECT_TRUE(task.Perturb(&ew.world, 0.0).empty());
    const std::string target = task.targets()[0];
    const int o = ew.world.ObjectIndex(target);
    PutBetweenFingers(&ew, o);
    ASSERT_EQ(CurrentRelation(ew.world.SceneSnapshot(), task.relation_scene(), kGripper, target), "grasped") << target;
    const std::vector<PerturbationEvent> events = task.Perturb(&ew.world, 4.0);
    ASSERT_EQ(events.size(), 1u);
    const PerturbationEvent& e = events[0];
    EXPECT_EQ(e.effect, "take_from_gripper");
    EXPECT_EQ(e.trigger, "target_grasped (" + target + ")");
    EXPECT_EQ(e.moved, std::vector<std::string>{target});
    EXPECT_NE(e.description.find("took " + target + " out of the gripper"), std::string::npos) << e.description;
    // Back on the table in the perturbation's region, out of the hand, and the episode goes on.
    EXPECT_EQ(CurrentRelation(ew.world.SceneSnapshot(), task.relation_scene(), kGripper, target), "not_grasped");
    EXPECT_NEAR(ObjectAabb(ew.world.SceneSnapshot().object(o)).min.z(), 0.0, 0.002);
    const RegionSpec* region = spec.Region("snatch_area");
    const Eigen::Vector3d at = ew.world.ObjectPose(o).translation();
    EXPECT_LE(std::abs(at.x() - region->centre_m.x()), region->size_m.x() / 2);
    EXPECT_LE(std::abs(at.y() - region->centre_m.y()), region->size_m.y() / 2);
    // Clear of the hand and the fingers by 2.5 cm: it may lie under the raised palm, not under
    // the fingertips.
    const Aabb placed = ObjectAabb(ew.world.SceneSnapshot().object(o));
    const robots::RobotDescription& d = ew.world.robot().description();
    const world::HandLinks& links = ew.world.config().hand_links;
    for (const std::string& link : {links.hand, links.left_finger, links.right_finger}) {
      const int l = d.LinkIndex(link);
      Aabb box;
      for (const robots::Shape& s : d.links[l].collisions)
        box.Extend(ShapeAabb(s.geometry, ew.world.robot().LinkPose(l) * s.link_T_shape));
      const Eigen::Vector3d grow = Eigen::Vector3d::Constant(0.025);
      const bool overlap =
          ((placed.min.array() < (box.max + grow).array()) && ((box.min - grow).array() < placed.max.array())).all();
      EXPECT_FALSE(overlap) << target << " put back next to " << link << " (seed " << task.seed() << ")";
    }
    ew.Simulate(1.0);
    EXPECT_EQ(ew.world.HealthProblem(), "");
    // Once only: grasped again, it stays.
    PutBetweenFingers(&ew, o);
    EXPECT_TRUE(task.Perturb(&ew.world, 8.0).empty());
  }
}

TEST(Perturbation, AGraspOnTheTableIsNotATrigger) {
  const ScenarioSpec spec = Setting("dpp_perturbed");
  Task task(spec, 3);
  EpisodeWorld ew(&task);
  // The fingers closed on the target while it still rests on the table: not lifted yet.
  const int o = ew.world.ObjectIndex(task.targets()[0]);
  EXPECT_TRUE(task.Perturb(&ew.world, 0.0).empty());  // the episode's first check: nothing grasped
  PutBetweenFingers(&ew, o);
  Eigen::Isometry3d pose = ew.world.ObjectPose(o);
  pose.translation().z() = pose.translation().z() - ObjectAabb(ew.world.SceneSnapshot().object(o)).min.z();
  ew.world.SetObjectPose(o, pose);
  EXPECT_TRUE(task.Perturb(&ew.world, 1.0).empty());
}

TEST(Perturbation, APlacedTriggerFiresWhenAGoalRelationHolds) {
  std::ifstream file(config::ResolveDataPath("scenarios/settings/ss_seen.yaml"));
  std::stringstream text;
  text << file.rdbuf() << "perturbations:\n"
       << "  - {name: knock, trigger: {type: placed, k: 1}, effect: {type: take_from_gripper}}\n";
  const ScenarioSpec spec = ParseScenario(text.str(), "ss_knock.yaml");
  Task task(spec, 4);
  EpisodeWorld ew(&task);
  EXPECT_TRUE(task.Perturb(&ew.world, 0.5).empty());
  const Eigen::Vector3d base = ew.world.ObjectPose(ew.world.ObjectIndex("red_block")).translation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = base + Eigen::Vector3d(0, 0, 0.0455);
  ew.world.SetObjectPose(ew.world.ObjectIndex("yellow_block"), pose);
  ew.Simulate(0.5);
  const std::vector<PerturbationEvent> events = task.Perturb(&ew.world, 1.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].trigger, "placed k=1 (1 goal relations hold)");
  EXPECT_NE(events[0].description.find("nothing"), std::string::npos)
      << "nothing was grasped: " << events[0].description;
}

// A state trigger that already holds at the first check was not brought about by the
// controller: it fires only once the state has been unmet and comes about.
TEST(Perturbation, AStateTriggerOnAtTheFirstCheckFiresOnlyWhenItComesAboutAgain) {
  std::ifstream file(config::ResolveDataPath("scenarios/settings/ss_seen.yaml"));
  std::stringstream text;
  text << file.rdbuf() << "perturbations:\n"
       << "  - {name: knock, trigger: {type: placed, k: 1}, effect: {type: take_from_gripper}}\n";
  const ScenarioSpec spec = ParseScenario(text.str(), "ss_knock.yaml");
  Task task(spec, 4);
  EpisodeWorld ew(&task);
  const int yellow = ew.world.ObjectIndex("yellow_block");
  const Eigen::Isometry3d start = ew.world.ObjectPose(yellow);
  Eigen::Isometry3d on_red = Eigen::Isometry3d::Identity();
  on_red.translation() =
      ew.world.ObjectPose(ew.world.ObjectIndex("red_block")).translation() + Eigen::Vector3d(0, 0, 0.0455);
  ew.world.SetObjectPose(yellow, on_red);
  ew.Simulate(0.5);
  EXPECT_TRUE(task.Perturb(&ew.world, 0.5).empty()) << "on from the first check: not a rising edge";
  EXPECT_TRUE(task.Perturb(&ew.world, 0.6).empty());
  ew.world.SetObjectPose(yellow, start);
  ew.Simulate(0.5);
  EXPECT_TRUE(task.Perturb(&ew.world, 1.1).empty());
  ew.world.SetObjectPose(yellow, on_red);
  ew.Simulate(0.5);
  const std::vector<PerturbationEvent> events = task.Perturb(&ew.world, 1.6);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].trigger, "placed k=1 (1 goal relations hold)");
}

TEST(Perturbation, TheSameSeedAndStatesGiveTheSameEvents) {
  const ScenarioSpec spec = Setting("dpp_perturbed");
  std::string first;
  for (int run = 0; run < 2; ++run) {
    Task task(spec, 77);
    EpisodeWorld ew(&task);
    EXPECT_TRUE(task.Perturb(&ew.world, 0.0).empty());  // the episode's first check: nothing grasped
    PutBetweenFingers(&ew, ew.world.ObjectIndex(task.targets()[0]));
    const std::vector<PerturbationEvent> events = task.Perturb(&ew.world, 1.0);
    ASSERT_EQ(events.size(), 1u);
    if (run == 0)
      first = events[0].description;
    else
      EXPECT_EQ(events[0].description, first);
  }
}

}  // namespace
}  // namespace tts::scenarios
