#include "cohort/cnl/source_loader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sys/stat.h>

namespace cohort::cnl {

bool FileLoader::load(const std::string& path, std::string* text, std::string* error) {
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  errno = 0;
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    *error = std::strerror(errno);
    return false;
  }
  text->clear();
  char buffer[8192];
  for (;;) {
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, file.get());
    text->append(buffer, got);
    if (got < sizeof buffer) break;
  }
  if (std::ferror(file.get()) != 0) {
    // fopen succeeds on a directory; reading it fails with EISDIR.
    *error = std::strerror(errno != 0 ? errno : EIO);
    return false;
  }
  return true;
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

}  // namespace cohort::cnl
