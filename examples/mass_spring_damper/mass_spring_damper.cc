#include "mass_spring_damper.h"

#include <stdexcept>

namespace caper::examples {

MassSpringDamper::MassSpringDamper(double mass, double stiffness, double damping) {
  if (!(mass > 0)) {
    throw std::invalid_argument("MassSpringDamper: mass must be positive, not " +
                                std::to_string(mass));
  }
  DeclareVectorInputPort("force", 1);
  DeclareContinuousState(2);
  DeclareNumericParameter(Eigen::Vector3d(mass, stiffness, damping));
  DeclareVectorOutputPort("state", 2, &MassSpringDamper::CalcState,
                          {DependencyTicket::ContinuousState()});
}

void MassSpringDamper::DoCalcTimeDerivatives(const Context& context,
                                             Eigen::Ref<Eigen::VectorXd> derivatives) const {
  const LeafContext& c = context.as_leaf();
  const Eigen::VectorXd& p = c.get_numeric_parameter(0);
  const Eigen::VectorXd& x = c.get_continuous_state();
  const double force = get_input_port(0).EvalVector(context)[0];
  derivatives[0] = x[1];
  derivatives[1] = (-p[1] * x[0] - p[2] * x[1] + force) / p[0];
}

void MassSpringDamper::CalcState(const Context& context, Eigen::VectorXd* state) const {
  *state = context.as_leaf().get_continuous_state();
}

}  // namespace caper::examples
