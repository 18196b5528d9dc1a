#include "core/pipeline/pipeline_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <numeric>

namespace mvp {
namespace {

struct Number : Message {
  int value = 0;
};
struct Text : Message {
  std::string value;
};

// Emits 1..count on "numbers".
class CountingSource : public SourceModule {
 public:
  void configure(const ConfigNode& params) override { count_ = params.getInRange<int>("count", 10, 0, 100000); }
  std::vector<PortSpec> outputs() const override { return {port<Number>("numbers")}; }
  bool produce(Emitter& out) override {
    if (next_ >= count_) return false;
    auto n = std::make_shared<Number>();
    n->value = ++next_;
    n->t = next_;
    out.emit("numbers", n);
    return next_ < count_;
  }
  double progress() const override { return count_ ? double(next_) / count_ : 1.0; }
  double sequenceDuration() const override { return count_; }
  std::size_t framesProduced() const override { return next_; }

 private:
  int count_ = 0;
  int next_ = 0;
};

// "numbers" -> "scaled" (x factor).
class Scaler : public Module {
 public:
  void configure(const ConfigNode& params) override { factor_ = params.get<int>("factor"); }
  std::vector<PortSpec> inputs() const override { return {port<Number>("numbers")}; }
  std::vector<PortSpec> outputs() const override { return {port<Number>("scaled")}; }
  void process(const std::string&, const MessagePtr& message, Emitter& out) override {
    auto n = std::make_shared<Number>(static_cast<const Number&>(*message));
    n->value *= factor_;
    out.emit("scaled", n);
  }

