#include "models/multibody/composite_inertia.h"

namespace caper::multibody {

template CompositeInertiaTpl<double> CompositeRigidBodyInertia<double>(const Model&, Data&,
                                                                       const Eigen::VectorXd&);

}  // namespace caper::multibody
