#include "sim/sequence/staged_folder.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace posebench::sim {

namespace fs = std::filesystem;

StagedFolder::~StagedFolder() {
  if (!committed_ && !tmp_dir_.empty()) {
    std::error_code ec;
    fs::remove_all(tmp_dir_, ec);
  }
}

std::unique_ptr<StagedFolder> StagedFolder::Open(const std::string& dir, bool overwrite,
                                                 std::string* error) {
  if (fs::exists(dir) && !overwrite) {
    *error = dir + ": already exists (pass --overwrite to replace it)";
    return nullptr;
  }
  std::unique_ptr<StagedFolder> f(new StagedFolder());
  f->dir_ = fs::path(dir).lexically_normal().string();
  while (f->dir_.size() > 1 && f->dir_.back() == '/') f->dir_.pop_back();
  f->tmp_dir_ = f->dir_ + ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(f->tmp_dir_, ec);
  fs::create_directories(f->tmp_dir_, ec);
  if (ec) {
    *error = f->tmp_dir_ + ": cannot create folder: " + ec.message();
    f->tmp_dir_.clear();
    return nullptr;
  }
  return f;
}

bool StagedFolder::Commit(std::string* error) {
  std::error_code ec;
  if (!fs::path(dir_).parent_path().empty()) fs::create_directories(fs::path(dir_).parent_path(), ec);
  const std::string old_dir = dir_ + ".old-" + std::to_string(::getpid());
  const bool replacing = fs::exists(dir_);
  if (replacing) {
    fs::rename(dir_, old_dir, ec);
    if (ec) {
      *error = dir_ + ": cannot move the existing folder aside: " + ec.message();
      return false;
    }
  }
  fs::rename(tmp_dir_, dir_, ec);
  if (ec) {
    *error = "cannot move " + tmp_dir_ + " to " + dir_ + ": " + ec.message();
    if (replacing) fs::rename(old_dir, dir_, ec);
    return false;
  }
  if (replacing) fs::remove_all(old_dir, ec);
  committed_ = true;
  return true;
}

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) {
      *error = path + ": write failed";
      std::error_code ec;
      fs::remove(tmp, ec);
      return false;
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    *error = path + ": cannot move the written file into place: " + ec.message();
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace posebench::sim