 private:
  int factor_ = 1;
};

// Collects "numbers" and, when present, "scaled" (optional input).
class Collector : public Module {
 public:
  static std::vector<int>& seen() {
    static std::vector<int> values;
    return values;
  }
  void configure(const ConfigNode&) override {}
  std::vector<PortSpec> inputs() const override {
    return {port<Number>("numbers"), port<Number>("scaled", /*optional=*/true)};
  }
  void process(const std::string& topic, const MessagePtr& message, Emitter&) override {
    const int value = static_cast<const Number&>(*message).value;
    seen().push_back(topic == "scaled" ? -value : value);
  }
  void finish(Emitter&) override { seen().push_back(0); }
};

// Wants "numbers" as Text: a type mismatch.
class TextReader : public Module {
 public:
  void configure(const ConfigNode&) override {}
  std::vector<PortSpec> inputs() const override { return {port<Text>("numbers")}; }
};

// Needs "words", which nobody produces.
class WordReader : public Module {
 public:
  void configure(const ConfigNode&) override {}
  std::vector<PortSpec> inputs() const override { return {port<Text>("words")}; }
};

// Feedback: "scaled" -> "numbers" again while below a limit (a cycle in the graph).
class Feedback : public Module {
 public:
  void configure(const ConfigNode&) override {}
  std::vector<PortSpec> inputs() const override { return {port<Number>("scaled")}; }
  std::vector<PortSpec> outputs() const override { return {port<Number>("numbers")}; }
  void process(const std::string&, const MessagePtr& message, Emitter& out) override {
    const auto& n = static_cast<const Number&>(*message);
    if (n.value < 1000) {
      auto again = std::make_shared<Number>(n);
      again->value = n.value + 1000;
      out.emit("numbers", again);
    }
  }
};

// Sends one "correction" back once it has seen the number `last` (so every number is queued by then).
class Corrector : public Module {
 public:
  static void reset() {
    const std::lock_guard lock(mutex());
    sent() = false;
  }
  // Whether the correction went out within a few seconds.
  static bool waitUntilSent() {
    std::unique_lock lock(mutex());
    return condition().wait_for(lock, std::chrono::seconds(10), [] { return sent(); });
  }
  void configure(const ConfigNode& params) override { last_ = params.get<int>("last"); }
  std::vector<PortSpec> inputs() const override { return {port<Number>("numbers")}; }
  std::vector<PortSpec> outputs() const override { return {port<Number>("correction")}; }
  void process(const std::string&, const MessagePtr& message, Emitter& out) override {
    if (static_cast<const Number&>(*message).value != last_) return;
    auto correction = std::make_shared<Number>();
    correction->value = 1000;
    out.emit("correction", correction);
    {
      const std::lock_guard lock(mutex());
      sent() = true;
    }
    condition().notify_all();
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::condition_variable& condition() {
    static std::condition_variable c;
    return c;
  }
  static bool& sent() {
    static bool value = false;
    return value;
  }
  int last_ = 0;
};

// Records "numbers" and the feedback input "correction" (as its negative) in the order served; its first
// number waits until the correction was sent, so the rest of the numbers are queued behind it.
class CorrectedSink : public Module {
 public:
  static std::vector<int>& seen() {
    static std::vector<int> values;
    return values;
  }
  void configure(const ConfigNode&) override {}
  std::vector<PortSpec> inputs() const override { return {port<Number>("numbers"), feedbackPort<Number>("correction")}; }
  void process(const std::string& topic, const MessagePtr& message, Emitter&) override {
    if (seen().empty()) EXPECT_TRUE(Corrector::waitUntilSent());
    const int value = static_cast<const Number&>(*message).value;
    seen().push_back(topic == "correction" ? -value : value);
  }
};

class Thrower : public Module {
 public:
  void configure(const ConfigNode&) override {}
  std::vector<PortSpec> inputs() const override { return {port<Number>("numbers")}; }
  void process(const std::string&, const MessagePtr& message, Emitter&) override {
    if (static_cast<const Number&>(*message).value == 5) throw Error("thrower", "", "bad number 5");
  }
};

MVP_REGISTER_MODULE(CountingSource, "test_counting_source");
MVP_REGISTER_MODULE(Scaler, "test_scaler");
MVP_REGISTER_MODULE(Collector, "test_collector");
MVP_REGISTER_MODULE(TextReader, "test_text_reader");
MVP_REGISTER_MODULE(WordReader, "test_word_reader");
MVP_REGISTER_MODULE(Feedback, "test_feedback");
MVP_REGISTER_MODULE(Thrower, "test_thrower");
MVP_REGISTER_MODULE(Corrector, "test_corrector");
MVP_REGISTER_MODULE(CorrectedSink, "test_corrected_sink");

std::vector<int> runGraph(const std::string& yaml, int threads) {
  Collector::seen().clear();
  Config config = Config::fromString(yaml, "graph.yaml");
  PipelineGraph graph(config.root());
  config.rejectUnusedKeys();
  graph.start(RunContext{});
  graph.run(threads, false);
  return Collector::seen();
}

const char* kChain = R"(
modules:
  - {name: src, type: test_counting_source, params: {count: 4}}
  - {name: x3, type: test_scaler, params: {factor: 3}}
  - {name: sink, type: test_collector}
)";

std::string errorOf(const std::string& yaml) {
  try {
    runGraph(yaml, 0);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PipelineGraph, SequentialModeDeliversInAFixedOrder) {
  EXPECT_EQ(runGraph(kChain, 0), (std::vector<int>{1, -3, 2, -6, 3, -9, 4, -12, 0}));
  EXPECT_EQ(runGraph(kChain, 0), runGraph(kChain, 0));
}

TEST(PipelineGraph, ThreadedModeDeliversEverything) {
  std::vector<int> values = runGraph(kChain, 2);
  ASSERT_EQ(values.size(), 9u);
  EXPECT_EQ(values.back(), 0);  // finish after all messages
  std::sort(values.begin(), values.end());
  EXPECT_EQ(values, (std::vector<int>{-12, -9, -6, -3, 0, 1, 2, 3, 4}));
}

TEST(PipelineGraph, DisabledModuleIsRemovedAndTheRestRuns) {
  const std::string yaml = R"(
modules:
  - {name: src, type: test_counting_source, params: {count: 3}}
  - {name: x3, type: test_scaler, enabled: false, params: {factor: 3, anything: 1}}
  - {name: sink, type: test_collector}
)";
  EXPECT_EQ(runGraph(yaml, 0), (std::vector<int>{1, 2, 3, 0}));
}

TEST(PipelineGraph, MissingProducerIsAConstructionError) {
  const std::string message = errorOf(R"(
modules:
  - {name: src, type: test_counting_source}
  - {name: words, type: test_word_reader}
)");
  EXPECT_NE(message.find("module 'words' input 'words' has no producer"), std::string::npos) << message;
}

TEST(PipelineGraph, PortTypeMismatchIsAConstructionError) {
  const std::string message = errorOf(R"(
modules:
  - {name: src, type: test_counting_source}
  - {name: reader, type: test_text_reader}
)");
  EXPECT_NE(message.find("module 'reader' input 'numbers' expects"), std::string::npos) << message;
}

TEST(PipelineGraph, BadModuleEntriesAreNamed) {
  EXPECT_NE(errorOf("modules:\n  - {name: a, type: nope}\n").find("key modules[a].type: unknown module type 'nope'"),
            std::string::npos);
  EXPECT_NE(errorOf("modules:\n  - {name: a, type: test_counting_source}\n  - {name: a, type: test_collector}\n")
                .find("duplicate module name 'a'"),
            std::string::npos);
  EXPECT_NE(errorOf("modules:\n  - {name: s, type: test_collector}\n").find("no enabled source"), std::string::npos);
  EXPECT_NE(errorOf("modules:\n  - {name: s, type: test_counting_source, params: {cuont: 3}}\n")
                .find("key modules[s].params.cuont: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("modules:\n  - {name: x, type: test_scaler}\n").find("modules[x].params.factor: required key"),
            std::string::npos);
}

TEST(PipelineGraph, FeedbackCycleFinishesInThreadedMode) {
  const std::string yaml = R"(
modules:
  - {name: src, type: test_counting_source, params: {count: 200}}
  - {name: x1, type: test_scaler, params: {factor: 1}}
  - {name: back, type: test_feedback}
  - {name: sink, type: test_collector}
)";
  const std::vector<int> threaded = runGraph(yaml, 2);
  const std::vector<int> sequential = runGraph(yaml, 0);
  // Each number n arrives as n and n+1000 on "numbers", and scaled both times.
  EXPECT_EQ(threaded.size(), 200u * 4u + 1u);
  EXPECT_EQ(sequential.size(), threaded.size());
}

TEST(PipelineGraph, AFeedbackInputIsServedAheadOfTheQueuedMessages) {
  const std::string yaml = R"(
modules:
  - {name: src, type: test_counting_source, params: {count: 20}}
  - {name: sink, type: test_corrected_sink}
  - {name: corrector, type: test_corrector, params: {last: 20}}
)";
  Corrector::reset();
  CorrectedSink::seen().clear();
  Config config = Config::fromString(yaml, "graph.yaml");
  PipelineGraph graph(config.root());
  graph.start(RunContext{});
  graph.run(2, false);
  // Numbers 2..20 waited in the sink's queue when the correction came (1 too, unless the sink had taken
  // it already): it is served before them, the numbers in their order.
  std::vector<int> seen = CorrectedSink::seen();
  const auto correction = std::find(seen.begin(), seen.end(), -1000);
  ASSERT_NE(correction, seen.end());
  EXPECT_LE(correction - seen.begin(), 1);
  seen.erase(correction);
  std::vector<int> numbers(20);
  std::iota(numbers.begin(), numbers.end(), 1);
  EXPECT_EQ(seen, numbers);
}

TEST(PipelineGraph, ModuleErrorStopsTheRunInBothModes) {
  const std::string yaml = R"(
modules:
  - {name: src, type: test_counting_source, params: {count: 50}}
  - {name: t, type: test_thrower}
)";
  for (int threads : {0, 2}) {
    Config config = Config::fromString(yaml, "graph.yaml");
    PipelineGraph graph(config.root());
    graph.start(RunContext{});
    EXPECT_THROW(graph.run(threads, false), Error) << threads;
  }
}

}  // namespace
}  // namespace mvp
