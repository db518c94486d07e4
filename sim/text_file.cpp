#include "sim/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace posebench::sim {

namespace fs = std::filesystem;

bool ReadTextFile(const std::string& path, std::string* text, std::string* error) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    *error = path + ": no such file";
    return false;
  }
  if (fs::is_directory(status)) {
    *error = path + ": is a folder, expected a file";
    return false;
  }
  if (fs::is_regular_file(status) && static_cast<long long>(fs::file_size(path, ec)) > kMaxTextFileBytes) {
    *error = path + ": is larger than 1 GiB, too large for this kind of file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open file";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    *error = path + ": cannot read file";
    return false;
  }
  *text = ss.str();
  return true;
}

bool WriteTextFile(const std::string& path, const std::string& text, std::string* error) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) {
      *error = tmp + ": cannot write";
      return false;
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    *error = "cannot move " + tmp + " to " + path + ": " + ec.message();
    return false;
  }
  return true;
}

}  // namespace posebench::sim
