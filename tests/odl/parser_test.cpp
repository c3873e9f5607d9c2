// The ODL parser fed strings: what it reads, and its whole rendered diagnostics.

#include "cohort/odl/diagnostic_kinds.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/runtime/rng.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

using cohort::support::Diagnostics;
using cohort::support::Severity;
using namespace cohort::odl;

namespace {

struct Parsed {
  bool ok = false;
  Overlay overlay;
  Diagnostics diags;
};

Parsed parse(const std::string& text) {
  Parsed p;
  p.ok = parse_overlay(text, "t.ovl", &p.overlay, p.diags);
  return p;
}

// Parses text that must be valid, with no diagnostic of any kind.
Overlay clean(const std::string& text) {
  Parsed p = parse(text);
  INFO(p.diags.render());
  REQUIRE(p.ok);
  REQUIRE(p.diags.all().empty());
  return std::move(p.overlay);
}

// The rendered diagnostics of text that must have errors.
std::string errors(const std::string& text) {
  const Parsed p = parse(text);
  CHECK_FALSE(p.ok);
  CHECK(p.diags.has_errors());
  return p.diags.render();
}

const std::string kHead = "CONTROL MEASURES:\n";

}  // namespace

TEST_CASE("keywords are read whatever their case, names keep theirs") {
  const Overlay o = clean("scenario \"S\"\nSite \"T\"\norigin 1 2\nMission-Area 3 4\ncontrol measures:\n"
                          "pp Charlie 1 2\nPp DELTA 3 4\nobstacle 5 6 1\nBoundary Top 0 0 1 1\n");
  CHECK(o.scenario == "S");
  CHECK(o.site == "T");
  CHECK(*o.origin == Vec2(1, 2));
  CHECK(*o.mission_area == Vec2(3, 4));
  REQUIRE(o.measures.size() == 4);
  CHECK(o.measures[0].kind == MeasureKind::pp);
  CHECK(o.measures[0].name == "Charlie");
  CHECK(o.measures[1].name == "DELTA");
  CHECK(o.measures[2].kind == MeasureKind::obstacle);
  CHECK(o.measures[3].kind == MeasureKind::boundary);
}

TEST_CASE("keyword() names every kind as ODL writes it, and the parser reads each back") {
  const std::vector<std::pair<MeasureKind, std::string>> statements{
      {MeasureKind::pp, "a 1 2"},          {MeasureKind::obstacle, "1 2 3"}, {MeasureKind::boundary, "a 1 2 3 4"},
      {MeasureKind::aa, "a 1 2"},          {MeasureKind::bp, "a 1 2"},       {MeasureKind::obj, "a 1 2"},
      {MeasureKind::atk, "a 1 2"},         {MeasureKind::axis, "a 1 2 3 4"}, {MeasureKind::gap, "a 1 2 3 4"},
      {MeasureKind::pl, "a 1 2 3 4"},      {MeasureKind::ldlc, "a 1 2 3 4"}, {MeasureKind::sp, "a 1 2"},
      {MeasureKind::attractor, "1 2 3"},   {MeasureKind::basket, "1 2 3"},   {MeasureKind::object, "1 2 3 fixed red"},
      {MeasureKind::wall, "1 2 3 4"},      {MeasureKind::room, "a 1 2 3 4 5 6"},
      {MeasureKind::door, "a 1 2 3 4"},    {MeasureKind::hallway, "a 1 2 3 4 5"},
  };
  const std::vector<std::string> words{"PP",   "OBSTACLE", "BOUNDARY", "AA",        "BP",     "OBJ",    "ATK",
                                       "AXIS", "GAP",      "PL",       "LDLC",      "SP",     "ATTRACTOR",
                                       "BASKET", "OBJECT", "WALL",     "ROOM",      "DOOR",   "HALLWAY"};
  REQUIRE(statements.size() == words.size());
  for (std::size_t i = 0; i < statements.size(); ++i) {
    const auto& [kind, rest] = statements[i];
    INFO(words[i]);
    CHECK(keyword(kind) == words[i]);
    const Overlay o = clean(kHead + std::string(keyword(kind)) + " " + rest + "\n");
    REQUIRE(o.measures.size() == 1);
    CHECK(o.measures[0].kind == kind);
    CHECK(o.count(kind) == 1);
  }
}

