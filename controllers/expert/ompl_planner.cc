#include "controllers/expert/ompl_planner.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace tts::controllers::expert {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Vector7d ToVector(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  Vector7d q;
  for (int i = 0; i < 7; ++i) q[i] = r->values[i];
  return q;
}

void FromVector(const Vector7d& q, ob::State* s) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < 7; ++i) r->values[i] = q[i];
}

}  // namespace

std::string ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kInvalidStart:
      return "start in collision";
    case PlanStatus::kInvalidGoal:
      return "goal in collision";
    case PlanStatus::kNoPath:
      return "no path found";
  }
  return "?";
}

bool SegmentValid(const Vector7d& a, const Vector7d& b, const StateValidity& valid, double step_rad) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step_rad)));
  for (int k = 0; k <= n; ++k)
    if (!valid(a + (b - a) * (static_cast<double>(k) / n))) return false;
  return true;
}

JointPath PlanJointPath(const Vector7d& start, const Vector7d& goal, const Vector7d& lower, const Vector7d& upper,
                        const StateValidity& valid, std::uint64_t seed, const PlannerOptions& options) {
  JointPath out;
  if (!valid(start)) {
    out.status = PlanStatus::kInvalidStart;
    return out;
  }
  if (!valid(goal)) {
    out.status = PlanStatus::kInvalidGoal;
    return out;
  }
  // OMPL draws every RNG instance's seed from one process-wide generator: reseeding it right
  // before the instances of this query are made makes the query reproducible. Its complaint
  // that sampling "already started" is expected and silenced. Seed 0 is not allowed.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>((seed ^ (seed >> 32)) & 0x7fffffffu) | 1u);

  auto space = std::make_shared<ob::RealVectorStateSpace>(7);
  ob::RealVectorBounds bounds(7);
  for (int i = 0; i < 7; ++i) {
    bounds.setLow(i, lower[i] + options.limit_margin_rad);
    bounds.setHigh(i, upper[i] - options.limit_margin_rad);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&valid](const ob::State* s) { return valid(ToVector(s)); });
  si->setStateValidityCheckingResolution(options.check_resolution);
  si->setup();

  ob::ScopedState<> s(space), g(space);
  const Vector7d lo = lower.array() + options.limit_margin_rad, hi = upper.array() - options.limit_margin_rad;
  FromVector(start.cwiseMax(lo).cwiseMin(hi), s.get());
  FromVector(goal.cwiseMax(lo).cwiseMin(hi), g.get());

  // The direct segment first: most transits above a tabletop are free.
  og::PathGeometric path(si);
  if (si->checkMotion(s.get(), g.get())) {
    path.append(s.get());
    path.append(g.get());
  } else {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);
    auto planner = std::make_shared<og::RRTConnect>(si);
    planner->setRange(options.range_rad);
    planner->setProblemDefinition(pdef);
    planner->setup();
    int iterations = 0;
    const ob::PlannerTerminationCondition budget(
        [&iterations, &options] { return ++iterations > options.max_iterations; });
    const ob::PlannerStatus status = planner->solve(
        ob::plannerOrTerminationCondition(budget, ob::timedPlannerTerminationCondition(options.safety_time_limit_s)));
    out.iterations = iterations;
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      out.status = PlanStatus::kNoPath;
      return out;
    }
    path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    og::PathSimplifier simplifier(si);
    simplifier.reduceVertices(path, options.shortcut_steps);
    simplifier.shortcutPath(path, options.shortcut_steps);
    simplifier.reduceVertices(path, options.shortcut_steps);
    // Rounds the corners; smoothBSpline keeps every edge valid.
    simplifier.smoothBSpline(path, options.smoothing_steps);
  }
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.waypoints.push_back(ToVector(path.getState(i)));
  out.waypoints.front() = start;
  out.waypoints.back() = goal;
  out.status = PlanStatus::kSolved;
  return out;
}

}  // namespace tts::controllers::expert
