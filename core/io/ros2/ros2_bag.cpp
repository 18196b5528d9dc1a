#include "core/io/ros2/ros2_bag.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <spdlog/spdlog.h>

#include "core/config/yaml_file.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

std::string sqliteMessage(sqlite3* db) { return db ? sqlite3_errmsg(db) : "out of memory"; }

struct Metadata {
  std::vector<std::string> files;
  std::map<std::string, std::uint64_t> counts;
};

Metadata parseMetadata(const fs::path& folder, const std::string& path);

Metadata readMetadata(const fs::path& folder) {
  const std::string path = (folder / "metadata.yaml").string();
  try {
    return parseMetadata(folder, path);
  } catch (const YAML::Exception& e) {
    throw Error(path, e.mark.is_null() ? "" : lineLocation(e.mark.line + 1), "malformed rosbag2 metadata: " + e.msg);
  }
}

Metadata parseMetadata(const fs::path& folder, const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  const YAML::Node info = root["rosbag2_bagfile_information"];
  if (!info || !info.IsMap()) throw Error(path, "", "not a rosbag2 metadata file (no rosbag2_bagfile_information)");
  const std::string storage = info["storage_identifier"] ? info["storage_identifier"].as<std::string>() : "";
  if (storage != "sqlite3") {
    throw Error(path, "key storage_identifier", "storage '" + storage + "' is not supported (only sqlite3 bags are read)");
  }
  if (info["compression_format"] && !info["compression_format"].as<std::string>().empty()) {
    throw Error(path, "key compression_format", "compressed bags are not supported; decompress it first "
                                                "(ros2 bag convert)");
  }
  Metadata metadata;
  if (info["relative_file_paths"]) {
    for (const auto& file : info["relative_file_paths"]) metadata.files.push_back((folder / file.as<std::string>()).string());
  }
  if (info["topics_with_message_counts"]) {
    for (const auto& entry : info["topics_with_message_counts"]) {
      metadata.counts[entry["topic_metadata"]["name"].as<std::string>()] = entry["message_count"].as<std::uint64_t>();
    }
  }
  if (metadata.files.empty()) throw Error(path, "key relative_file_paths", "the bag lists no storage file");
  return metadata;
}

std::vector<std::string> db3FilesIn(const fs::path& folder) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".db3") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void exec(sqlite3* db, const std::string& sql, const std::string& file) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string reason = message ? message : sqliteMessage(db);
    sqlite3_free(message);
    throw Error(file, "", "sqlite: " + reason);
  }
}

std::string columnText(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

// ------------------------------------------------------------------------ reader

Ros2BagReader::Ros2BagReader(const std::string& path) : path_(path) {
  const fs::path location(path);
  if (!fs::exists(location)) throw Error(path, "", "bag not found");
  if (fs::is_regular_file(location)) {
    if (location.extension() == ".mcap") throw Error(path, "", "MCAP bags are not supported (only sqlite3 .db3)");
    files_ = {path};
  } else if (fs::exists(location / "metadata.yaml")) {
    const Metadata metadata = readMetadata(location);
    files_ = metadata.files;
    for (const auto& [name, count] : metadata.counts) topics_.push_back({name, "", "", count});
  } else {
    files_ = db3FilesIn(location);
    if (files_.empty()) throw Error(path, "", "not a ROS 2 bag: no metadata.yaml and no .db3 file");
    spdlog::warn("{}: no metadata.yaml, reading the {} .db3 file(s) of the folder in name order", path, files_.size());
  }
  for (const std::string& file : files_) {
    if (!fs::exists(file)) throw Error(file, "", "storage file listed in metadata.yaml is missing");
  }
  // Types come from the storage's topics table (metadata.yaml may lack them); read every file's table.
  for (const std::string& file : files_) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      const std::string reason = sqliteMessage(db);
      sqlite3_close(db);
      throw Error(file, "", "cannot open: " + reason);
    }
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT name, type, serialization_format FROM topics", -1, &statement, nullptr) != SQLITE_OK) {
      const std::string reason = sqliteMessage(db);
      sqlite3_close(db);
      throw Error(file, "", "not a rosbag2 sqlite file (" + reason + ")");
    }
    int rc;
    while ((rc = sqlite3_step(statement)) == SQLITE_ROW) {
      const std::string name = columnText(statement, 0);
      auto it = std::find_if(topics_.begin(), topics_.end(), [&](const BagTopic& t) { return t.name == name; });
      if (it == topics_.end()) it = topics_.insert(topics_.end(), BagTopic{name, "", "", 0});
      it->type = columnText(statement, 1);
      it->serialization_format = columnText(statement, 2);
    }
    const std::string reason = sqliteMessage(db);
    sqlite3_finalize(statement);
    sqlite3_close(db);
    if (rc != SQLITE_DONE) throw Error(file, "", "cannot read the topics table: " + reason);
  }
}