TEST_CASE("a trailing star hides a label, bare or quoted, and is not part of the name") {
  const Overlay o = clean(kHead + "PP \"0*\" 40 300 4\nPP Start* 1 2\nBoundary \"Hallway*\" 0 0 1 1\nPP Seen 3 4\n");
  CHECK(o.measures[0].name == "0");
  CHECK(o.measures[0].hidden);
  CHECK(o.measures[1].name == "Start");
  CHECK(o.measures[1].hidden);
  CHECK(o.measures[2].name == "Hallway");
  CHECK(o.measures[2].hidden);
  CHECK_FALSE(o.measures[3].hidden);
  CHECK(o.find(MeasureKind::pp, "start") == &o.measures[1]);
  CHECK(o.find(MeasureKind::pp, "Start*") == nullptr);
}

TEST_CASE("quoted names keep their blanks and apostrophes, and may be empty") {
  const Overlay o = clean(kHead + "Boundary \"County Gov't Ctr\" 220 430 325 430\nBoundary \"\" 1 2 3 4\n"
                                  "Boundary \"\" 5 6 7 8\nPP \"EOD Area\" 8.0 1.0 0.5\n");
  CHECK(o.measures[0].name == "County Gov't Ctr");
  CHECK(o.measures[1].name.empty());
  CHECK(o.measures[2].name.empty());  // Unnamed measures never clash.
  CHECK(o.find(MeasureKind::pp, "eod area") != nullptr);
  CHECK(o.count(MeasureKind::boundary) == 3);
}

TEST_CASE("a comment runs from -- to the end of the line, also inside a point list and after a number") {
  const Overlay o = clean("-- header comment\nORIGIN 30 0 -- the origin\nCONTROL MEASURES: -- here\n"
                          "AA AA1 0 200 -- first\n"
                          "   -- a line of comment only\n"
                          "       50 200--no blank before it\n"
                          "-- PP Ghost 1 2\n");
  REQUIRE(o.measures.size() == 1);
  REQUIRE(o.measures[0].points.size() == 2);
  CHECK(o.measures[0].points[1] == Vec2(50, 200));
  CHECK(o.find(MeasureKind::pp, "Ghost") == nullptr);
}

TEST_CASE("numbers take a sign, a decimal point and an exponent") {
  const Overlay o = clean(kHead + "PP a +1.5 -2e1\nPP b .5 -.25\nPP c 1E2 0.0\nPP d -0 7. 1e-3\n");
  CHECK(o.measures[0].points[0] == Vec2(1.5, -20));
  CHECK(o.measures[1].points[0] == Vec2(0.5, -0.25));
  CHECK(o.measures[2].points[0] == Vec2(100, 0));
  CHECK(o.measures[3].points[0] == Vec2(0, 7));
  CHECK(*o.measures[3].size == 0.001);
}

TEST_CASE("a point list continues over lines that start with a number, and a line starting with a word ends it") {
  const Overlay o = clean(kHead + "AA AA1 0 200\n       50 200\n\n  50 160\n 0 160\nPP Next 1 2\n");
  REQUIRE(o.measures.size() == 2);
  REQUIRE(o.measures[0].points.size() == 4);
  CHECK(o.measures[0].points[3] == Vec2(0, 160));
  CHECK(o.measures[1].line == 7);
  CHECK(o.measures[1].column == 1);
}

