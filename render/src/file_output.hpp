#pragma once
// Writing picture bytes to a file, with errors that name the file and the reason.

#include <cstdio>
#include <string>
#include <string_view>

namespace cohort::render {

/// An open output file; closes on destruction. Not copyable.
class OutputFile {
 public:
  /// Opens `path` for writing; on failure `ok()` is false and `error()` says why
  /// ("<what>: cannot open '<path>' for writing: <reason>").
  OutputFile(std::string_view what, const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  bool ok() const { return file_ != nullptr && error_.empty(); }
  const std::string& error() const { return error_; }
  /// Appends bytes; a failure is kept in `error()`.
  bool write(const void* data, std::size_t size);
  /// Flushes and closes; false with `error()` set when that fails.
  bool close();

 private:
  std::string what_;
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string error_;
};

}  // namespace cohort::render
