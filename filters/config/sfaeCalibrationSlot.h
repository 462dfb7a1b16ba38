// When a filter reads its calibration files again: one rule for every filter that reads them
// (vtkSFAEFapDeformFilter's four, each effect filter's one), kept here so it is written once.
//
// The files are read when the filter first needs them and again
//   - when a file name changes,
//   - when a file's modification time on disk changes (an edited calibration shows on the next
//     update: the viewer's live tuning), or
//   - after reload() (the filters' ReloadCalibration()),
// and after a failed read on every update until one succeeds. The times compared are the ones
// taken before reading, so an edit that lands while the file is read is seen next time.
// Editing a file does not Modified() the filter: the pipeline must run again (Modified(), a new
// FAP value) for the filter to look at the file.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sfae
{

class CalibrationSlot
{
public:
  /// Calls `read` when `files` must be read by the rule above, else nothing. `read` throws on a
  /// bad file (sfae::InputError: the file, the line, what was expected); its message is returned
  /// and nothing counts as read, so the next call reads again.
  std::optional<std::string> ensure(const std::vector<std::string>& files,
                                    const std::function<void()>& read);

  /// The next ensure() reads, whatever the files' names and times.
  void reload() { this->Loaded = false; }

  /// Whether the last ensure() left the files read.
  bool loaded() const { return this->Loaded; }

  /// Changes with every successful read, so the caches built from a calibration can tell that
  /// it is a new one.
  unsigned long stamp() const { return this->Stamp; }

private:
  struct FileState
  {
    std::string name;
    bool exists = false;
    std::filesystem::file_time_type time{};
    bool operator==(const FileState& o) const
    {
      return name == o.name && exists == o.exists && time == o.time;
    }
  };
  static std::vector<FileState> stateOf(const std::vector<std::string>& files);

  std::vector<FileState> Read; // the files as they were when last read
  bool Loaded = false;
  unsigned long Stamp = 0;
};

} // namespace sfae
