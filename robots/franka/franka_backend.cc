#include "robots/franka/franka_backend.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <franka/exception.h>
#include <franka/gripper.h>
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
  if (options_.gripper) {
    try {
      gripper_ = std::make_unique<franka::Gripper>(options_.robot_ip);
      const franka::GripperState g = gripper_->readOnce();
      gripper_width_m_ = g.width;
      gripper_grasped_ = g.is_grasped;
    } catch (const franka::Exception& e) {
      throw std::runtime_error("franka backend: cannot connect to the gripper at " + options_.robot_ip +
                               " (options: gripper=false for an arm without a Franka Hand): " + e.what());
    }
    gripper_worker_ = std::thread([this] { GripperWorker(); });
    gripper_stopper_ = std::thread([this] { GripperStopper(); });
    gripper_reader_ = std::thread([this] { GripperReader(); });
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
  {
    // A running move or grasp ends by itself (a grasp keeps holding on the gripper's side).
    std::lock_guard<std::mutex> lock(gripper_mutex_);
    gripper_quit_ = true;
    gripper_pending_.reset();
  }
  gripper_cv_.notify_all();
  for (std::thread* t : {&gripper_worker_, &gripper_stopper_, &gripper_reader_})
    if (t->joinable()) t->join();
}

void FrankaBackend::StartGripper(const GripperOp& op) {
  if (!gripper_) throw std::logic_error("franka backend: no gripper (connected with gripper=false)");
  std::lock_guard<std::mutex> lock(gripper_mutex_);
  gripper_pending_ = op;
  if (gripper_running_) gripper_stop_wanted_ = gripper_op_stopped_ = true;  // the latest command wins
  gripper_cv_.notify_all();
}

void FrankaBackend::GripperWorker() {
  std::unique_lock<std::mutex> lock(gripper_mutex_);
  while (true) {
    // Not while a stop is wanted or under way: it would stop the next operation instead.
    gripper_cv_.wait(
        lock, [this] { return gripper_quit_ || (gripper_pending_ && !gripper_stop_wanted_ && !gripper_stopping_); });
    if (gripper_quit_) return;
    const GripperOp op = *gripper_pending_;
    gripper_pending_.reset();
    gripper_running_ = true;
    gripper_op_stopped_ = false;
    lock.unlock();
    std::string failure;
    try {
      if (op.grasp)
        gripper_->grasp(op.width_m, op.speed_mps, op.force_n, op.epsilon_inner_m, op.epsilon_outer_m);
      else
        gripper_->move(op.width_m, op.speed_mps);
    } catch (const franka::Exception& e) {
      failure = e.what();
    }
    lock.lock();
    gripper_running_ = false;
    // Stopped on purpose (a stop or a newer command): libfranka reports "Command aborted!".
    if (!failure.empty() && !gripper_op_stopped_) gripper_error_ = failure;
    gripper_cv_.notify_all();
  }
}

void FrankaBackend::GripperStopper() {
  std::unique_lock<std::mutex> lock(gripper_mutex_);
  while (true) {
    gripper_cv_.wait(lock, [this] { return gripper_quit_ || gripper_stop_wanted_; });
    if (gripper_quit_) return;
    gripper_stop_wanted_ = false;
    gripper_stopping_ = true;
    lock.unlock();
    std::string failure;
    try {
      gripper_->stop();
    } catch (const franka::Exception& e) {
      failure = e.what();
    }
    lock.lock();
    gripper_stopping_ = false;
    if (!failure.empty()) gripper_error_ = failure;
    gripper_cv_.notify_all();
  }
}

void FrankaBackend::GripperReader() {
  while (true) {
    {
      std::lock_guard<std::mutex> lock(gripper_mutex_);
      if (gripper_quit_) return;
    }
    try {
      const franka::GripperState g = gripper_->readOnce();
      std::lock_guard<std::mutex> lock(gripper_mutex_);
      gripper_width_m_ = g.width;
      gripper_grasped_ = g.is_grasped;
    } catch (const franka::Exception& e) {
      std::lock_guard<std::mutex> lock(gripper_mutex_);
      gripper_error_ = std::string("gripper state: ") + e.what();
      return;
    }
  }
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
            min_success_rate_ = std::min(min_success_rate_, s.control_command_success_rate);
            ++states_read_;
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
  RobotState out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    out = state_;
  }
  std::lock_guard<std::mutex> lock(gripper_mutex_);
  out.gripper_width_m = gripper_width_m_;
  out.grasp_detected = gripper_grasped_;
  out.gripper_busy = gripper_running_ || gripper_pending_.has_value();
  return out;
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

void FrankaBackend::GripperMove(double width_m, double speed_mps) {
  GripperOp op;
  op.width_m = width_m;
  op.speed_mps = speed_mps;
  StartGripper(op);
}

void FrankaBackend::GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                                 double epsilon_outer_m) {
  GripperOp op;
  op.grasp = true;
  op.width_m = width_m;
  op.speed_mps = speed_mps;
  op.force_n = force_n;
  op.epsilon_inner_m = epsilon_inner_m;
  op.epsilon_outer_m = epsilon_outer_m;
  StartGripper(op);
}

void FrankaBackend::GripperStop() {
  if (!gripper_) throw std::logic_error("franka backend: no gripper (connected with gripper=false)");
  std::lock_guard<std::mutex> lock(gripper_mutex_);
  gripper_pending_.reset();
  if (gripper_running_) gripper_stop_wanted_ = gripper_op_stopped_ = true;
  gripper_cv_.notify_all();
}

std::string FrankaBackend::gripper_error() const {
  std::lock_guard<std::mutex> lock(gripper_mutex_);
  return gripper_error_;
}

double FrankaBackend::min_command_success_rate() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return min_success_rate_;
}

uint64_t FrankaBackend::states_read() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return states_read_;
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
