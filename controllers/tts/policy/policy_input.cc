#include "controllers/tts/policy/policy_input.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/relations/vocabulary.h"
#include "common/vision/point_seeds.h"
#include "controllers/tts/perception/object_estimate.h"
#include "controllers/tts/relation/ltp_input.h"

namespace tts::policy {
namespace {

static_assert(kGeometrySize == relation::kGeometrySize, "the policy reads the LTP's geometry");

int NumRelations() { return static_cast<int>(relations::Vocabulary().size()); }

const perception::InstanceView* Find(const std::vector<perception::InstanceView>& instances, const std::string& label) {
  for (const auto& inst : instances)
    if (inst.label == label) return &inst;
  return nullptr;
}

// y's estimate for the object token: with `third_person` from views[0] alone when that view
// sees y, else from all views (PolicyNetworkConfig::y_estimate).
perception::ObjectEstimate EstimateY(const std::vector<robots::CameraFrame>& views,
                                     const std::vector<std::vector<perception::InstanceView>>& instances,
                                     const std::string& label, bool third_person) {
  if (third_person && !views.empty() && !instances.empty()) {
    const perception::ObjectEstimate e = perception::EstimateObject({views[0]}, {instances[0]}, label);
    if (e.seen) return e;
  }
  return perception::EstimateObject(views, instances, label);
}

}  // namespace

int SubgoalSize() { return 2 * kNumViews * kGeometrySize + 2 * 3 + 2 + 2 * NumRelations(); }

std::array<float, 6> RotationTo6d(const Eigen::Matrix3d& R) {
  return {static_cast<float>(R(0, 0)), static_cast<float>(R(1, 0)), static_cast<float>(R(2, 0)),
          static_cast<float>(R(0, 1)), static_cast<float>(R(1, 1)), static_cast<float>(R(2, 1))};
}

Eigen::Matrix3d RotationFrom6d(const float* r6) {
  Eigen::Vector3d a(r6[0], r6[1], r6[2]), b(r6[3], r6[4], r6[5]);
  if (a.norm() < 1e-6) return Eigen::Matrix3d::Identity();
  a.normalize();
  b -= a.dot(b) * a;
  if (b.norm() < 1e-6) return Eigen::Matrix3d::Identity();
  b.normalize();
  Eigen::Matrix3d R;
  R.col(0) = a;
  R.col(1) = b;
  R.col(2) = a.cross(b);
  return R;
}

std::vector<float> ProprioOf(const robots::RobotState& robot) {
  std::vector<float> p;
  p.reserve(kProprioSize);
  const Eigen::Vector3d t = robot.base_T_tcp.translation();
  for (int i = 0; i < 3; ++i) p.push_back(static_cast<float>(kPositionScale * t[i]));
  for (float r : RotationTo6d(robot.base_T_tcp.rotation())) p.push_back(r);
  p.push_back(static_cast<float>(kPositionScale * robot.gripper_width_m));
  for (int i = 0; i < 7; ++i) p.push_back(static_cast<float>(robot.q[i]));
  return p;
}

double TcpYaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

Eigen::Matrix3d TopDownRotation(double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void EncodeAction(const Eigen::Isometry3d& tcp_now, const PolicyAction& target, float* out, bool relative_rotation) {
  const Eigen::Vector3d d = target.base_T_tcp_target.translation() - tcp_now.translation();
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(kPositionScale * d[i]);
  Eigen::Matrix3d R = relative_rotation ? Eigen::Matrix3d(tcp_now.rotation().transpose() * target.base_T_tcp_target.rotation())
                                        : Eigen::Matrix3d(target.base_T_tcp_target.rotation());
  // The hand is symmetric about its z axis: of a relative turn and the same turned by half a
  // revolution (the same grasp), the smaller (else the expert's choice between the two, made
  // for the place it goes to, leaves two labels for one view).
  if (relative_rotation && std::abs(TcpYaw(R)) > M_PI / 2)
    R = R * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto r6 = RotationTo6d(R);
  std::copy(r6.begin(), r6.end(), out + 3);
  out[9] = static_cast<float>(kPositionScale * target.gripper_width_m);
}

PolicyAction DecodeAction(const Eigen::Isometry3d& tcp_now, const float* out, bool relative_rotation) {
  PolicyAction a;
  a.base_T_tcp_target.linear() =
      relative_rotation ? Eigen::Matrix3d(tcp_now.rotation() * RotationFrom6d(out + 3)) : RotationFrom6d(out + 3);
  a.base_T_tcp_target.translation() =
      tcp_now.translation() + Eigen::Vector3d(out[0], out[1], out[2]) / kPositionScale;
  a.gripper_width_m = std::max(0.0, out[9] / kPositionScale);
  return a;
}

void SubgoalMasks(const robots::CameraFrame& frame, const std::vector<perception::InstanceView>& instances,
                  const SubgoalSpec& subgoal, perception::Mask* mask_x, perception::Mask* mask_y) {
  const int W = frame.rgb.width, H = frame.rgb.height;
  for (auto [label, mask] : {std::pair{&subgoal.subject, mask_x}, std::pair{&subgoal.object, mask_y}}) {
    const perception::InstanceView* inst = Find(instances, *label);
    if (inst && inst->mask.width == W && inst->mask.height == H) {
      *mask = inst->mask;
    } else {
      *mask = perception::Mask(W, H);
    }
  }
}

track::TrackViewInput SeedTrackView(const robots::CameraFrame& frame, const perception::Mask& mask_x,
                                    const perception::Mask& mask_y, int points) {
  const int per = points / 2;
  track::TrackViewInput in;
  in.rgb = frame.rgb.data;
  in.mask_x = mask_x.data;
  in.mask_y = mask_y.data;
  in.uv.assign(2 * static_cast<size_t>(points), 0.0f);
  in.role.assign(points, 0);
  in.present.assign(points, 0);
  for (int q = per; q < points; ++q) in.role[q] = 1;
  int next[2] = {0, per};
  for (const vision::SeedPoint& s : vision::SeedPoints(mask_x, mask_y, per)) {
    const int q = next[s.instance]++;
    in.uv[2 * q] = s.u;
    in.uv[2 * q + 1] = s.v;
    in.present[q] = 1;
  }
  return in;
}

PolicyInput BuildPolicyInput(const std::vector<robots::CameraFrame>& views,
                             const std::vector<std::vector<perception::InstanceView>>& instances,
                             const robots::RobotState& robot, const SubgoalSpec& subgoal, int image_px,
                             const track::TrackInput* track_in, const track::TrackOutput* track_out,
                             bool object_estimates, bool y_third_person) {
  if (views.size() != kNumViews || instances.size() != kNumViews)
    throw std::invalid_argument("policy input: expected " + std::to_string(kNumViews) + " views, got " +
                                std::to_string(views.size()));
  if ((track_in == nullptr) != (track_out == nullptr))
    throw std::invalid_argument("policy input: a track prior needs both the track input and its prediction");
  PolicyInput in;
  in.image_px = image_px;
  const size_t plane = static_cast<size_t>(image_px) * image_px;
  in.images.assign(kNumViews * plane * kImageChannels, 0);
  std::vector<std::vector<perception::InstanceView>> xy(kNumViews);
  for (int k = 0; k < kNumViews; ++k) {
    const robots::CameraFrame& f = views[k];
    if (f.rgb.width != image_px || f.rgb.height != image_px)
      throw std::invalid_argument("policy input: view " + f.name + " is " + std::to_string(f.rgb.width) + "x" +
                                  std::to_string(f.rgb.height) + ", the policy takes " + std::to_string(image_px) +
                                  "x" + std::to_string(image_px));
    perception::Mask mx, my;
    SubgoalMasks(f, instances[k], subgoal, &mx, &my);
    uint8_t* dst = &in.images[k * plane * kImageChannels];
    for (size_t i = 0; i < plane; ++i) {
      for (int c = 0; c < 3; ++c) dst[i * kImageChannels + c] = f.rgb.data[i * 3 + c];
      dst[i * kImageChannels + 3] = mx.data[i] ? 255 : 0;
      dst[i * kImageChannels + 4] = my.data[i] ? 255 : 0;
    }
    for (const auto& inst : instances[k])
      if (inst.label == subgoal.subject || inst.label == subgoal.object) xy[k].push_back(inst);
  }
  in.proprio = ProprioOf(robot);

  // Geometry of x and y: the LTP's featurizer over just those two (tokens sorted by label).
  relation::LtpFeatureConfig features;
  features.crop_px = 4;  // the crops are not used
  const relation::LtpInput ltp = relation::BuildLtpInput(views, xy, robot.gripper_width_m, features);
  in.subgoal.assign(SubgoalSize(), 0.0f);
  float* s = in.subgoal.data();
  const Eigen::Vector3d tcp = robot.base_T_tcp.translation();
  int o = 0;
  for (const std::string* label : {&subgoal.subject, &subgoal.object}) {
    const int token = ltp.index_of(*label);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    int seen = 0;
    for (int k = 0; k < kNumViews; ++k) {
      if (token >= 0) {
        const float* g = &ltp.geometry[(token * kNumViews + k) * kGeometrySize];
        std::copy(g, g + kGeometrySize, s + o);
        if (g[0] > 0 && (g[10] != 0 || g[11] != 0 || g[12] != 0)) {
          centroid += Eigen::Vector3d(g[10], g[11], g[12]);
          ++seen;
        }
      }
      o += kGeometrySize;
    }
    const int rel = kSubgoalRelativeOffset + (label == &subgoal.subject ? 0 : 3);
    const int vis = kSubgoalRelativeOffset + 6 + (label == &subgoal.subject ? 0 : 1);
    if (seen > 0) {
      const Eigen::Vector3d d = centroid / seen - tcp;
      for (int i = 0; i < 3; ++i) s[rel + i] = static_cast<float>(kPositionScale * d[i]);
      s[vis] = 1.0f;
    }
  }
  // Where x and y are and how they are turned (perception/object_estimate.h), relative to the TCP.
  if (object_estimates) in.objects.assign(2 * kObjectFeatures, 0.0f);
  const double tcp_yaw = TcpYaw(robot.base_T_tcp.rotation());
  for (int i = 0; i < (object_estimates ? 2 : 0); ++i) {
    const perception::ObjectEstimate& e = in.estimates[i] =
        i == 0 ? perception::EstimateObject(views, instances, subgoal.subject)
               : EstimateY(views, instances, subgoal.object, y_third_person);
    if (!e.seen) continue;
    float* f = &in.objects[static_cast<size_t>(i) * kObjectFeatures];
    const Eigen::Vector3d d = e.top_centre - tcp;
    f[0] = 1.0f;
    for (int k = 0; k < 3; ++k) f[1 + k] = static_cast<float>(kPositionScale * d[k]);
    f[4] = static_cast<float>(kPositionScale * e.top_centre.z());
    f[5] = static_cast<float>(kPositionScale * e.top_radius_m);
    f[6] = static_cast<float>(perception::FoldAngle(e.yaw4_rad - tcp_yaw, M_PI / 2));
    f[7] = static_cast<float>(e.strength4);
    f[8] = static_cast<float>(perception::FoldAngle(e.yaw2_rad - tcp_yaw, M_PI));
    f[9] = static_cast<float>(e.strength2);
  }
  const int base = kSubgoalRelativeOffset + 8;
  s[base + subgoal.relation_from] = 1.0f;
  s[base + NumRelations() + subgoal.relation_to] = 1.0f;

  if (track_in && track_out) {
    const int Q = track_in->views[0].points(), H = track_out->views[0].horizon;
    in.track.assign(static_cast<size_t>(kNumViews) * Q * H * kTrackChannels, 0.0f);
    for (int k = 0; k < kNumViews; ++k) {
      const auto& vi = track_in->views[k];
      const auto& vo = track_out->views[k];
      if (vi.points() != Q || vo.points != Q || vo.horizon != H)
        throw std::invalid_argument("policy input: the track prior's views differ in points or horizon");
      for (int q = 0; q < Q; ++q) {
        if (!vi.present[q]) continue;
        for (int h = 0; h < H; ++h) {
          const size_t src = static_cast<size_t>(q) * H + h;
          float* d = &in.track[((static_cast<size_t>(k) * Q + q) * H + h) * kTrackChannels];
          d[0] = static_cast<float>((vo.uv[2 * src] - vi.uv[2 * q]) / kTrackScalePx);
          d[1] = static_cast<float>((vo.uv[2 * src + 1] - vi.uv[2 * q + 1]) / kTrackScalePx);
          d[2] = vo.visible[src];
        }
      }
    }
  }
  return in;
}

}  // namespace tts::policy
