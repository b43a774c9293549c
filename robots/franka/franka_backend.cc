#include "robots/franka/franka_backend.h"

#include <chrono>
#include <stdexcept>

#include <franka/exception.h>
#include <franka/robot.h>

namespace tts::robots {
namespace {

Vector7d ToVector(const std::array<double, 7>& a) { return Eigen::Map<const Vector7d>(a.data()); }

std::array<double, 7> ToArray(const Vector7d& v) {
  std::array<double, 7> a{};
  Eigen::Map<Vector7d>(a.data()) = v;
  return a;
}

}  // namespace

FrankaBackend::FrankaBackend(const FrankaBackendOptions& options, InverseKinematics ik, const SafetyLimits& limits)
    : options_(options),
      ik_(std::move(ik)),
      lower_(limits.SafeLower()),
      upper_(limits.SafeUpper()),
      limiter_({limits.max_velocity, limits.max_acceleration, limits.max_jerk}) {
  try {
    robot_ =
        std::make_unique<franka::Robot>(options_.robot_ip, options_.enforce_realtime ? franka::RealtimeConfig::kEnforce
                                                                                     : franka::RealtimeConfig::kIgnore);
    const franka::RobotState s = robot_->readOnce();
    goal_ = ToVector(s.q);
    state_.q = goal_;
    state_.base_T_tcp = ik_.chain().FK(goal_);
  } catch (const franka::Exception& e) {
    throw std::runtime_error("franka backend: cannot connect to the robot at " + options_.robot_ip + ": " + e.what());
  }
  running_ = true;
  thread_ = std::thread([this] { ControlLoop(); });
}

FrankaBackend::~FrankaBackend() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finish_ = true;
    goal_ = limiter_.q();  // brake where it is
  }
  if (thread_.joinable()) thread_.join();
}

void FrankaBackend::ControlLoop() {
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      robot_->control(
          [this](const franka::RobotState& s, franka::Duration period) -> franka::JointPositions {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!started_) {
              // Start at the measured command with zero velocity and acceleration.
              limiter_.Reset(ToVector(s.q_d));
              started_ = true;
            } else if (period.toSec() > 0) {
              limiter_.Step(goal_, period.toSec());
            }
            state_.time_s += period.toSec();
            state_.q = ToVector(s.q);
            state_.dq = ToVector(s.dq);
            state_.base_T_tcp = ik_.chain().FK(state_.q);
            franka::JointPositions out(ToArray(limiter_.q()));
            if (finish_ && limiter_.AtRest(goal_, 1e-6)) return franka::MotionFinished(out);
            return out;
          },
          franka::ControllerMode::kJointImpedance, options_.libfranka_rate_limit, options_.libfranka_cutoff_hz);
      break;  // finished on request
    } catch (const franka::Exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
      started_ = false;
      if (!options_.automatic_error_recovery || attempt > 0 || finish_) break;
    }
    try {
      robot_->automaticErrorRecovery();
      std::lock_guard<std::mutex> lock(mutex_);
      goal_ = ToVector(robot_->readOnce().q);
      error_.clear();
    } catch (const franka::Exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ += std::string("; recovery failed: ") + e.what();
      break;
    }
  }
  running_ = false;
}

RobotState FrankaBackend::ReadState() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

void FrankaBackend::CommandJoints(const Vector7d& q_target) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!finish_) goal_ = q_target.cwiseMax(lower_).cwiseMin(upper_);
}

bool FrankaBackend::CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) {
  Vector7d seed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seed = goal_;
  }
  const IkResult r = ik_.Solve(base_T_tcp_target, Eigen::VectorXd(seed), /*seed=*/0);
  if (!r.success) return false;
  CommandJoints(r.q);
  return true;
}

void FrankaBackend::GripperMove(double, double) {
  throw std::logic_error("franka backend: the gripper (franka::Gripper) is not implemented yet");
}
void FrankaBackend::GripperGrasp(double, double, double, double, double) {
  throw std::logic_error("franka backend: the gripper (franka::Gripper) is not implemented yet");
}
void FrankaBackend::GripperStop() {
  throw std::logic_error("franka backend: the gripper (franka::Gripper) is not implemented yet");
}

std::string FrankaBackend::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

bool FrankaBackend::Settled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return started_ && limiter_.AtRest(goal_, 1e-6);
}

}  // namespace tts::robots