TEST_CASE("an odd count of numbers makes the last the radius of PP, BP, OBJ and ATK") {
  const Overlay o = clean(kHead + "PP p 1 2\nPP q 1 2 3\nBP b 1 2 3 4\nBP c 1 2 3 4 5\nOBJ o 1 2 9\n"
                                  "ATK k 1 2 3 4 0.5\nATK m 1 2\n");
  CHECK_FALSE(o.measures[0].size);
  CHECK(*o.measures[1].size == 3);
  CHECK(o.measures[2].points.size() == 2);
  CHECK_FALSE(o.measures[2].size);
  CHECK(o.measures[3].points.size() == 2);
  CHECK(*o.measures[3].size == 5);
  CHECK(o.measures[4].points.size() == 1);
  CHECK(*o.measures[4].size == 9);
  CHECK(*o.measures[5].size == 0.5);
  CHECK_FALSE(o.measures[6].size);
}

TEST_CASE("an odd count of numbers makes the last the width of AXIS and GAP, and HALLWAY always has one") {
  const Overlay o = clean(kHead + "AXIS a 1 2 3 4\nAXIS b 1 2 3 4 5 6 7\nGAP g 1 2 3 4\nGAP h 1 2 3 4 1.5\n"
                                  "HALLWAY w 0 0 1 0 2 0 0.8\n");
  CHECK_FALSE(o.measures[0].size);
  CHECK(o.measures[1].points.size() == 3);
  CHECK(*o.measures[1].size == 7);
  CHECK_FALSE(o.measures[2].size);
  CHECK(*o.measures[3].size == 1.5);
  CHECK(o.measures[4].points.size() == 3);
  CHECK(*o.measures[4].size == 0.8);
}

TEST_CASE("a size must be positive: zero is refused, the smallest positive accepted") {
  CHECK(errors(kHead + "PP a 1 2 0\n") ==
        "t.ovl:2:10: error: PP 'a' radius must be positive, found 0\nPP a 1 2 0\n         ^\n");
  CHECK(*clean(kHead + "PP a 1 2 4.9e-324\n").measures[0].size > 0.0);
  CHECK(errors("MISSION-AREA 10 -1\n") ==
        "t.ovl:1:17: error: MISSION-AREA height must be positive, found -1\nMISSION-AREA 10 -1\n                ^\n");
}

TEST_CASE("CONTROL MEASURES takes its colon with or without a blank before it") {
  CHECK(clean("CONTROL MEASURES:\nPP a 1 2\n").measures.size() == 1);
  CHECK(clean("CONTROL MEASURES :  \nPP a 1 2\n").measures.size() == 1);
  CHECK(clean("CONTROL\tMEASURES\t:\nPP a 1 2\n").measures.size() == 1);
}

TEST_CASE("LOAD-MAP may repeat and keeps its files in order, bare or quoted") {
  const Overlay o = clean("LOAD-MAP \"a.mapinfo\"\nLOAD-MAP b.mapinfo\n");
  REQUIRE(o.maps.size() == 2);
  CHECK(o.maps[0] == "a.mapinfo");
  CHECK(o.maps[1] == "b.mapinfo");
}

TEST_CASE("an OBJECT reads its mobility whatever its case and its colour bare or quoted") {
  const Overlay o = clean(kHead + "Object 1 2 0.5 movable purple\nOBJECT 1 2 0.5 CONTAINER \"Dark Green\"\n"
                                  "object 1 2 0.5 fIxEd Black\n");
  CHECK(o.measures[0].mobility == Mobility::movable);
  CHECK(o.measures[0].colour == "purple");
  CHECK(o.measures[1].mobility == Mobility::container);
  CHECK(o.measures[1].colour == "Dark Green");
  CHECK(o.measures[2].mobility == Mobility::fixed);
}

TEST_CASE("Windows line endings read the same as Unix ones") {
  const Overlay o = clean("SCENARIO \"S\"\r\nCONTROL MEASURES:\r\nAA A 1 2\r\n   3 4\r\nPP \"B c\" 5 6 7\r\n");
  CHECK(o.scenario == "S");
  CHECK(o.measures[0].points.size() == 2);
  CHECK(o.measures[1].name == "B c");
  CHECK(*o.measures[1].size == 7);
}

