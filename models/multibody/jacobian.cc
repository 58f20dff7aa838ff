#include "models/multibody/jacobian.h"

namespace caper::multibody {

template void FrameJacobian<double>(const Model&, Data&, int, ReferenceFrame, Matrix6X<double>&);
template Vector6<double> FrameVelocity<double>(const Model&, const Data&, int, ReferenceFrame);
template Vector6<double> FrameClassicalAcceleration<double>(const Model&, const Data&, int,
                                                            ReferenceFrame);
template Vector6<double> FrameJacobianTimeDerivativeTimesV<double>(const Model&, Data&,
                                                                   const Eigen::VectorXd&,
                                                                   const Eigen::VectorXd&, int,
                                                                   ReferenceFrame);

}  // namespace caper::multibody
