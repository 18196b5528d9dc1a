#include "core/pipeline/pipeline_graph.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <ctime>
#include <deque>
#include <mutex>
#include <set>
#include <thread>

#include "core/progress.hpp"

namespace mvp {
namespace {

using Clock = std::chrono::steady_clock;

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Times one call of a module on the calling thread: wall-clock (busy) and that thread's CPU time, which,
// unlike the wall-clock, does not grow when more threads than cores compete.
class CallTimer {
 public:
  CallTimer() : wall_(Clock::now()), cpu_(threadCpuSeconds()) {}
  void addTo(double* busy_s, double* cpu_s) const {
    *busy_s += std::chrono::duration<double>(Clock::now() - wall_).count();
    *cpu_s += threadCpuSeconds() - cpu_;
  }

 private:
  Clock::time_point wall_;
  double cpu_;
};

std::string typeLabel(const std::type_index& type) { return type.name(); }

}  // namespace

PipelineGraph::PipelineGraph(const ConfigNode& root) {
  std::set<std::string> names;
  for (const ConfigNode& entry : root.list("modules")) {
    const std::string name = entry.get<std::string>("name");
    const std::string type = entry.get<std::string>("type");
    const bool enabled = entry.get<bool>("enabled", true);
    if (!names.insert(name).second) entry.fail("name", "duplicate module name '" + name + "'");
    if (!enabled) {
      entry.child("params", true).markAllUsed();  // a disabled module's params are not checked
      continue;
    }
    if (!ModuleRegistry::instance().contains(type)) {
      entry.fail("type", "unknown module type '" + type + "'; known: " + [] {
        std::string known;
        for (const auto& n : ModuleRegistry::instance().list()) known += (known.empty() ? "" : ", ") + n;
        return known;
      }());
    }
    Node node;
    node.module = ModuleRegistry::instance().create(type, "module");
    node.module->setName(name);
    node.type = type;
    node.module->configure(entry.child("params", true));
    if (auto* source = dynamic_cast<SourceModule*>(node.module.get())) {
      if (source_) entry.fail("type", "a pipeline has exactly one source; '" + source_->name() + "' is one already");
      source_ = source;
      source_index_ = nodes_.size();
    }
    nodes_.push_back(std::move(node));
  }
  if (!source_) root.fail("modules", "the pipeline has no enabled source module");
  connect(root.source());
}

void PipelineGraph::connect(const std::string& config_file) {
  // topic -> (producer name, type)
  std::map<std::string, std::vector<std::pair<std::string, std::type_index>>> producers;
  for (const Node& node : nodes_) {
    for (const PortSpec& out : node.module->outputs()) {
      producers[out.topic].emplace_back(node.module->name(), out.type);
    }
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Module& module = *nodes_[i].module;
    for (const PortSpec& in : module.inputs()) {
      const auto it = producers.find(in.topic);
      const std::string where = "module '" + module.name() + "' input '" + in.topic + "'";
      if (it == producers.end()) {
        if (in.optional) continue;
        throw Error(config_file, "key modules[" + module.name() + "]",
                    where + " has no producer (is the module that outputs it disabled?)");
      }
      for (const auto& [producer, type] : it->second) {
        if (type != in.type) {
          throw Error(config_file, "key modules[" + module.name() + "]",
                      where + " expects " + typeLabel(in.type) + " but '" + producer + "' sends " +
                          typeLabel(type));
        }
      }
      subscribers_[in.topic].push_back({i, in.feedback});
    }
  }
}

void PipelineGraph::start(const RunContext& context) {
  for (Node& node : nodes_) node.module->start(context);
}

std::vector<std::string> PipelineGraph::moduleNames() const {
  std::vector<std::string> names;
  for (const Node& node : nodes_) names.push_back(node.module->name());
  return names;
}

nlohmann::json PipelineGraph::moduleReports() const {
  nlohmann::json reports = nlohmann::json::object();
  for (const Node& node : nodes_) {
    nlohmann::json entry = node.module->report();
    entry["type"] = node.type;
    entry["time_s"] = node.busy_s;
    entry["cpu_s"] = node.cpu_s;
    reports[node.module->name()] = entry;
  }
  return reports;
}

void PipelineGraph::run(int threads, bool show_progress) {
  if (threads <= 0) {
    runSequential(show_progress);
  } else {
    runThreaded(show_progress);
  }
}

// ------------------------------------------------------------------------ sequential

void PipelineGraph::runSequential(bool show_progress) {
  struct Delivery {
    std::size_t node;
    std::string topic;
    MessagePtr message;
  };
  std::deque<Delivery> queue;

  struct QueueEmitter : Emitter {
    PipelineGraph* graph;
    std::deque<Delivery>* queue;
    void emit(const std::string& topic, MessagePtr message) override {
      const auto it = graph->subscribers_.find(topic);
      if (it == graph->subscribers_.end()) return;
      for (const Subscriber& subscriber : it->second) queue->push_back({subscriber.node, topic, message});
    }
  } emitter;
  emitter.graph = this;
  emitter.queue = &queue;

  auto drain = [&] {
    while (!queue.empty()) {
      Delivery delivery = std::move(queue.front());
      queue.pop_front();
      Node& node = nodes_[delivery.node];
      const CallTimer timer;
      node.module->process(delivery.topic, delivery.message, emitter);
      timer.addTo(&node.busy_s, &node.cpu_s);
    }
  };

  ProgressBar progress(show_progress, source_->sequenceDuration());
  Node& source_node = nodes_[source_index_];
  while (true) {
    const CallTimer timer;
    const bool more = source_->produce(emitter);
    timer.addTo(&source_node.busy_s, &source_node.cpu_s);
    drain();
    progress.update(source_->progress());
    if (!more) break;
  }
  progress.done();
  for (Node& node : nodes_) {
    const CallTimer timer;
    node.module->finish(emitter);
    timer.addTo(&node.busy_s, &node.cpu_s);
    drain();
  }
}

// ------------------------------------------------------------------------ threaded

namespace {

// Unbounded FIFO for one worker, with a lane for feedback inputs that is served first. Back-pressure is
// applied at the source instead (bounded messages in flight), so feedback edges between modules can
// never deadlock on full queues.
template <typename T>
class WorkQueue {
 public:
  void push(T item, bool feedback) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      (feedback ? feedback_ : items_).push_back(std::move(item));
    }
    ready_.notify_one();
  }
  // Blocks until an item or close(); false when closed and empty.
  bool pop(T* item) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return closed_ || !items_.empty() || !feedback_.empty(); });
    std::deque<T>& lane = feedback_.empty() ? items_ : feedback_;
    if (lane.empty()) return false;
    *item = std::move(lane.front());
    lane.pop_front();
    return true;
  }
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<T> items_, feedback_;
  bool closed_ = false;
};

}  // namespace

