// A folder that appears whole or not at all: everything is written into a temporary sibling
// (DIR.tmp-PID) and moved into place by Commit(); replacing an existing DIR is two renames
// (DIR -> DIR.old-PID, tmp -> DIR), so DIR never holds half of anything. A StagedFolder
// destroyed before Commit() removes its temporary folder.
#pragma once

#include <memory>
#include <string>

namespace posebench::sim {

class StagedFolder {
 public:
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Creates the temporary folder. Fails when dir exists and overwrite is false.
  static std::unique_ptr<StagedFolder> Open(const std::string& dir, bool overwrite,
                                            std::string* error);
  /// Where to write until Commit().
  const std::string& staging_path() const { return tmp_dir_; }
  const std::string& final_path() const { return dir_; }
  bool Commit(std::string* error);

 private:
  StagedFolder() = default;
  std::string dir_, tmp_dir_;
  bool committed_ = false;
};

/// Writes text to path through a temporary file and a rename (a reader never sees half a file).
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace posebench::sim
