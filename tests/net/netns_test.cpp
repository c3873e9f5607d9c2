// A team across hosts, on this machine: network namespaces joined by a bridge, with
// multicast routed, one for mlab, one for the simulator and three for the robot
// executables (docs/distributed.md has the recipe for real hosts). A mission
// completes across them; a robot whose namespace is cut from the bridge is lost and
// the others go on; brought back, it rejoins. Needs root (CI runs as root).
#include "child_process.hpp"
#include "ci.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using cohort::test::ChildProcess;

namespace {

const std::string kMissions = std::string(COHORT_MISSIONS_DIR) + "/";
constexpr std::string_view kSkipped = "skipped: the namespace test needs ";

// `ip`, wherever this system keeps it; "" when it has none.
std::string ip_path() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (access(p, X_OK) == 0) return p;
  return "";
}

// Whether this test can make namespaces here; prints why not (outside CI the test is
// then skipped, under CI=true it fails).
bool can_make_namespaces() {
  std::string missing;
  if (geteuid() != 0) missing = "root (to make network namespaces)";
  else if (ip_path().empty()) missing = "iproute2's ip";
  if (missing.empty()) return true;
  if (cohort::test::running_in_ci()) FAIL("the namespace test needs " << missing << ", and CI=true");
  std::cout << kSkipped << missing << " (CI=true makes this a failure)" << std::endl;
  return false;
}

void run(const std::string& command) {
  INFO(command);
  REQUIRE(std::system((command + " >/dev/null 2>&1").c_str()) == 0);
}

// Hosts on a LAN: a namespace holding a bridge (the switch, multicast snooping off,
// so the group's datagrams reach every port), and one namespace per host with a veth
// into it, an address 10.77.0.N/24 and the multicast route. Gone with the object.
class Lan {
 public:
  explicit Lan(const std::vector<std::string>& hosts) : prefix_("cn" + std::to_string(getpid())), ip_(ip_path()) {
    const std::string sw = ns("sw");
    run(ip_ + " netns add " + sw);
    made_.push_back(sw);
    run(ip_ + " -n " + sw + " link set lo up");
    run(ip_ + " -n " + sw + " link add br0 type bridge mcast_snooping 0");
    run(ip_ + " -n " + sw + " link set br0 up");
    int address = 1;
    for (const auto& h : hosts) {
      const std::string n = ns(h);
      run(ip_ + " netns add " + n);
      made_.push_back(n);
      run(ip_ + " -n " + n + " link set lo up");
      run(ip_ + " link add " + prefix_ + h + " netns " + n + " type veth peer name port" + h + " netns " + sw);
      run(ip_ + " -n " + n + " link set " + prefix_ + h + " name eth0");
      run(ip_ + " -n " + n + " addr add 10.77.0." + std::to_string(address++) + "/24 dev eth0");
      run(ip_ + " -n " + n + " link set eth0 up multicast on");
      run(ip_ + " -n " + n + " route add 224.0.0.0/4 dev eth0");
      run(ip_ + " -n " + sw + " link set port" + h + " master br0");
      run(ip_ + " -n " + sw + " link set port" + h + " up");
    }
  }
  ~Lan() {
    for (const auto& n : made_) std::system((ip_ + " netns del " + n + " >/dev/null 2>&1").c_str());
  }
  Lan(const Lan&) = delete;
  Lan& operator=(const Lan&) = delete;

