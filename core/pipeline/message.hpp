#pragma once
// Messages that modules exchange over named topics. A topic carries one message type; ports declare it
// so the graph can check every connection when it is built.
#include <memory>
#include <string>
#include <typeindex>

namespace mvp {

struct Message {
  virtual ~Message() = default;
  double t = 0.0;  // seconds; the stamp the producer gives it (sensor clock for sensor messages)
};
using MessagePtr = std::shared_ptr<const Message>;

struct PortSpec {
  std::string topic;
  std::type_index type;
  bool optional = false;  // an optional input may have no producer (its module was disabled)
  bool feedback = false;  // threaded, delivered ahead of the messages already queued for the module
};

template <typename T>
PortSpec port(const std::string& topic, bool optional = false) {
  return PortSpec{topic, std::type_index(typeid(T)), optional};
}

// An optional input that a module downstream sends back (a correction of this module's estimate).
// Threaded, a module's queue can hold seconds of sensor data the source has read ahead; live, it holds
// next to none, so a correction queued behind them would arrive late by that much. A feedback input
// skips ahead of what is queued, as the single-threaded order delivers it before the next source message.
template <typename T>
PortSpec feedbackPort(const std::string& topic) {
  return PortSpec{topic, std::type_index(typeid(T)), true, true};
}

// Where a module sends what it produces.
class Emitter {
 public:
  virtual ~Emitter() = default;
  virtual void emit(const std::string& topic, MessagePtr message) = 0;
};

}  // namespace mvp
