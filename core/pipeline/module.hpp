#pragma once
// A pipeline stage. Life cycle: configure (from its YAML `params`, before any data is opened), start
// (with the run's context), process (one message at a time, never concurrently for one module), finish
// (after the source is exhausted and all messages are delivered).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"
#include "core/io/tum.hpp"
#include "core/pipeline/message.hpp"
#include "core/registry.hpp"
#include "core/rig.hpp"

namespace mvp {

struct RunContext {
  std::string dataset_dir;
  std::string output_dir;
  const Rig* rig = nullptr;
  // cam0 pose in the plan frame at the anchoring time (init_pose.tum), when the dataset has one.
  std::optional<StampedPose> init_pose;
  // pipeline.threads 0: the run must repeat bit for bit, so modules keep their own work on one thread too
  // (threads change heap addresses, and with them Ceres' orderings and the last bits of its solutions).
  bool deterministic = true;
};

class Module {
 public:
  virtual ~Module() = default;

  virtual void configure(const ConfigNode& params) = 0;
  virtual std::vector<PortSpec> inputs() const { return {}; }
  virtual std::vector<PortSpec> outputs() const { return {}; }
  virtual void start(const RunContext& /*context*/) {}
  virtual void process(const std::string& /*topic*/, const MessagePtr& /*message*/, Emitter& /*out*/) {}
  virtual void finish(Emitter& /*out*/) {}
  // Statistics for run.json. Keys `keyframes`, `maps`, `initializer`, `time_to_metric_scale_s` are lifted
  // to the top level of run.json.
  virtual nlohmann::json report() const { return nlohmann::json::object(); }

  const std::string& name() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }

 private:
  std::string name_;
};

// The module that reads data: the graph pulls from it until it is exhausted.
class SourceModule : public Module {
 public:
  // Emits the next message(s) in time order; false when there is nothing left.
  virtual bool produce(Emitter& out) = 0;
  // Fraction of the input consumed, for the progress bar.
  virtual double progress() const = 0;
  // Length of the input in seconds (first to last camera frame).
  virtual double sequenceDuration() const = 0;
  virtual std::size_t framesProduced() const = 0;
  // A source that generates its input instead of reading a dataset folder (the simulator) builds it here,
  // after configure and before start, writes the dataset files the run reads besides the messages
  // (calib/, plan files, init_pose.tum, groundtruth.tum) into a folder under `run_dir` and returns that
  // folder, which the run then uses as its dataset. Sources that read a dataset return nothing.
  virtual std::optional<std::string> generateDataset(const std::string& /*run_dir*/) { return std::nullopt; }
};

using ModuleRegistry = Registry<Module>;

}  // namespace mvp

// At namespace scope in the module's .cpp: MVP_REGISTER_MODULE(ImuDeadReckoning, "imu_dead_reckoning");
#define MVP_REGISTER_MODULE(Type, name) MVP_REGISTER(::mvp::Module, Type, name, "module")
