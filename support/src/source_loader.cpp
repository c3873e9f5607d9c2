#include "cohort/support/source_loader.hpp"

#include "cohort/support/read_file.hpp"

#include <sys/stat.h>

namespace cohort::support {

bool FileLoader::load(const std::string& path, std::string* text, std::string* error) {
  return read_file(path, text, error);
}

bool FileLoader::exists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

bool MemoryLoader::load(const std::string& path, std::string* text, std::string* error) {
  const auto it = files_.find(path);
  if (it == files_.end()) {
    *error = "No such file or directory";
    return false;
  }
  *text = it->second;
  return true;
}

}  // namespace cohort::support