TEST_CASE("an empty text, or one of comments only, is a valid empty overlay") {
  CHECK(clean("").measures.empty());
  const Overlay o = clean("-- nothing\n\n   \t\n--\n");
  CHECK(o.measures.empty());
  CHECK_FALSE(o.origin);
  CHECK(o.file == "t.ovl");
}

TEST_CASE("an unknown statement is an error that names it, with the line and a caret") {
  CHECK(errors(kHead + "PP a 1 2\n  FOO 1 2\n") ==
        "t.ovl:3:3: error: unknown statement 'FOO'\n  FOO 1 2\n  ^\n");
}

TEST_CASE("the parser keeps going after an error and reports each problem once") {
  const Parsed p = parse(kHead + "FOO 1 2\n     3 4\nPP a 1\nPP b 1 2\nBAR\nPP c x 1 2\n");
  CHECK_FALSE(p.ok);
  CHECK(p.diags.error_count() == 4);
  CHECK(p.diags.render() ==
        "t.ovl:2:1: error: unknown statement 'FOO'\nFOO 1 2\n^\n"
        "t.ovl:4:6: error: PP 'a' has a point with only one number (1 number in all): PP name x y [radius]\n"
        "PP a 1\n     ^\n"
        "t.ovl:6:1: error: unknown statement 'BAR'\nBAR\n^\n"
        "t.ovl:7:6: error: unexpected 'x' after the name 'c': a name with spaces must be quoted\n"
        "PP c x 1 2\n     ^\n");
  // What could be read is kept.
  REQUIRE(p.overlay.measures.size() == 1);
  CHECK(p.overlay.measures[0].name == "b");
}

TEST_CASE("after twenty errors the parser notes that it stops") {
  std::string text = kHead;
  for (int i = 0; i < 25; ++i) text += "FOO\n";
  const Parsed p = parse(text);
  CHECK(p.diags.error_count() == static_cast<std::size_t>(kMaxErrors));
  REQUIRE(p.diags.all().size() == static_cast<std::size_t>(kMaxErrors) + 1);
  const auto& last = p.diags.all().back();
  CHECK(last.severity() == Severity::note);
  CHECK(last.line == 2 + kMaxErrors);
  CHECK(last.message == "too many errors, stopping here");
  // Twenty exactly is not too many.
  std::string twenty = kHead;
  for (int i = 0; i < kMaxErrors; ++i) twenty += "FOO\n";
  const Parsed q = parse(twenty);
  CHECK(q.diags.error_count() == static_cast<std::size_t>(kMaxErrors));
  CHECK(q.diags.all().size() == static_cast<std::size_t>(kMaxErrors));
}

TEST_CASE("a duplicate name of one kind is a warning with a note at the first, and find returns the first") {
  const Parsed p = parse(kHead + "PP Charlie 1 2\nPP charlie 3 4\nBP Charlie 5 6\n");
  CHECK(p.ok);
  CHECK(p.diags.warning_count() == 1);
  CHECK(p.diags.render() ==
        "t.ovl:3:1: warning: PP 'charlie' is defined again; missions refer to the first\nPP charlie 3 4\n^\n"
        "t.ovl:2:1: note: first defined here\nPP Charlie 1 2\n^\n");
  CHECK(p.overlay.count(MeasureKind::pp) == 2);
  CHECK(p.overlay.find(MeasureKind::pp, "CHARLIE")->points[0] == Vec2(1, 2));
}

TEST_CASE("a file that cannot be read is a cannot_read error naming the path and the reason") {
  Diagnostics diags;
  Overlay o;
  o.scenario = "stale";
  const std::string path = "/nonexistent-cohort-dir/world.ovl";
  CHECK_FALSE(load_overlay(path, &o, diags));
  REQUIRE(diags.all().size() == 1);
  const auto& d = diags.all()[0];
  CHECK(d.kind == kinds::cannot_read);
  CHECK(d.severity() == Severity::error);
  CHECK(d.file == path);
  CHECK(d.line == 1);
  CHECK(d.message == "cannot read '/nonexistent-cohort-dir/world.ovl': No such file or directory");
  CHECK(o.scenario.empty());
  CHECK(o.file == path);
  bool unreadable = false;
  Diagnostics again;
  CHECK_FALSE(load_overlay(path, &o, again, &unreadable));
  CHECK(unreadable);

  Diagnostics dir_diags;
  CHECK_FALSE(load_overlay(std::filesystem::temp_directory_path().string(), &o, dir_diags));
  REQUIRE(dir_diags.all().size() == 1);
  CHECK(dir_diags.all()[0].kind == kinds::cannot_read);
  CHECK(dir_diags.all()[0].message.find("Is a directory") != std::string::npos);
}

