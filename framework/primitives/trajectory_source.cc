#include "framework/primitives/trajectory_source.h"

#include <memory>

namespace caper {

namespace {
template <class Trajectory>
std::shared_ptr<const Trajectory> Share(Trajectory trajectory) {
  return std::make_shared<const Trajectory>(std::move(trajectory));
}
}  // namespace

TrajectorySource::TrajectorySource(math::PiecewiseLinearTrajectory trajectory)
    : TrajectorySource(trajectory.rows(), nullptr, nullptr) {
  auto shared = Share(std::move(trajectory));
  value_ = [shared](double t, Eigen::Ref<Eigen::VectorXd> y) { shared->value(t, y); };
  derivative_ = [shared](double t, Eigen::Ref<Eigen::VectorXd> y) { shared->derivative(t, y); };
}

TrajectorySource::TrajectorySource(math::CubicHermiteTrajectory trajectory)
    : TrajectorySource(trajectory.rows(), nullptr, nullptr) {
  auto shared = Share(std::move(trajectory));
  value_ = [shared](double t, Eigen::Ref<Eigen::VectorXd> y) { shared->value(t, y); };
  derivative_ = [shared](double t, Eigen::Ref<Eigen::VectorXd> y) { shared->derivative(t, y); };
}

TrajectorySource::TrajectorySource(int size, Evaluator value, Evaluator derivative)
    : value_(std::move(value)), derivative_(std::move(derivative)) {
  DeclareVectorOutputPort(
      "y", size, [this](const Context& c, Eigen::VectorXd* y) { value_(c.get_time(), *y); },
      {DependencyTicket::Time()});
  DeclareVectorOutputPort(
      "ydot", size, [this](const Context& c, Eigen::VectorXd* y) { derivative_(c.get_time(), *y); },
      {DependencyTicket::Time()});
}

}  // namespace caper
