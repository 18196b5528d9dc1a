#pragma once
// Modules wired by topic: every input port is fed by the enabled modules that output the same topic with
// the same message type. Built from the YAML list `modules: [{name, type, enabled, params}]`; ports are
// checked at construction, so a pipeline with a missing producer fails before any data is read.
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/pipeline/module.hpp"

namespace mvp {

class PipelineGraph {
 public:
  // `modules` is the configuration's `modules` key. Disabled entries are not created.
  explicit PipelineGraph(const ConfigNode& root);

  void start(const RunContext& context);
  // threads == 0: one thread, messages delivered in a fixed order (bit-identical output for the same
  // input). threads > 0: each module runs on its own worker thread.
  void run(int threads, bool show_progress);

  SourceModule& source() const { return *source_; }
  std::vector<std::string> moduleNames() const;
  // Per-module time spent in process()/finish(), seconds: wall-clock (`time_s`) and CPU time of the thread
  // that called it (`cpu_s`; threads a module starts itself are not counted), and each module's own report.
  nlohmann::json moduleReports() const;

 private:
  struct Node {
    std::unique_ptr<Module> module;
    std::string type;
    double busy_s = 0.0;
    double cpu_s = 0.0;
  };
  struct Subscriber {
    std::size_t node;
    bool feedback = false;  // the input is a feedbackPort
  };

  void connect(const std::string& source_name);
  void runSequential(bool show_progress);
  void runThreaded(bool show_progress);

  std::vector<Node> nodes_;
  SourceModule* source_ = nullptr;
  std::size_t source_index_ = 0;
  std::map<std::string, std::vector<Subscriber>> subscribers_;  // topic -> its subscribers
};

}  // namespace mvp
