#include "framework/primitives/vector_log_sink.h"

namespace caper {

VectorLogSink::VectorLogSink(int size, double period, int reserve) {
  DeclareVectorInputPort("u", size);
  VectorLog log(size);
  log.Reserve(reserve);
  DeclareAbstractState(log);
  if (period > 0.0) {
    DeclarePeriodicPublishEvent(period, 0.0, &VectorLogSink::Record);
  } else {
    DeclarePerStepPublishEvent(&VectorLogSink::Record);
  }
}

const VectorLog& VectorLogSink::GetLog(const Context& context) const {
  ValidateContext(context);
  return context.as_leaf().get_abstract_state<VectorLog>(0);
}

VectorLog& VectorLogSink::GetMutableLog(Context* context) const {
  ValidateContext(*context);
  return context->as_leaf().get_mutable_abstract_state<VectorLog>(0);
}

void VectorLogSink::Record(const Context& context) const {
  // A publish event sees a const context. The log is write-only while the simulation runs (no
  // output or derivative reads it), so appending to it in place changes nothing any cache
  // depends on; writing through the mutable accessor would only invalidate for nothing.
  const auto& log = context.as_leaf().get_abstract_state<VectorLog>(0);
  const_cast<VectorLog&>(log).Append(context.get_time(), get_input_port(0).EvalVector(context));
}

}  // namespace caper
