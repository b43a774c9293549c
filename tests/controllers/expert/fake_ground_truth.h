#pragma once
// A GroundTruth without a simulator for the expert's unit tests: objects, goal and relations
// as the test sets them; the arm collides when any point sampled along its links (joint
// origins, the TCP and points between them) lies inside one of a few axis-aligned boxes.

#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/expert/arm_model.h"
#include "controllers/ground_truth.h"

namespace tts::controllers::expert {

class FakeGroundTruth final : public GroundTruth {
 public:
  struct Obstacle {
    Eigen::Vector3d min, max;
  };
  // `arm` may be null for tests that make no collision query.
  explicit FakeGroundTruth(const ArmModel* arm = nullptr) : arm_(arm) {}
  std::vector<Obstacle> obstacles;
  std::vector<ObjectTruth> objects;
  std::vector<Triplet> goal, relations;
  mutable int queries = 0;

  Eigen::Isometry3d world_T_base() const override { return Eigen::Isometry3d::Identity(); }
  std::vector<ObjectTruth> Objects() const override { return objects; }
  ObjectTruth Object(const std::string& name) const override {
    for (const ObjectTruth& o : objects)
      if (o.name == name) return o;
    throw std::out_of_range(name);
  }
  std::vector<Triplet> Goal() const override { return goal; }
  std::vector<Triplet> Relations() const override { return relations; }
  bool ArmCollisionFree(const Eigen::Matrix<double, 7, 1>& q, const std::vector<std::string>&) const override {
    ++queries;
    for (const Eigen::Vector3d& p : Points(q))
      for (const Obstacle& o : obstacles)
        if ((p.array() > o.min.array()).all() && (p.array() < o.max.array()).all()) return false;
    return true;
  }

  // Points along the arm from the elbow (joint 4) to the TCP, every ~2 cm.
  std::vector<Eigen::Vector3d> Points(const Vector7d& q) const {
    std::vector<Eigen::Isometry3d> frames;
    arm_->chain().JointFrames(q, &frames);
    std::vector<Eigen::Vector3d> anchors;
    for (std::size_t i = 3; i < frames.size(); ++i) anchors.push_back(frames[i].translation());
    anchors.push_back(arm_->FK(q).translation());
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = 0; i + 1 < anchors.size(); ++i)
      for (int k = 0; k <= 10; ++k) points.push_back(anchors[i] + (anchors[i + 1] - anchors[i]) * (k / 10.0));
    return points;
  }

 private:
  const ArmModel* arm_;
};

}  // namespace tts::controllers::expert
