#pragma once
// ROS 2 bags in the sqlite3 storage (a folder with metadata.yaml and *.db3 files), read as a stream: one
// message in memory at a time, whatever the bag's size. Written on libsqlite3 directly because rosbag2
// is not packaged for Debian 12. The MCAP storage is not read: the Hilti 2026 bags are sqlite3, and an
// MCAP bag is reported as such.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace mvp {

struct BagTopic {
  std::string name;
  std::string type;
  std::string serialization_format;
  std::uint64_t message_count = 0;  // from metadata.yaml (0 when unknown)
};

struct BagMessage {
  std::string topic;
  std::int64_t receive_time_ns = 0;  // the bag's own timestamp (recording time, not the header stamp)
  std::vector<std::uint8_t> data;    // serialized (CDR) message
  std::string context;               // "<file>, <topic> message <n>", for errors
};

class Ros2BagReader {
 public:
  // Opens the bag folder (or a single .db3 file). Without metadata.yaml the .db3 files of the folder are
  // read in name order, with a warning (that is what `ros2 bag reindex` would rebuild).
  explicit Ros2BagReader(const std::string& path);
  ~Ros2BagReader();
  Ros2BagReader(const Ros2BagReader&) = delete;
  Ros2BagReader& operator=(const Ros2BagReader&) = delete;

  const std::vector<BagTopic>& topics() const { return topics_; }
  const BagTopic* topic(const std::string& name) const;
  // Restricts reading to these topics (all when empty); unknown names are an error listing what exists.
  void selectTopics(const std::vector<std::string>& names);
  // The next message in receive-time order within each file; files in order. False at the end.
  bool next(BagMessage* message);
  const std::string& path() const { return path_; }

 private:
  bool openNextFile();
  void closeFile();

  std::string path_;
  std::vector<std::string> files_;
  std::vector<BagTopic> topics_;
  std::vector<std::string> selected_;
  std::size_t next_file_ = 0;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
  std::string current_file_;
  std::vector<std::string> topic_by_id_;  // index = topics.id of the current file
  std::uint64_t read_in_file_ = 0;
};

// Writes a bag in the rosbag2 sqlite3 layout (schema of rosbag2 "jazzy": topics, messages, metadata.yaml).
// For tests and benchmarks; messages must be written in time order per topic.
class Ros2BagWriter {
 public:
  explicit Ros2BagWriter(const std::string& folder);
  ~Ros2BagWriter();
  Ros2BagWriter(const Ros2BagWriter&) = delete;
  Ros2BagWriter& operator=(const Ros2BagWriter&) = delete;

  void addTopic(const std::string& name, const std::string& type);
  void write(const std::string& topic, std::int64_t receive_time_ns, const std::vector<std::uint8_t>& data);
  // Commits and writes metadata.yaml (also done by the destructor).
  void close();

 private:
  std::string folder_;
  std::string file_name_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  std::vector<BagTopic> topics_;
  std::int64_t first_ns_ = 0;
  std::int64_t last_ns_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace mvp
