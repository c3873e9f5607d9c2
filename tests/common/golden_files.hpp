#pragma once
// The golden tests' files (tests/<language>/testdata): a file's bytes, and the test
// files of a folder whose names start with a prefix ("fail_", "ok_"), sorted.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cohort::test {

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The files of `dir` named `prefix`... with `extension` (".cdl"), sorted by name.
inline std::vector<std::filesystem::path> golden_files(const std::filesystem::path& dir, const std::string& prefix,
                                                       const std::string& extension) {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && entry.path().extension() == extension) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace cohort::test
