// describe() and check_overlay(), the code behind `simserver --check`.

#include "cohort/odl/check_overlay.hpp"
#include "cohort/odl/describe.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using cohort::support::Diagnostics;
using cohort::odl::check_overlay;
using namespace cohort::odl;

namespace {

// A file under the system's temporary folder, removed when the test ends.
class TempFile {
 public:
  // The process id keeps runs in other build folders from sharing the file.
  TempFile(const std::string& name, const std::string& text)
      : path_(fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name)) {
    std::ofstream out(path_, std::ios::binary);
    out << text;
  }
  ~TempFile() { fs::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

}  // namespace

TEST_CASE("describe lists the header, the counts by kind and one line per measure") {
  Diagnostics diags;
  Overlay o;
  REQUIRE(parse_overlay("SCENARIO \"Formation Demo\"\nSITE \"Simulation\"\nMISSION-AREA 1000 675\nORIGIN 30 -200\n"
                        "CONTROL MEASURES:\nPP Charlie 50 400\nPP \"0*\" 40 300 4\nOBSTACLE 350 400 8\n"
                        "Boundary \"\" 1.5 2 3 4\nGap Door 10.6 6.9 10.8 6.9 1.5\n"
                        "Object 8.0 7.0 0.85 Fixed \"DarkSeaGreen\"\nATTRACTOR 1 1 0.25\n",
                        "w.ovl", &o, diags));
  CHECK(describe(o) ==
        "file: w.ovl\n"
        "scenario: Formation Demo\n"
        "site: Simulation\n"
        "origin: 30 -200\n"
        "mission area: 1000 x 675\n"
        "maps: -\n"
        "measures: 7 (PP 2, OBSTACLE 1, BOUNDARY 1, GAP 1, ATTRACTOR 1, OBJECT 1)\n"
        "PP \"Charlie\" (50, 400)\n"
        "PP \"0\" (hidden) (40, 300) radius 4\n"
        "OBSTACLE (350, 400) radius 8\n"
        "BOUNDARY \"\" (1.5, 2) (3, 4)\n"
        "GAP \"Door\" (10.6, 6.9) (10.8, 6.9) width 1.5\n"
        "OBJECT (8, 7) radius 0.85 FIXED colour \"DarkSeaGreen\"\n"
        "ATTRACTOR (1, 1) radius 0.25\n");
}

TEST_CASE("describe of an empty overlay writes a dash for each missing header") {
  CHECK(describe(Overlay{}) ==
        "file: -\nscenario: -\nsite: -\norigin: -\nmission area: -\nmaps: -\nmeasures: 0\n");
}

TEST_CASE("check_overlay returns 0 and prints the description of a valid overlay") {
  std::ostringstream out, err;
  const TempFile g("cohort_odl_check_ok2.ovl", "LOAD-MAP x.mapinfo\nCONTROL MEASURES:\nPP Charlie 50 400\n");
  CHECK(check_overlay(g.path(), out, err) == 0);
  CHECK(err.str().empty());
  CHECK(out.str() == "file: " + g.path() +
                         "\nscenario: -\nsite: -\norigin: -\nmission area: -\nmaps: x.mapinfo\nmeasures: 1 (PP 1)\n"
                         "PP \"Charlie\" (50, 400)\n");
}

TEST_CASE("check_overlay returns 1 and prints every diagnostic when the overlay has errors") {
  const TempFile f("cohort_odl_check_bad.ovl", "CONTROL MEASURES:\nPP Charlie 50 400\nFOO 1\nPP Delta 1\n");
  std::ostringstream out, err;
  CHECK(check_overlay(f.path(), out, err) == 1);
  CHECK(out.str().empty());
  CHECK(err.str() == f.path() + ":3:1: error: unknown statement 'FOO'\nFOO 1\n^\n" + f.path() +
                         ":4:10: error: PP 'Delta' has a point with only one number (1 number in all): "
                         "PP name x y [radius]\nPP Delta 1\n         ^\n");
}

TEST_CASE("check_overlay returns 0 with warnings on err when the overlay is valid but repeats a name") {
  const TempFile f("cohort_odl_check_warn.ovl", "CONTROL MEASURES:\nPP a 1 2\nPP A 3 4\n");
  std::ostringstream out, err;
  CHECK(check_overlay(f.path(), out, err) == 0);
  CHECK(err.str() == f.path() + ":3:1: warning: PP 'A' is defined again; missions refer to the first\nPP A 3 4\n^\n" +
                         f.path() + ":2:1: note: first defined here\nPP a 1 2\n^\n");
  CHECK(out.str().find("measures: 2 (PP 2)\n") != std::string::npos);
}

TEST_CASE("check_overlay returns 2 and names the path when the file cannot be read") {
  std::ostringstream out, err;
  CHECK(check_overlay("/nonexistent-cohort-dir/w.ovl", out, err) == 2);
  CHECK(out.str().empty());
  CHECK(err.str() ==
        "/nonexistent-cohort-dir/w.ovl: error: cannot read '/nonexistent-cohort-dir/w.ovl': No such file or directory\n");
}