Ros2BagReader::~Ros2BagReader() { closeFile(); }

const BagTopic* Ros2BagReader::topic(const std::string& name) const {
  for (const BagTopic& t : topics_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

void Ros2BagReader::selectTopics(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (!topic(name)) {
      std::string known;
      for (const BagTopic& t : topics_) known += (known.empty() ? "" : ", ") + t.name;
      throw Error(path_, "", "topic '" + name + "' is not in the bag; it has: " + (known.empty() ? "(none)" : known));
    }
  }
  selected_ = names;
}

void Ros2BagReader::closeFile() {
  if (statement_) sqlite3_finalize(statement_);
  if (db_) sqlite3_close(db_);
  statement_ = nullptr;
  db_ = nullptr;
}

bool Ros2BagReader::openNextFile() {
  closeFile();
  if (next_file_ >= files_.size()) return false;
  current_file_ = files_[next_file_++];
  read_in_file_ = 0;
  if (sqlite3_open_v2(current_file_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    throw Error(current_file_, "", "cannot open: " + sqliteMessage(db_));
  }
  topic_by_id_.clear();
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT id, name FROM topics", -1, &statement, nullptr) != SQLITE_OK) {
    throw Error(current_file_, "", "not a rosbag2 sqlite file (" + sqliteMessage(db_) + ")");
  }
  while (sqlite3_step(statement) == SQLITE_ROW) {
    const auto id = static_cast<std::size_t>(sqlite3_column_int64(statement, 0));
    if (id >= topic_by_id_.size()) topic_by_id_.resize(id + 1);
    topic_by_id_[id] = columnText(statement, 1);
  }
  sqlite3_finalize(statement);
  // The timestamp index rosbag2 creates makes this ordered scan a stream, without a sort in memory.
  const std::string sql = "SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
    throw Error(current_file_, "", "cannot read messages: " + sqliteMessage(db_));
  }
  return true;
}

bool Ros2BagReader::next(BagMessage* message) {
  while (true) {
    if (!statement_ && !openNextFile()) return false;
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_DONE) {
      closeFile();
      continue;
    }
    if (rc != SQLITE_ROW) {
      throw Error(current_file_, "message " + std::to_string(read_in_file_ + 1),
                  "cannot read (truncated or corrupt bag?): " + sqliteMessage(db_));
    }
    ++read_in_file_;
    const auto id = static_cast<std::size_t>(sqlite3_column_int64(statement_, 0));
    const std::string& name = id < topic_by_id_.size() ? topic_by_id_[id] : std::string();
    if (name.empty()) {
      throw Error(current_file_, "message " + std::to_string(read_in_file_), "refers to unknown topic id " + std::to_string(id));
    }
    if (!selected_.empty() && std::find(selected_.begin(), selected_.end(), name) == selected_.end()) continue;
    message->topic = name;
    message->receive_time_ns = sqlite3_column_int64(statement_, 1);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(statement_, 2));
    const int size = sqlite3_column_bytes(statement_, 2);
    message->data.assign(blob, blob + size);
    message->context = current_file_ + ", " + name + " message " + std::to_string(read_in_file_);
    return true;
  }
}

// ------------------------------------------------------------------------ writer

