// Picture files opened, written and closed with their errors kept.

#include "file_output.hpp"

#include <cerrno>
#include <cstring>

namespace cohort::render {

OutputFile::OutputFile(std::string_view what, const std::string& path) : what_(what), path_(path) {
  errno = 0;
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) error_ = what_ + ": cannot open '" + path_ + "' for writing: " + std::strerror(errno);
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

bool OutputFile::write(const void* data, std::size_t size) {
  if (!ok()) return false;
  errno = 0;
  if (std::fwrite(data, 1, size, file_) != size) {
    error_ = what_ + ": cannot write '" + path_ + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

bool OutputFile::close() {
  if (!file_) return false;
  errno = 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed && error_.empty()) error_ = what_ + ": cannot finish writing '" + path_ + "': " + std::strerror(errno);
  return error_.empty();
}

}  // namespace cohort::render
