// nomad-emulator and nomadctl as processes: the emulator prints its bases' ptys and
// takes its fault switches on stdin; nomadctl sends one command and exits 0 on a
// State, 1 on a NAK or no reply, 2 on usage or a port that cannot be opened.
#include "child_process.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

using cohort::test::ChildProcess;

namespace {

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cohort_hw_tools_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Waits (a hang guard) until `child`'s output has `nth` lines holding `text` (the
// first, by default); the last of them.
std::string wait_for_line(const ChildProcess& child, const std::string& text, int nth = 1) {
  for (int i = 0; i < 500; ++i) {
    const std::string out = child.output();
    auto at = out.find(text);
    for (int k = 1; k < nth && at != std::string::npos; ++k) at = out.find(text, at + text.size());
    if (at != std::string::npos) {
      const auto begin = out.rfind('\n', at) == std::string::npos ? 0 : out.rfind('\n', at) + 1;
      const auto end = out.find('\n', at);
      if (end != std::string::npos) return out.substr(begin, end - begin);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return "";
}

int nomadctl(const std::string& dir, const std::vector<std::string>& args, std::string* out) {
  std::vector<std::string> argv{NOMADCTL_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess ctl(argv, dir + "/nomadctl.txt");
  const int status = ctl.wait(std::chrono::seconds(30));
  *out = ctl.output();
  UNSCOPED_INFO("nomadctl " << args.back() << ": " << *out);
  return status;
}

// The emulator's stdin, a FIFO the test writes its controls to. The test holds it
// open for reading and writing from the start, so that the emulator's opening it for
// reading does not wait for a writer (posix_spawn waits for the child to start).
class Controls {
 public:
  explicit Controls(const std::string& path) : path_(path) {
    ::mkfifo(path.c_str(), 0600);
    fd_ = ::open(path_.c_str(), O_RDWR);
  }
  ~Controls() {
    if (fd_ >= 0) ::close(fd_);
    ::unlink(path_.c_str());
  }
  void say(const std::string& line) {
    const std::string l = line + "\n";
    REQUIRE(::write(fd_, l.data(), l.size()) == static_cast<ssize_t>(l.size()));
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace

TEST_CASE("nomadctl drives nomad-emulator's base: exit 0 on a State, 1 on a NAK or no reply, 2 on usage") {
  const std::string dir = temp_dir();
  Controls controls(dir + "/controls");
  ChildProcess emulator({NOMAD_EMULATOR_PATH, "--start", "0,0,0", "--start", "3,0,90", "--link-dir", dir},
                        dir + "/emulator.txt", controls.path());
  REQUIRE(wait_for_line(emulator, "base 1 on") == "nomad-emulator: base 1 on " + dir + "/nomad1");
  const std::string port = dir + "/nomad0";
  std::string out;
  CHECK(nomadctl(dir, {"--port", port, "vm", "100", "0", "0"}, &out) == 0);
  CHECK(out.find("nomadctl: vm answered with the State:") != std::string::npos);
  // The base speeds up to 10 in/s at its acceleration.
  for (int i = 0; i < 100 && out.find("translation 100 (1/10 in/s)") == std::string::npos; ++i)
    CHECK(nomadctl(dir, {"--port", port, "gs"}, &out) == 0);
  CHECK(out.find("translation 100 (1/10 in/s)") != std::string::npos);
  CHECK(nomadctl(dir, {"--port", port, "vm", "-100", "0", "0"}, &out) == 0);  // negative values are values
  CHECK(nomadctl(dir, {"--port", port, "st"}, &out) == 0);
  CHECK(nomadctl(dir, {"--port", port, "conf_ir", "1", "2"}, &out) == 1);
  CHECK(out.find("conf_ir refused by the base (NAK)") != std::string::npos);
  CHECK(nomadctl(dir, {"--port", port, "vm", "1"}, &out) == 2);
  CHECK(out.find("nomadctl: vm: takes T S R, got 1 values") != std::string::npos);
  CHECK(nomadctl(dir, {"--port", port, "frob"}, &out) == 2);
  CHECK(nomadctl(dir, {"--port", port, "conf_tm", "x"}, &out) == 2);
  CHECK(nomadctl(dir, {"--port", dir + "/no-such-port", "gs"}, &out) == 2);
  CHECK(out.find("cannot open: No such file or directory") != std::string::npos);
  CHECK(nomadctl(dir, {"--port", "/dev/null", "gs"}, &out) == 2);  // no terminal
  CHECK(out.find("nomadctl: /dev/null: cannot open: ") != std::string::npos);

  // A frozen base does not answer; thawed, it does. Unplugged, its device is gone.
  controls.say("freeze 0");
  REQUIRE(wait_for_line(emulator, "base 0 frozen") != "");
  CHECK(nomadctl(dir, {"--port", port, "--timeout-ms", "300", "gs"}, &out) == 1);
  CHECK(out.find("gs: no reply within 300 ms") != std::string::npos);
  controls.say("thaw 0");
  REQUIRE(wait_for_line(emulator, "base 0 thawed") != "");
  CHECK(nomadctl(dir, {"--port", port, "gs"}, &out) == 0);
  controls.say("unplug 0");
  REQUIRE(wait_for_line(emulator, "base 0 unplugged") != "");
  CHECK(nomadctl(dir, {"--port", port, "gs"}, &out) == 2);
  controls.say("plug 0");
  REQUIRE(wait_for_line(emulator, "nomad-emulator: base 0 on " + port, 2) != "");  // the first came at the start
  CHECK(nomadctl(dir, {"--port", port, "gs"}, &out) == 0);
  // The other base was left alone: it faces north where it was switched on.
  CHECK(nomadctl(dir, {"--port", dir + "/nomad1", "gs"}, &out) == 0);
  CHECK(out.find("compass      900 (1/10 deg)") != std::string::npos);

  controls.say("quit");
  CHECK(emulator.wait(std::chrono::seconds(10)) == 0);
  // Its account at the end: base 0 back on its line, after one unplugging.
  CHECK(emulator.output().find("nomad-emulator: base 0 on " + port + " at (") != std::string::npos);
  CHECK(emulator.output().find("unplugged 1 times") != std::string::npos);
}

TEST_CASE("nomad-emulator refuses a start it cannot read and an overlay it cannot find") {
  const std::string dir = temp_dir();
  ChildProcess bad({NOMAD_EMULATOR_PATH, "--start", "1,2"}, dir + "/bad.txt");
  CHECK(bad.wait(std::chrono::seconds(10)) == 2);
  CHECK(bad.output().find("--start needs X,Y,HEADING_DEG, got '1,2'") != std::string::npos);
  ChildProcess missing({NOMAD_EMULATOR_PATH, "--start", "1,2,0", "--overlay", dir + "/none.ovl"}, dir + "/missing.txt");
  CHECK(missing.wait(std::chrono::seconds(10)) == 2);
}
