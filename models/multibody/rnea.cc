#include "models/multibody/rnea.h"

namespace caper::multibody {

template const Eigen::VectorXd& Rnea<double>(const Model&, Data&, const Eigen::VectorXd&,
                                             const Eigen::VectorXd&, const Eigen::VectorXd&);
template const Eigen::VectorXd& ComputeGeneralizedGravity<double>(const Model&, Data&,
                                                                  const Eigen::VectorXd&);
template const Eigen::VectorXd& NonLinearEffects<double>(const Model&, Data&,
                                                         const Eigen::VectorXd&,
                                                         const Eigen::VectorXd&);

}  // namespace caper::multibody
