#include "framework/core/fixed_input_port_value.h"

#include "framework/core/leaf_context.h"

namespace caper {

void FixedInputPortValue::NotifySubscribers() {
  for (const InputSink& sink : subscribers_) sink.context->InvalidateInput(sink.port);
}

}  // namespace caper