  std::string ns(const std::string& host) const { return prefix_ + host; }
  /// `argv` run on `host`.
  std::vector<std::string> on(const std::string& host, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {ip_, "netns", "exec", ns(host)});
    return argv;
  }
  /// Unplugs `host`'s cable from the switch, or plugs it back in.
  void cable(const std::string& host, bool plugged) const {
    run(ip_ + " -n " + ns("sw") + " link set port" + host + (plugged ? " up" : " down"));
  }

 private:
  std::string prefix_, ip_;
  std::vector<std::string> made_;
};

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cohort_netns_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Waits (a hang guard, not a timing) until `p`'s output holds `text`.
bool wait_for(const ChildProcess& p, const std::string& text, std::chrono::seconds guard) {
  for (const auto until = std::chrono::steady_clock::now() + guard; std::chrono::steady_clock::now() < until;) {
    if (p.output().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// The first line of `text` that holds `key`; "" when none does.
std::string line_with(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  const auto begin = text.rfind('\n', at);
  const auto from = begin == std::string::npos ? 0 : begin + 1;
  return text.substr(from, text.find('\n', at) - from);
}

}  // namespace

TEST_CASE("a mission across five network namespaces completes, a robot cut off is lost, and rejoins when back") {
  if (!can_make_namespaces()) return;
  const Lan lan({"console", "world", "r1", "r2", "r3"});
  const std::string dir = temp_dir();
  // ttl=1: the datagrams leave each host for the LAN, and no farther.
  const std::string url = "udpm://239.255.76.67:7667?ttl=1";
  const std::string script = dir + "/across";
  std::ofstream(script) << "MISSION NAME \"Across hosts\"\n"
                        << "OVERLAY \"" << kMissions << "dogleg.ovl\"\n"
                        << "UNIT <team> ROBOT ROBOT ROBOT ROBOT\n"
                        << "COMMAND LIST:\n"
                        << " 0. UNIT team START AA-Staging 0 20\n"
                        << " 1. UNIT team MOVETO PP-Bend FORMATION Line\n"
                        << " 2. UNIT team MOVETO PP-Saddle FORMATION Column\n"
                        << " 3. UNIT team STOP\n"
                        << " 4. Quit\n";
  // The world (20x real time), then the robots: two on r1, one each on r2 and r3. Cut
  // off, robot 3 hears no console either: it waits for it longer than the cut lasts.
  ChildProcess world(lan.on("world", {SIMSERVER_PATH, kMissions + "dogleg.ovl", "--robots", "4", "--start",
                                      "AA-Staging", "--goal", "AA-Staging", "--realtime", "--speed-factor", "20",
                                      "--max-time", "5000", "--linger", "5000", "--lcm-url", url, "--quiet"}),
                     dir + "/world.txt");
  const char* host_of[] = {"r1", "r1", "r2", "r3"};
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int id = 0; id < 4; ++id)
    robots.push_back(std::make_unique<ChildProcess>(
        lan.on(host_of[id], {SCOUTS_PATH, "--id", std::to_string(id), "--lcm-url", url, "--realtime", "--seed",
                             std::to_string(1 + id), "--console-timeout", "120"}),
        dir + "/robot" + std::to_string(id) + ".txt"));
  ChildProcess console(lan.on("console", {MLAB_PATH, "run", "--robots", "--lcm-url", url, "--lost-after", "2",
                                          "--max-time", "4000", script}),
                       dir + "/mlab.txt");
  INFO(console.output());
  // Robot 3's host is cut off while the team crosses to the Bend: the other three get
  // there without it. Its cable goes back in once they have.
  REQUIRE(wait_for(console, "step 1    started", std::chrono::seconds(60)));
  lan.cable("r3", false);
  REQUIRE(wait_for(console, "(robot 3) lost at t=", std::chrono::seconds(60)));
  REQUIRE(wait_for(console, "step 1    done", std::chrono::seconds(120)));
  lan.cable("r3", true);
  const int status = console.wait(std::chrono::seconds(240));
  const std::string out = console.output();
  INFO(out);
  INFO(world.output());
  CHECK(status == 0);
  CHECK(out.find("waiting for 4 robots") != std::string::npos);
  CHECK(line_with(out, "step 1    done").find("3/3 robots arrived") != std::string::npos);
  CHECK(out.find("(robot 3) rejoined at t=") != std::string::npos);
  CHECK(line_with(out, "step 2    done").find("4/4 robots arrived") != std::string::npos);
  CHECK(out.find("completed: 5 of 5 steps") != std::string::npos);
  CHECK(out.find("4 robots, 0 lost; 1 times a lost robot rejoined") != std::string::npos);
  for (auto& r : robots) {
    r->signal(SIGTERM);
    CHECK(r->wait(std::chrono::seconds(10)) == 0);
  }
  world.signal(SIGTERM);
  world.wait(std::chrono::seconds(10));
  std::filesystem::remove_all(dir);
}
