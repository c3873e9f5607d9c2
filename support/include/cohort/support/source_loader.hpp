#pragma once
/// How the compilers (cnlc, cdlc) read their source files: through an interface, so
/// tests and the fuzzers compile from memory and the tools from disk.

#include <map>
#include <string>

namespace cohort::support {

/// Where source files come from.
class SourceLoader {
 public:
  virtual ~SourceLoader() = default;
  /// The text of `path` in `*text`; false with the reason in `*error`.
  virtual bool load(const std::string& path, std::string* text, std::string* error) = 0;
  /// Whether `path` names something load() could read (for the search of `use`).
  virtual bool exists(const std::string& path) = 0;
};

/// Reads files from disk.
class FileLoader final : public SourceLoader {
 public:
  bool load(const std::string& path, std::string* text, std::string* error) override;
  bool exists(const std::string& path) override;
};

/// Serves files from a map of path to text.
class MemoryLoader final : public SourceLoader {
 public:
  void add(std::string path, std::string text) { files_[std::move(path)] = std::move(text); }
  bool load(const std::string& path, std::string* text, std::string* error) override;
  bool exists(const std::string& path) override { return files_.count(path) != 0; }

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace cohort::support
