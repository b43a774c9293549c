#pragma once
// Streams the expert's motion primitives as Actions, one per control step: a move is a list
// of TCP targets (base frame), one per step, followed by a settle until the arm has arrived;
// a gripper primitive sets the commanded width (below the opening: grasp with force) and
// waits for the gripper to finish; a wait holds. The commanded gripper width persists across
// primitives, so a grasp holds until a primitive opens it.

#include <deque>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "controllers/controller.h"

namespace tts::controllers::expert {

struct Primitive {
  enum class Kind { kMove, kGripper, kWait };
  Kind kind = Kind::kWait;
  std::string name;
  std::vector<Eigen::Isometry3d> tcp_targets;  // kMove, base_T_tcp per control step
  double gripper_width_m = 0.08;               // kGripper
  double grasp_force_n = 40.0;                 // kGripper
  double duration_s = 0.0;                     // kWait; kGripper: time held after it finished
  double timeout_s = 3.0;                      // settle (kMove) or gripper (kGripper) limit

  static Primitive Move(std::string name, std::vector<Eigen::Isometry3d> targets);
  static Primitive Gripper(std::string name, double width_m, double force_n, double hold_s = 0.0);
  static Primitive Wait(std::string name, double seconds);
};

struct ExecutorOptions {
  double control_period_s = 1.0 / 15;
  double settle_position_m = 0.004;
  double settle_rotation_rad = 0.03;
  double settle_joint_speed_rps = 0.05;
};

class PrimitiveExecutor final {
 public:
  explicit PrimitiveExecutor(ExecutorOptions options = {}) : options_(options) {}

  // Forgets all primitives; the arm holds `hold` (base_T_tcp) and the gripper its command.
  void Reset(const Eigen::Isometry3d& hold, double gripper_width_m);
  void Push(Primitive primitive);
  void Clear();  // drops the queue; the current arm target is kept
  bool idle() const { return queue_.empty(); }
  // Name of the primitive being executed ("" when idle).
  std::string current() const { return queue_.empty() ? std::string() : queue_.front().name; }

  // The action of this control step.
  Action Step(const robots::RobotState& state);

  const Eigen::Isometry3d& arm_target() const { return target_; }
  double gripper_width() const { return width_; }

 private:
  bool Advance(const robots::RobotState& state);  // true: the front primitive is done

  ExecutorOptions options_;
  std::deque<Primitive> queue_;
  std::size_t index_ = 0;   // next target of a move
  double elapsed_s_ = 0.0;  // in the front primitive (after its motion, for moves)
  bool started_ = false;
  bool gripper_done_ = false;
  double gripper_done_at_ = 0.0;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();
  double width_ = 0.08;
  double force_ = 40.0;
};

}  // namespace tts::controllers::expert
