#pragma once

#include <memory>
#include <vector>

#include "framework/core/abstract_value.h"

namespace caper {

class LeafContext;

/// Where an input port's value is read from: the leaf input it feeds (resolved through nested
/// diagrams at context creation).
struct InputSink {
  LeafContext* context = nullptr;
  int port = -1;
};

/// A value fixed on an input port in a Context. Changing it through `GetMutableValue` invalidates
/// everything downstream of the input(s) it feeds.
class FixedInputPortValue {
 public:
  explicit FixedInputPortValue(std::unique_ptr<AbstractValue> value) : value_(std::move(value)) {}

  const AbstractValue& get_value() const { return *value_; }
  template <typename T>
  T& GetMutableValue() {
    NotifySubscribers();
    return value_->get_mutable_value<T>();
  }
  AbstractValue& GetMutableAbstractValue() {
    NotifySubscribers();
    return *value_;
  }

  void AddSubscriber(InputSink sink) { subscribers_.push_back(sink); }

 private:
  void NotifySubscribers();
  std::unique_ptr<AbstractValue> value_;
  std::vector<InputSink> subscribers_;
};

}  // namespace caper