Ros2BagWriter::Ros2BagWriter(const std::string& folder) : folder_(folder) {
  fs::create_directories(folder);
  file_name_ = fs::path(folder).filename().string() + "_0.db3";
  const std::string file = (fs::path(folder) / file_name_).string();
  fs::remove(file);
  if (sqlite3_open(file.c_str(), &db_) != SQLITE_OK) throw Error(file, "", "cannot create: " + sqliteMessage(db_));
  exec(db_,
       "PRAGMA journal_mode=MEMORY; PRAGMA synchronous=OFF;"
       "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
       "INSERT INTO schema VALUES (4, 'jazzy');"
       "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);"
       "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
       "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL, type_description_hash TEXT NOT NULL);"
       "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL, encoding TEXT NOT NULL, "
       "encoded_message_definition TEXT NOT NULL, type_description_hash TEXT NOT NULL);"
       "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
       "data BLOB NOT NULL);"
       "CREATE INDEX timestamp_idx ON messages (timestamp ASC);"
       "BEGIN TRANSACTION;",
       file);
  if (sqlite3_prepare_v2(db_, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)", -1, &insert_,
                         nullptr) != SQLITE_OK) {
    throw Error(file, "", "sqlite: " + sqliteMessage(db_));
  }
}

Ros2BagWriter::~Ros2BagWriter() {
  try {
    close();
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
  }
}

void Ros2BagWriter::addTopic(const std::string& name, const std::string& type) {
  topics_.push_back({name, type, "cdr", 0});
  const std::string sql = "INSERT INTO topics (id, name, type, serialization_format, offered_qos_profiles, "
                          "type_description_hash) VALUES (" +
                          std::to_string(topics_.size()) + ", '" + name + "', '" + type + "', 'cdr', '', '')";
  exec(db_, sql, folder_);
}

void Ros2BagWriter::write(const std::string& topic, std::int64_t receive_time_ns, const std::vector<std::uint8_t>& data) {
  const auto it = std::find_if(topics_.begin(), topics_.end(), [&](const BagTopic& t) { return t.name == topic; });
  if (it == topics_.end()) throw Error(folder_, "", "write to undeclared topic " + topic);
  ++it->message_count;
  if (count_ == 0) first_ns_ = receive_time_ns;
  first_ns_ = std::min(first_ns_, receive_time_ns);
  last_ns_ = std::max(last_ns_, receive_time_ns);
  ++count_;
  sqlite3_bind_int64(insert_, 1, static_cast<sqlite3_int64>(it - topics_.begin() + 1));
  sqlite3_bind_int64(insert_, 2, receive_time_ns);
  sqlite3_bind_blob(insert_, 3, data.data(), static_cast<int>(data.size()), SQLITE_STATIC);
  if (sqlite3_step(insert_) != SQLITE_DONE) throw Error(folder_, "", "sqlite insert: " + sqliteMessage(db_));
  sqlite3_reset(insert_);
}

void Ros2BagWriter::close() {
  if (!db_) return;
  sqlite3_finalize(insert_);
  insert_ = nullptr;
  exec(db_, "COMMIT;", folder_);
  sqlite3_close(db_);
  db_ = nullptr;
  std::ofstream meta(fs::path(folder_) / "metadata.yaml");
  meta << "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: sqlite3\n"
       << "  duration:\n    nanoseconds: " << (last_ns_ - first_ns_) << "\n"
       << "  starting_time:\n    nanoseconds_since_epoch: " << first_ns_ << "\n"
       << "  message_count: " << count_ << "\n  topics_with_message_counts:\n";
  for (const BagTopic& t : topics_) {
    meta << "    - topic_metadata:\n        name: " << t.name << "\n        type: " << t.type
         << "\n        serialization_format: cdr\n        offered_qos_profiles: \"\"\n"
         << "      message_count: " << t.message_count << "\n";
  }
  meta << "  compression_format: \"\"\n  compression_mode: \"\"\n  relative_file_paths:\n    - " << file_name_ << "\n";
}

}  // namespace mvp
