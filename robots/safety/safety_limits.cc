#include "robots/safety/safety_limits.h"

#include "common/config/data_path.h"
#include "common/config/yaml_config.h"

namespace tts::robots {
namespace {

using config::ConfigNode;

double Positive(const ConfigNode& node) {
  const double v = node.AsDouble();
  if (v <= 0) node.Fail("a positive number");
  return v;
}

double NonNegative(const ConfigNode& node) {
  const double v = node.AsDouble();
  if (v < 0) node.Fail("a number >= 0");
  return v;
}

Vector7d PositiveVector(const ConfigNode& node) {
  const Vector7d v = node.AsVector<7>();
  if ((v.array() <= 0).any()) node.Fail("7 positive numbers");
  return v;
}

}  // namespace

SafetyLimits LoadSafetyLimits(const std::string& path) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  root.RequireOnlyKeys({"joints", "tcp", "watchdog"});
  SafetyLimits l;
  const ConfigNode joints = root["joints"];
  joints.RequireOnlyKeys({"lower", "upper", "margin", "velocity", "acceleration", "jerk"});
  l.q_lower = joints["lower"].AsVector<7>();
  l.q_upper = joints["upper"].AsVector<7>();
  l.q_margin_rad = NonNegative(joints["margin"]);
  if ((l.SafeLower().array() >= l.SafeUpper().array()).any())
    joints["upper"].Fail("each upper bound above its lower bound by more than twice the margin");
  l.max_velocity = PositiveVector(joints["velocity"]);
  l.max_acceleration = PositiveVector(joints["acceleration"]);
  l.max_jerk = PositiveVector(joints["jerk"]);

  const ConfigNode tcp = root["tcp"];
  tcp.RequireOnlyKeys(
      {"workspace_min", "workspace_max", "table_z", "table_clearance", "max_speed", "max_jump", "max_jump_rotation"});
  l.workspace_min = tcp["workspace_min"].AsVector<3>();
  l.workspace_max = tcp["workspace_max"].AsVector<3>();
  if ((l.workspace_min.array() >= l.workspace_max.array()).any())
    tcp["workspace_max"].Fail("each coordinate above workspace_min's");
  l.table_z_m = tcp["table_z"].AsDouble();
  l.table_clearance_m = NonNegative(tcp["table_clearance"]);
  if (l.table_z_m + l.table_clearance_m >= l.workspace_max.z())
    tcp["table_z"].Fail("table_z + table_clearance below workspace_max's z");
  l.max_tcp_speed_mps = Positive(tcp["max_speed"]);
  l.max_jump_m = Positive(tcp["max_jump"]);
  l.max_jump_rad = Positive(tcp["max_jump_rotation"]);

  const ConfigNode watchdog = root["watchdog"];
  watchdog.RequireOnlyKeys({"missed_periods"});
  l.watchdog_missed_periods = watchdog["missed_periods"].AsInt();
  if (l.watchdog_missed_periods < 1) watchdog["missed_periods"].Fail("an integer >= 1");
  return l;
}

SafetyLimits PandaSafetyLimits() {
  return LoadSafetyLimits(config::ResolveDataPath("robots/safety/panda_safety.yaml"));
}

}  // namespace tts::robots
