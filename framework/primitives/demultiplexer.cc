#include "framework/primitives/demultiplexer.h"

namespace caper {

Demultiplexer::Demultiplexer(std::vector<int> output_sizes) : sizes_(std::move(output_sizes)) {
  int total = 0;
  for (int size : sizes_) {
    offsets_.push_back(total);
    total += size;
  }
  DeclareVectorInputPort("u", total);
  for (size_t i = 0; i < sizes_.size(); ++i) {
    const int offset = offsets_[i];
    const int size = sizes_[i];
    DeclareVectorOutputPort("y" + std::to_string(i), size,
                            [this, offset, size](const Context& context, Eigen::VectorXd* y) {
                              *y = get_input_port(0).EvalVector(context).segment(offset, size);
                            },
                            {DependencyTicket::Input(0)});
  }
}

}  // namespace caper
