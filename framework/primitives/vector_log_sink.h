#pragma once

#include "framework/core/leaf_system.h"
#include "framework/primitives/vector_log.h"

namespace caper {

/// Records its input into a VectorLog kept in the context: periodically (every `period` seconds
/// from 0) or, with period 0, after every simulator step and at initialization.
///
/// Ports: input `u` (vector, size). No outputs.
class VectorLogSink final : public LeafSystem {
 public:
  /// `reserve`: samples to preallocate, so that logging does not allocate while it fits.
  explicit VectorLogSink(int size, double period = 0.0, int reserve = 0);

  const VectorLog& GetLog(const Context& context) const;
  VectorLog& GetMutableLog(Context* context) const;

 private:
  void Record(const Context& context) const;
};

}  // namespace caper
