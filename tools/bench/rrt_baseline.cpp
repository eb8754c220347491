#include "rrt_baseline.hpp"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace cagecheck::bench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Poses whose reference point is at least `radius` from the start.
class EscapeRegion : public ob::GoalSampleableRegion {
 public:
  EscapeRegion(const ob::SpaceInformationPtr& si, Vec2 start, double radius)
      : ob::GoalSampleableRegion(si), start_(start), radius_(radius) {
    setThreshold(0.0);
  }
  double distanceGoal(const ob::State* s) const override {
    const auto* p = s->as<ob::SE2StateSpace::StateType>();
    return std::max(0.0, radius_ - std::hypot(p->getX() - start_.x, p->getY() - start_.y));
  }
  void sampleGoal(ob::State* s) const override {
    auto* p = s->as<ob::SE2StateSpace::StateType>();
    const double a = rng_.uniformReal(0, 2 * M_PI);
    const double r = radius_ * rng_.uniformReal(1.001, 1.04);
    p->setX(start_.x + r * std::cos(a));
    p->setY(start_.y + r * std::sin(a));
    p->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  Vec2 start_;
  double radius_;
  mutable ompl::RNG rng_;
};

}  // namespace

RrtResult rrt_connect_escape(const PoseChecker& checker, double budget, std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  const auto space = std::make_shared<ob::SE2StateSpace>();
  const Vec2 p0 = checker.start();
  const double half = 1.05 * checker.escape_radius();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, p0.x - half);
  bounds.setHigh(0, p0.x + half);
  bounds.setLow(1, p0.y - half);
  bounds.setHigh(1, p0.y + half);
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([&checker](const ob::State* s) {
    const auto* p = s->as<ob::SE2StateSpace::StateType>();
    return checker.free(p->getX(), p->getY(), p->getYaw());
  });
  // Motions are checked at states 0.5% of the space's extent apart (OMPL's default is 1%).
  setup.getSpaceInformation()->setStateValidityCheckingResolution(0.005);
  ob::ScopedState<ob::SE2StateSpace> start(space);
  start->setX(p0.x);
  start->setY(p0.y);
  start->setYaw(0);
  setup.setStartState(start);
  setup.setGoal(
      std::make_shared<EscapeRegion>(setup.getSpaceInformation(), p0, checker.escape_radius()));
  setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
  const auto started = std::chrono::steady_clock::now();
  setup.setup();
  const ob::PlannerStatus status = setup.solve(budget);
  RrtResult out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.found = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (out.found) {
    // The states as OMPL found them (its SE(2) motions turn along the shorter way: unwrap).
    const og::PathGeometric& path = setup.getSolutionPath();
    double previous = 0;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      const auto* p = path.getState(i)->as<ob::SE2StateSpace::StateType>();
      const double theta =
          i == 0 ? p->getYaw() : previous + std::remainder(p->getYaw() - previous, 2 * M_PI);
      out.path.push_back(PlannedPose{p->getX(), p->getY(), theta});
      previous = theta;
    }
  }
  return out;
}

}  // namespace cagecheck::bench
