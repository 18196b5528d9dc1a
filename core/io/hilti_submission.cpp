#include "core/io/hilti_submission.hpp"

#include <zip.h>

#include <filesystem>
#include <regex>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

std::string folderName(const std::string& path) {
  fs::path p = fs::path(path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

}  // namespace

std::vector<SubmissionEntry> collectSubmission(const std::vector<std::string>& run_dirs,
                                               const std::vector<std::string>& names) {
  if (!names.empty() && names.size() != run_dirs.size()) {
    throw Error("submit", "", "--names must give one name per run (" + std::to_string(run_dirs.size()) + ")");
  }
  std::vector<SubmissionEntry> entries;
  for (std::size_t i = 0; i < run_dirs.size(); ++i) {
    SubmissionEntry entry;
    entry.run_dir = run_dirs[i];
    const nlohmann::json run = readJsonFile((fs::path(run_dirs[i]) / "run.json").string());
    entry.frames = run.value("frames", std::size_t{0});
    entry.sequence = names.empty() ? folderName(run.value("dataset", run_dirs[i])) : names[i];
    entry.poses = readTum((fs::path(run_dirs[i]) / "trajectory.tum").string()).size();
    for (const SubmissionEntry& other : entries) {
      if (other.sequence == entry.sequence) {
        throw Error(run_dirs[i], "", "sequence '" + entry.sequence + "' is already given by " + other.run_dir);
      }
    }
    entries.push_back(entry);
  }
  return entries;
}

void writeSubmission(const std::vector<SubmissionEntry>& entries, const std::string& zip_path) {
  static const std::regex kHiltiName(R"(floor_[A-Za-z0-9]+_\d{4}-\d{2}-\d{2}_run_\d+)");
  const std::string temporary = zip_path + ".tmp";
  int error = 0;
  zip_t* archive = zip_open(temporary.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (!archive) throw Error(zip_path, "", "cannot create the zip (libzip error " + std::to_string(error) + ")");
  for (const SubmissionEntry& entry : entries) {
    if (!std::regex_match(entry.sequence, kHiltiName)) {
      spdlog::warn("{}: '{}' is not a Hilti sequence name (floor_X_YYYY-MM-DD_run_Z)", entry.run_dir, entry.sequence);
    }
    if (entry.coverage() < 0.99) {
      spdlog::warn("{}: {} poses for {} images ({:.1f}% coverage): below 99% the run scores 0", entry.run_dir,
                   entry.poses, entry.frames, 100.0 * entry.coverage());
    }
    const std::string source_path = (fs::path(entry.run_dir) / "trajectory.tum").string();
    zip_source_t* source = zip_source_file(archive, source_path.c_str(), 0, -1);
    if (!source || zip_file_add(archive, (entry.sequence + ".txt").c_str(), source, ZIP_FL_OVERWRITE) < 0) {
      if (source) zip_source_free(source);
      const std::string reason = zip_strerror(archive);
      zip_discard(archive);
      throw Error(source_path, "", "cannot add to the zip: " + reason);
    }
  }
  if (zip_close(archive) < 0) {
    const std::string reason = zip_strerror(archive);
    zip_discard(archive);
    throw Error(zip_path, "", "cannot write the zip: " + reason);
  }
  std::error_code ec;
  fs::rename(temporary, zip_path, ec);
  if (ec) throw Error(zip_path, "", "cannot replace the file: " + ec.message());
}

}  // namespace mvp