void PipelineGraph::runThreaded(bool show_progress) {
  struct Delivery {
    std::string topic;
    MessagePtr message;
  };
  constexpr long kMaxInFlight = 4096;

  std::vector<WorkQueue<Delivery>> queues(nodes_.size());
  std::atomic<long> in_flight{0};
  std::mutex idle_mutex;
  std::condition_variable idle;
  std::exception_ptr failure;
  std::mutex failure_mutex;

  struct QueueEmitter : Emitter {
    PipelineGraph* graph;
    std::vector<WorkQueue<Delivery>>* queues;
    std::atomic<long>* in_flight;
    void emit(const std::string& topic, MessagePtr message) override {
      const auto it = graph->subscribers_.find(topic);
      if (it == graph->subscribers_.end()) return;
      for (const Subscriber& subscriber : it->second) {
        in_flight->fetch_add(1);
        (*queues)[subscriber.node].push({topic, message}, subscriber.feedback);
      }
    }
  } emitter;
  emitter.graph = this;
  emitter.queues = &queues;
  emitter.in_flight = &in_flight;

  auto settle = [&] {
    {
      std::lock_guard<std::mutex> lock(idle_mutex);
    }
    idle.notify_all();
  };

  std::vector<std::thread> workers;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (i == source_index_) continue;
    workers.emplace_back([&, i] {
      Delivery delivery;
      while (queues[i].pop(&delivery)) {
        const CallTimer timer;
        try {
          nodes_[i].module->process(delivery.topic, delivery.message, emitter);
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!failure) failure = std::current_exception();
        }
        timer.addTo(&nodes_[i].busy_s, &nodes_[i].cpu_s);
        in_flight.fetch_sub(1);
        settle();
      }
    });
  }

  auto failed = [&] {
    std::lock_guard<std::mutex> lock(failure_mutex);
    return static_cast<bool>(failure);
  };
  auto waitUntil = [&](long limit) {
    std::unique_lock<std::mutex> lock(idle_mutex);
    idle.wait(lock, [&] { return in_flight.load() <= limit || failed(); });
  };

  ProgressBar progress(show_progress, source_->sequenceDuration());
  try {
    Node& source_node = nodes_[source_index_];
    bool more = true;
    while (more && !failed()) {
      waitUntil(kMaxInFlight);
      const CallTimer timer;
      more = source_->produce(emitter);
      timer.addTo(&source_node.busy_s, &source_node.cpu_s);
      progress.update(source_->progress());
    }
    progress.done();
    // Modules finish one after another, each once everything sent before it has been processed.
    for (Node& node : nodes_) {
      waitUntil(0);
      if (failed()) break;
      const CallTimer timer;
      node.module->finish(emitter);
      timer.addTo(&node.busy_s, &node.cpu_s);
    }
    waitUntil(0);
  } catch (...) {
    std::lock_guard<std::mutex> lock(failure_mutex);
    if (!failure) failure = std::current_exception();
  }
  for (auto& queue : queues) queue.close();
  for (auto& worker : workers) worker.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace mvp
