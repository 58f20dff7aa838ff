#include "models/multibody/aba.h"

namespace caper::multibody {

template const Eigen::VectorXd& Aba<double>(const Model&, Data&, const Eigen::VectorXd&,
                                            const Eigen::VectorXd&, const Eigen::VectorXd&);

}  // namespace caper::multibody
