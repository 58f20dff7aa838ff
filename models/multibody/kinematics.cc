#include "models/multibody/kinematics.h"

namespace caper::multibody {

template void ForwardKinematics<double>(const Model&, Data&, const Eigen::VectorXd&);
template void ForwardKinematics<double>(const Model&, Data&, const Eigen::VectorXd&,
                                        const Eigen::VectorXd&);
template void ForwardKinematics<double>(const Model&, Data&, const Eigen::VectorXd&,
                                        const Eigen::VectorXd&, const Eigen::VectorXd&);
template void UpdateFramePlacements<double>(const Model&, Data&);

}  // namespace caper::multibody
