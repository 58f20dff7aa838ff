#include "framework/primitives/multiplexer.h"

#include <numeric>

namespace caper {

Multiplexer::Multiplexer(std::vector<int> input_sizes) : sizes_(std::move(input_sizes)) {
  for (size_t i = 0; i < sizes_.size(); ++i) {
    DeclareVectorInputPort("u" + std::to_string(i), sizes_[i]);
  }
  DeclareVectorOutputPort("y", std::accumulate(sizes_.begin(), sizes_.end(), 0),
                          &Multiplexer::CalcOutput, {DependencyTicket::AllInputs()});
}

void Multiplexer::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  int offset = 0;
  for (int i = 0; i < num_input_ports(); ++i) {
    y->segment(offset, sizes_[i]) = get_input_port(i).EvalVector(context);
    offset += sizes_[i];
  }
}

}  // namespace caper
