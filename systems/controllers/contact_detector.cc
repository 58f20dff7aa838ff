#include "systems/controllers/contact_detector.h"

namespace caper {

// Discrete state: [mode, contact_0, ..., contact_{n-1}].
ContactDetector::ContactDetector(int num_feet, double threshold, double period,
                                 bool latch_landing_contacts)
    : num_feet_(num_feet), threshold_(threshold), latch_landing_contacts_(latch_landing_contacts) {
  set_name("contact_detector");
  DeclareVectorInputPort("contact_forces", 3 * num_feet);
  DeclareVectorInputPort("posing_time", 1);
  DeclareDiscreteState(1 + num_feet);
  DeclareVectorOutputPort(
      "mode", 1,
      [](const Context& c, Eigen::VectorXd* y) { (*y)[0] = c.as_leaf().get_discrete_state()[0]; },
      {DependencyTicket::DiscreteState()});
  DeclareVectorOutputPort("contact", num_feet,
                          [num_feet](const Context& c, Eigen::VectorXd* y) {
                            *y = c.as_leaf().get_discrete_state().tail(num_feet);
                          },
                          {DependencyTicket::DiscreteState()});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &ContactDetector::Update);
}

void ContactDetector::Update(const Context& context, DiscreteValues* next) const {
  const Eigen::VectorXd& forces = get_input_port(0).EvalVector(context);
  Eigen::VectorXd& x = (*next)[0];
  bool any = false;
  for (int i = 0; i < num_feet_; ++i) {
    const bool landed = latch_landing_contacts_ && x[0] == 1.0 && x[1 + i] == 1.0;
    const bool touching = landed || forces[3 * i + 2] >= threshold_;
    x[1 + i] = touching ? 1.0 : 0.0;
    any = any || touching;
  }
  if (x[0] == 0.0 && any && context.get_time() >= get_input_port(1).EvalVector(context)[0]) {
    x[0] = 1.0;
  }
}

}  // namespace caper
