// Episodes drawn from the seven settings: determinism, placements, goals, solvability.

#include "scenarios/task.h"

#include <set>

#include <gtest/gtest.h>

#include "scenarios/balance.h"
#include "scenarios/placement.h"
#include "tests/scenarios/episode_world.h"

namespace tts::scenarios {
namespace {

using testing::EpisodeWorld;
using testing::Setting;

const char* const kSettings[] = {"dsb_seen", "dsb_perturbed", "ss_seen",      "ss_unseen",
                                 "dpp_seen", "dpp_unseen",    "dpp_perturbed"};

TEST(Task, EverySettingSettlesStillAndStartsUnsolved) {
  for (const char* name : kSettings) {
    const ScenarioSpec spec = Setting(name);
    for (int episode = 0; episode < 3; ++episode) {
      Task task(spec, spec.EpisodeSeed(episode));
      EpisodeWorld ew(&task);
      std::vector<Eigen::Vector3d> start;
      for (int o = 0; o < ew.world.num_objects(); ++o) start.push_back(ew.world.ObjectPose(o).translation());
      ew.Simulate(3.0);
      EXPECT_EQ(ew.world.HealthProblem(), "") << name;
      for (int o = 0; o < ew.world.num_objects(); ++o) {
        if (task.objects()[o].role == TaskObject::Role::kFrog) continue;  // ride the tilting beam
        if (task.objects()[o].spec.name == "scale_beam") continue;
        EXPECT_LT((ew.world.ObjectPose(o).translation() - start[o]).norm(), 0.005)
            << name << " seed " << task.seed() << ": " << task.objects()[o].spec.name << " moved";
      }
      EXPECT_FALSE(task.GoalHolds(ew.world.SceneSnapshot())) << name << " seed " << task.seed();
    }
  }
}

TEST(Task, ManySeedsOfEverySettingDraw) {
  for (const char* name : kSettings) {
    const ScenarioSpec spec = Setting(name);
    for (int episode = 0; episode < 300; ++episode) EXPECT_NO_THROW(Task(spec, spec.EpisodeSeed(episode))) << name;
  }
}

TEST(Task, TheSameSeedDrawsTheSameEpisodeAndAnotherSeedAnother) {
  for (const char* name : kSettings) {
    const ScenarioSpec spec = Setting(name);
    Task a(spec, 42), b(spec, 42), c(spec, 43);
    ASSERT_EQ(a.objects().size(), b.objects().size());
    for (size_t i = 0; i < a.objects().size(); ++i) {
      EXPECT_EQ(a.objects()[i].spec.name, b.objects()[i].spec.name);
      EXPECT_TRUE(a.objects()[i].spec.pose.isApprox(b.objects()[i].spec.pose, 0)) << name;
      EXPECT_EQ(a.objects()[i].spec.mass_kg, b.objects()[i].spec.mass_kg);
    }
    EXPECT_EQ(a.instruction(), b.instruction());
    EXPECT_EQ(a.goal(), b.goal());
    // Another seed moves the free objects.
    bool moved = false;
    for (size_t i = 0; i < std::min(a.objects().size(), c.objects().size()); ++i)
      if (a.objects()[i].role != TaskObject::Role::kFixture)
        moved |= (a.objects()[i].spec.pose.translation() - c.objects()[i].spec.pose.translation()).norm() > 1e-3;
    EXPECT_TRUE(moved) << name;
  }
}

TEST(Task, ObjectsAreInTheirRegionsApartAndGraspable) {
  for (const char* name : kSettings) {
    const ScenarioSpec spec = Setting(name);
    for (uint64_t seed = 0; seed < 20; ++seed) {
      Task task(spec, seed);
      std::vector<Aabb> boxes;
      for (const TaskObject& o : task.objects()) boxes.push_back(SpecAabb(o.spec));
      for (size_t i = 0; i < task.objects().size(); ++i) {
        const TaskObject& o = task.objects()[i];
        if (o.role == TaskObject::Role::kFixture) continue;
        // The pads open 8 cm: the object's width along one of its horizontal axes must be
        // well below that.
        const Aabb local = ShapeAabb(o.spec.geometry, Eigen::Isometry3d::Identity());
        double across = 1e9;
        for (int axis = 0; axis < 3; ++axis)
          if (std::abs(o.spec.pose.linear().col(axis).z()) < 0.1) across = std::min(across, local.size()[axis]);
        EXPECT_LE(across, 0.07) << o.spec.name;
        if (o.role == TaskObject::Role::kFrog) continue;
        const RegionSpec* r = spec.Region(o.region);
        ASSERT_NE(r, nullptr) << o.spec.name;
        EXPECT_GE(boxes[i].min.x(), r->centre_m.x() - r->size_m.x() / 2 - 1e-9) << name << " " << o.spec.name;
        EXPECT_LE(boxes[i].max.x(), r->centre_m.x() + r->size_m.x() / 2 + 1e-9) << name << " " << o.spec.name;
        EXPECT_GE(boxes[i].min.y(), r->centre_m.y() - r->size_m.y() / 2 - 1e-9) << name << " " << o.spec.name;
        EXPECT_LE(boxes[i].max.y(), r->centre_m.y() + r->size_m.y() / 2 + 1e-9) << name << " " << o.spec.name;
        EXPECT_NEAR(boxes[i].min.z(), 0.0, 0.001) << "resting on the table";
        const Eigen::Vector2d xy = o.spec.pose.translation().head<2>();
        EXPECT_TRUE(xy.x() >= 0.3 && xy.x() <= 0.7 && std::abs(xy.y()) <= 0.3) << "within reach: " << o.spec.name;
        for (size_t j = 0; j < task.objects().size(); ++j) {
          if (j == i || task.objects()[j].role == TaskObject::Role::kFrog) continue;
          const bool apart_x =
              boxes[i].max.x() + 0.03 - 1e-9 <= boxes[j].min.x() || boxes[j].max.x() + 0.03 - 1e-9 <= boxes[i].min.x();
          const bool apart_y =
              boxes[i].max.y() + 0.03 - 1e-9 <= boxes[j].min.y() || boxes[j].max.y() + 0.03 - 1e-9 <= boxes[i].min.y();
          const bool apart_z = boxes[i].max.z() <= boxes[j].min.z() || boxes[j].max.z() <= boxes[i].min.z();
          EXPECT_TRUE(apart_x || apart_y || apart_z) << name << " seed " << seed << ": " << o.spec.name << " and "
                                                     << task.objects()[j].spec.name << " overlap";
        }
      }
    }
  }
}

TEST(Task, StackingOrdersAndGoals) {
  const ScenarioSpec seen = Setting("ss_seen");
  Task t(seen, 5);
  EXPECT_EQ(t.stacking_order(), (std::vector<std::string>{"red_block", "yellow_block", "blue_block"}));
  EXPECT_EQ(t.instruction(), "stack the blocks from bottom to top: red block, yellow block, blue block");
  ASSERT_GE(t.goal().size(), 2u);
  EXPECT_EQ(t.goal()[0], (relations::Triplet{"yellow_block", "on", "red_block"}));
  EXPECT_EQ(t.goal()[1], (relations::Triplet{"blue_block", "on", "yellow_block"}));
  EXPECT_EQ(t.goal().size(), 5u) << "two on, three not_grasped";
  std::set<std::vector<std::string>> orders;
  const ScenarioSpec unseen = Setting("ss_unseen");
  for (uint64_t seed = 0; seed < 40; ++seed) {
    Task u(unseen, seed);
    EXPECT_NE(u.stacking_order(), t.stacking_order());
    orders.insert(u.stacking_order());
  }
  EXPECT_EQ(orders.size(), 5u) << "all the other orders are drawn";
}

TEST(Task, StackedInTheDrawnOrderTheGoalHolds) {
  const ScenarioSpec spec = Setting("ss_unseen");
  Task task(spec, 11);
  EpisodeWorld ew(&task);
  const std::vector<std::string>& order = task.stacking_order();
  for (size_t i = 0; i < order.size(); ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() << 0.5, 0.0, 0.0225 + 0.045 * i + 0.001 * i;
    ew.world.SetObjectPose(ew.world.ObjectIndex(order[i]), pose);
  }
  ew.Simulate(1.5);
  EXPECT_TRUE(task.GoalHolds(ew.world.SceneSnapshot()));
  // In the reverse order it does not.
  for (size_t i = 0; i < order.size(); ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() << 0.5, 0.0, 0.0225 + 0.046 * (order.size() - 1 - i);
    ew.world.SetObjectPose(ew.world.ObjectIndex(order[i]), pose);
  }
  ew.Simulate(1.5);
  EXPECT_FALSE(task.GoalHolds(ew.world.SceneSnapshot()));
}

TEST(Task, PickAndPlaceSpecificationsAndSubstitutes) {
  std::set<std::string> drawn;
  const ScenarioSpec seen = Setting("dpp_seen");
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Task t(seen, seed);
    drawn.insert(t.specification());
    if (t.specification() == "vegetables") {
      EXPECT_EQ(t.instruction(), "put the bitter melon into the blue box and the potato into the green box");
      EXPECT_EQ(t.goal()[0], (relations::Triplet{"bitter_melon", "in", "blue_box"}));
      EXPECT_EQ(t.goal()[1], (relations::Triplet{"potato", "in", "green_box"}));
    } else {
      EXPECT_EQ(t.targets(), (std::vector<std::string>{"yellow_cube", "red_cube", "pink_cube"}));
      for (size_t i = 0; i < 3; ++i) EXPECT_EQ(t.goal()[i].object, "green_box");
    }
  }
  EXPECT_EQ(drawn.size(), 2u);
  const ScenarioSpec unseen = Setting("dpp_unseen");
  std::set<std::string> substitutes;
  for (uint64_t seed = 0; seed < 30; ++seed) {
    Task t(unseen, seed);
    std::set<std::string> present;
    for (const TaskObject& o : t.objects()) present.insert(o.spec.name);
    EXPECT_EQ(present.count("bitter_melon"), 0u);
    const size_t stand_ins = present.count("corn") + present.count("red_tomato");
    if (t.specification() == "vegetables") {
      EXPECT_EQ(stand_ins, 1u);
      substitutes.insert(t.targets()[0]);
    } else {
      EXPECT_EQ(stand_ins, 0u);
    }
  }
  EXPECT_EQ(substitutes, (std::set<std::string>{"corn", "red_tomato"}));
}

TEST(Task, PlacedInTheirBoxesTheGoalHolds) {
  const ScenarioSpec spec = Setting("dpp_unseen");
  for (uint64_t seed = 0; seed < 4; ++seed) {
    Task task(spec, seed);
    EpisodeWorld ew(&task);
    int k = 0;
    for (const relations::Triplet& c : task.goal()) {
      if (c.relation != "in") continue;
      const Eigen::Isometry3d interior = InteriorPose(ew.world.SceneSnapshot(), task.relation_scene().Get(c.object));
      const int o = ew.world.ObjectIndex(c.subject);
      Eigen::Isometry3d pose = ew.world.ObjectPose(o);
      const double lift = -ObjectAabb(ew.world.SceneSnapshot().object(o)).min.z() + pose.translation().z();
      pose.translation() =
          interior.translation() + Eigen::Vector3d(0.05 * (k % 2) - 0.025, 0.05 * (k / 2) - 0.025, lift + 0.005);
      ew.world.SetObjectPose(o, pose);
      ++k;
    }
    ew.Simulate(2.0);
    EXPECT_TRUE(task.GoalHolds(ew.world.SceneSnapshot())) << "seed " << seed << " " << task.specification();
  }
}

TEST(Task, EveryDsbEpisodeIsSolvable) {
  for (const char* name : {"dsb_seen", "dsb_perturbed"}) {
    const ScenarioSpec spec = Setting(name);
    for (int episode = 0; episode < 50; ++episode) {
      Task task(spec, spec.EpisodeSeed(episode));
      const BalanceInfo* b = task.balance();
      ASSERT_NE(b, nullptr);
      int frogs = 0;
      for (const TaskObject& o : task.objects()) frogs += o.role == TaskObject::Role::kFrog;
      std::vector<double> masses;
      for (const auto& w : b->weights) masses.push_back(w.second);
      EXPECT_TRUE(BalancingSubset(spec.balance, frogs * b->frog_mass_kg, masses, 0.02).has_value());
      EXPECT_FALSE(b->balancing_subset.empty()) << "the frogs need weights";
      // Distinct masses, so that the weights differ as the task says.
      EXPECT_NE(masses[0], masses[1]);
      EXPECT_NE(masses[1], masses[2]);
    }
  }
}

TEST(Task, TheBalancingWeightsLevelTheScaleInTheSimulation) {
  const ScenarioSpec spec = Setting("dsb_seen");
  for (int episode = 0; episode < 4; ++episode) {
    Task task(spec, spec.EpisodeSeed(episode));
    EpisodeWorld ew(&task);
    ew.Simulate(3.0);
    EXPECT_EQ(CurrentRelation(ew.world.SceneSnapshot(), task.relation_scene(), "left_pan", "right_pan"), "lower");
    EXPECT_EQ(CurrentRelation(ew.world.SceneSnapshot(), task.relation_scene(), "right_pan", "left_pan"), "higher");
    // The balancing weights side by side across the right tray's middle.
    const Eigen::Isometry3d pan = InteriorPose(ew.world.SceneSnapshot(), task.relation_scene().Get("right_pan"));
    const std::vector<std::string>& subset = task.balance()->balancing_subset;
    for (size_t k = 0; k < subset.size(); ++k) {
      Eigen::Isometry3d pose = pan;
      pose.translation() += pan.linear() * Eigen::Vector3d((k - (subset.size() - 1) / 2.0) * 0.05, 0, 0.021);
      ew.world.SetObjectPose(ew.world.ObjectIndex(subset[k]), pose);
    }
    ew.Simulate(3.5);
    EXPECT_TRUE(task.GoalHolds(ew.world.SceneSnapshot()))
        << "seed " << task.seed() << " angle " << ew.world.HingeAngle(ew.world.ObjectIndex("scale_beam"));
    for (const std::string& w : subset)
      EXPECT_TRUE(Holds(ew.world.SceneSnapshot(), task.relation_scene(), {w, "in", "right_pan"}));
    // Every weight in the right tray: too heavy, unless that is the balancing set.
    if (subset.size() < 3) {
      std::vector<std::string> all;
      for (const auto& w : task.balance()->weights) all.push_back(w.first);
      for (size_t k = 0; k < all.size(); ++k) {
        Eigen::Isometry3d pose = InteriorPose(ew.world.SceneSnapshot(), task.relation_scene().Get("right_pan"));
        pose.translation() += pose.linear() * Eigen::Vector3d((k - 1.0) * 0.05, 0, 0.021);
        ew.world.SetObjectPose(ew.world.ObjectIndex(all[k]), pose);
      }
      ew.Simulate(3.5);
      EXPECT_EQ(CurrentRelation(ew.world.SceneSnapshot(), task.relation_scene(), "left_pan", "right_pan"), "higher");
    }
  }
}

TEST(Task, BuildNeedsAFreshWorldAndRunsOnce) {
  const ScenarioSpec spec = Setting("ss_seen");
  Task task(spec, 1);
  EpisodeWorld ew(&task);
  EXPECT_THROW(task.Build(&ew.world), std::logic_error);
  Task other(spec, 2);
  EXPECT_THROW(other.Build(&ew.world), std::invalid_argument);
  EXPECT_EQ(task.scene().cameras.front().width, 128);
  EXPECT_TRUE(task.scene().objects.empty());
}

}  // namespace
}  // namespace tts::scenarios
