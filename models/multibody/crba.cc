#include "models/multibody/crba.h"

namespace caper::multibody {

template const Eigen::MatrixXd& Crba<double>(const Model&, Data&, const Eigen::VectorXd&);

}  // namespace caper::multibody