TEST_CASE("load_overlay reads a file and reports under its path") {
  const auto path =
      std::filesystem::temp_directory_path() / ("cohort_odl_load_test_" + std::to_string(::getpid()) + ".ovl");
  {
    std::ofstream out(path, std::ios::binary);
    out << "CONTROL MEASURES:\nPP Charlie 50 400\nPP 1 2\n";
  }
  Diagnostics diags;
  Overlay o;
  bool unreadable = true;
  CHECK_FALSE(load_overlay(path.string(), &o, diags, &unreadable));
  CHECK_FALSE(unreadable);  // Read, but with an error in it.
  CHECK(o.file == path.string());
  CHECK(o.count(MeasureKind::pp) == 1);
  REQUIRE(diags.all().size() == 1);
  CHECK(diags.render() == path.string() +
                              ":3:4: error: PP needs a name before its coordinates: PP name x y [radius]\nPP 1 2\n   ^\n");
  std::filesystem::remove(path);
}

TEST_CASE("no input crashes or hangs the parser: every prefix of an overlay and seeded random bytes") {
  const std::string text =
      "SCENARIO \"Box Canyon\"\nORIGIN 60 40\nCONTROL MEASURES:\nAA AA1 0 200\n  50 200\nPP \"0*\"  40 300 4\n"
      "Object 8.0 7.0 0.8 Fixed \"DarkSeaGreen\"\nGap \"Door1\"  10.6 6.9    10.8 6.9  1.5 -- door\nHALLWAY H 0 0 1 1 2\n";
  for (std::size_t n = 0; n <= text.size(); ++n) {
    const Parsed p = parse(text.substr(0, n));
    CHECK(p.ok == !p.diags.has_errors());
    (void)p.diags.render();
  }
  // Bytes drawn from the characters that matter to the lexer, and any byte at all.
  const std::string alphabet = " \t\r\n\"-:*.+eE0123456789PpAaGgOoXx";
  cohort::runtime::Rng rng(20240611);
  for (int round = 0; round < 300; ++round) {
    std::string junk;
    const int length = static_cast<int>(rng.uniform(0.0, 400.0));
    for (int i = 0; i < length; ++i) {
      if (rng.uniform() < 0.1) {
        junk.push_back(static_cast<char>(rng.next_u64() & 0xff));
      } else {
        junk.push_back(alphabet[static_cast<std::size_t>(rng.next_u64() % alphabet.size())]);
      }
    }
    const Parsed p = parse(junk);
    CHECK(p.ok == !p.diags.has_errors());
    CHECK(p.diags.error_count() <= static_cast<std::size_t>(kMaxErrors));
    (void)p.diags.render();
  }
}

TEST_CASE("a word after a bare name suggests quoting, after a quoted name it is only unexpected") {
  CHECK(errors("SITE Robot Lab\n") ==
        "t.ovl:1:12: error: unexpected 'Lab' after the name 'Robot': a name with spaces must be quoted\n"
        "SITE Robot Lab\n           ^\n");
  CHECK(errors(kHead + "PP \"a\" b 1 2\n") ==
        "t.ovl:2:8: error: unexpected 'b' in the PP statement\nPP \"a\" b 1 2\n       ^\n");
  CHECK(errors(kHead + "PP a 1 2 b\n") ==
        "t.ovl:2:10: error: unexpected 'b' in the PP statement\nPP a 1 2 b\n         ^\n");
}
