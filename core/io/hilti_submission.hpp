#pragma once
// Hilti challenge submission: one TUM file per run, named by sequence, in a zip.
#include <string>
#include <vector>

namespace mvp {

struct SubmissionEntry {
  std::string run_dir;
  std::string sequence;   // file name without .txt
  std::size_t poses = 0;
  std::size_t frames = 0;  // cam0 images the run saw (run.json)
  double coverage() const { return frames ? static_cast<double>(poses) / static_cast<double>(frames) : 0.0; }
};

// Reads each run folder (trajectory.tum, run.json). The sequence name is `names[i]` when given, else the
// run's dataset folder name (run.json "dataset").
std::vector<SubmissionEntry> collectSubmission(const std::vector<std::string>& run_dirs,
                                               const std::vector<std::string>& names);
// Writes the zip atomically; warns for names outside the Hilti pattern and coverage below 99%.
void writeSubmission(const std::vector<SubmissionEntry>& entries, const std::string& zip_path);

}  // namespace mvp
