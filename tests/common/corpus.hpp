#pragma once
// The original MissionLab files (the corpus, beside the repository, never in it), for
// the tests that read them: the corpus folder, or a skip. A test binary that includes
// this is registered with `cohort_add_test(... CORPUS)` (tests/CMakeLists.txt), which
// gives it COHORT_CORPUS_DIR and tells ctest that a test printing kCorpusSkipped was
// skipped. Under CI (CI=true) a missing corpus fails the test instead, so CI always
// runs them.

#include "ci.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

namespace cohort::test {

// What a skipped test prints; ctest's SKIP_REGULAR_EXPRESSION (tests/CMakeLists.txt).
inline constexpr std::string_view kCorpusSkipped = "skipped: the MissionLab corpus is not at ";

// The corpus folder when it is there. When it is not, the test case must return at
// once: outside CI this prints why it was skipped (ctest then counts it skipped);
// under CI it fails the test case.
inline std::optional<std::filesystem::path> corpus_or_skip() {
  const std::filesystem::path dir(COHORT_CORPUS_DIR);
  if (std::filesystem::is_directory(dir / "mlab-2.0_demos")) return dir;
  const std::string why = "configure with -D COHORT_CORPUS_DIR=<folder> to say where it is";
  if (running_in_ci()) FAIL("the MissionLab corpus is not at " << dir.string() << ", and CI=true: CI runs every "
                            "corpus test, so a missing corpus fails them; " << why);
  std::cout << kCorpusSkipped << dir.string() << " (" << why << "; CI=true makes this a failure)" << std::endl;
  return std::nullopt;
}

}  // namespace cohort::test
