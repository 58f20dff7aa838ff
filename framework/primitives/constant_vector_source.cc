#include "framework/primitives/constant_vector_source.h"

namespace caper {

ConstantVectorSource::ConstantVectorSource(const Eigen::VectorXd& value) {
  DeclareNumericParameter(value);
  DeclareVectorOutputPort("y", static_cast<int>(value.size()), &ConstantVectorSource::CalcOutput,
                          {DependencyTicket::Parameters()});
}

void ConstantVectorSource::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.as_leaf().get_numeric_parameter(0);
}

}  // namespace caper
