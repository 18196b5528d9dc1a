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
};

template <typename T>
PortSpec port(const std::string& topic, bool optional = false) {
  return PortSpec{topic, std::type_index(typeid(T)), optional};
}

// Where a module sends what it produces.
class Emitter {
 public:
  virtual ~Emitter() = default;
  virtual void emit(const std::string& topic, MessagePtr message) = 0;
};

}  // namespace mvp
