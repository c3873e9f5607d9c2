// The web console's cost per update: building and serialising a frame (ConsoleFeed:
// the robots' poses, the reports that changed, JSON), and sending it to a page over
// its WebSocket on loopback, for 10, 100 and 1,000 robots. Then the largest team
// whose frame (built, serialised and sent) fits the 100 ms an update has at 10 Hz,
// and the largest that takes no more than a tenth of that (one core's 10 %, what a
// console can spend beside the simulation).
//
//   ./build/release/bench/console_bench
//   ./build/release/bench/console_bench --benchmark_filter=Build   (Google Benchmark's flags)

#include "cohort/console/console.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

using namespace cohort;
using Clock = std::chrono::steady_clock;

namespace {

// A team of `n` robots on a 1 km field, each with the seven behaviors a scout's Move runs.
struct Team {
  explicit Team(int n) {
    for (int i = 0; i < n; ++i) {
      view.robots.push_back({i, {i % 100 * 10.0 + 0.123, i / 100 * 10.0 + 0.456}, true, 0.5});
      mlab::RobotReport r;
      r.id = i;
      r.reported = true;
      r.fsa_state = "Move";
      r.behaviors = {{"move_to_goal", 0.8}, {"avoid_obstacles", 1.5}, {"avoid_robots", 2},  {"maintain_formation", 1},
                     {"noise", 0.1},        {"avoid_past", 3},        {"teleautonomy", 1}};
      reports.push_back(std::move(r));
    }
  }
  // One tick's worth of motion; one robot in ten changes its FSA state.
  void move(int tick) {
    for (auto& r : view.robots) r.position_m.x() += 0.1;
    for (std::size_t i = static_cast<std::size_t>(tick % 10); i < reports.size(); i += 10)
      reports[i].fsa_state = tick % 20 < 10 ? "Move" : "Hold";
    view.time_s += 0.1;
  }
  mlab::TeamView view;
  std::vector<mlab::RobotReport> reports;
};

std::string next_frame(console::ConsoleFeed& feed, Team& team, int tick) {
  team.move(tick);
  feed.track(team.view);
  console::ConsoleFrame f;
  f.time_s = team.view.time_s;
  f.wall_s = team.view.time_s;
  f.robots = team.view.robots;
  return feed.next_frame(std::move(f), team.reports);
}

// A page: a WebSocket client on its own thread that reads every message it is sent.
class Page {
 public:
  explicit Page(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) std::perror("console_bench: connect");
    const std::string handshake = "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                                  "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
    if (::write(fd_, handshake.data(), handshake.size()) < 0) std::perror("console_bench: write");
    reader_ = std::thread([this] { read_all(); });
  }
  ~Page() {
    ::shutdown(fd_, SHUT_RDWR);
    reader_.join();
    ::close(fd_);
  }
  std::uint64_t messages() const { return messages_.load(); }

 private:
  // Counts the server's messages (unmasked, unfragmented) after the handshake's answer.
  void read_all() {
    std::string buffer;
    bool open = false;
    char chunk[65536];
    for (;;) {
      const auto n = ::read(fd_, chunk, sizeof chunk);
      if (n <= 0) return;
      buffer.append(chunk, static_cast<std::size_t>(n));
      if (!open) {
        const auto end = buffer.find("\r\n\r\n");
        if (end == std::string::npos) continue;
        buffer.erase(0, end + 4);
        open = true;
      }
      for (;;) {
        if (buffer.size() < 2) break;
        std::size_t length = static_cast<unsigned char>(buffer[1]) & 0x7F, head = 2;
        if (length == 126) {
          if (buffer.size() < 4) break;
          length = (static_cast<std::size_t>(static_cast<unsigned char>(buffer[2])) << 8) |
                   static_cast<unsigned char>(buffer[3]);
          head = 4;
        } else if (length == 127) {
          if (buffer.size() < 10) break;
          length = 0;
          for (int i = 2; i < 10; ++i) length = (length << 8) | static_cast<unsigned char>(buffer[i]);
          head = 10;
        }
        if (buffer.size() < head + length) break;
        buffer.erase(0, head + length);
        ++messages_;
      }
    }
  }
  int fd_ = -1;
  std::thread reader_;
  std::atomic<std::uint64_t> messages_{0};
};

// A console with one page connected, past the messages a page gets when it opens.
struct Served {
  Served() {
    console::ConsoleServerConfig config;
    config.control = {"127.0.0.1", 0};
    std::string error;
    console_ = console::Console::create(config, {}, nullptr, nullptr, &error);
    if (!console_) std::fprintf(stderr, "console_bench: %s\n", error.c_str());
    page_ = std::make_unique<Page>(console_->server().control_endpoint().port);
    wait_for(4);  // scene, trails, reports, log
  }
  void wait_for(std::uint64_t messages) {
    while (page_->messages() < messages) console_->server().run_for(std::chrono::microseconds(200));
  }
  // Sends a frame and turns the server until the page has read all of it.
  void send(std::string frame) {
    const auto before = page_->messages();
    console_->server().broadcast_frame(std::move(frame));
    wait_for(before + 1);
  }
  std::unique_ptr<console::Console> console_;
  std::unique_ptr<Page> page_;
};

void BM_BuildFrame(benchmark::State& state) {
  Team team(static_cast<int>(state.range(0)));
  console::ConsoleFeed feed;
  int tick = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string frame = next_frame(feed, team, ++tick);
    bytes = frame.size();
    benchmark::DoNotOptimize(frame.data());
  }
  state.counters["frame_bytes"] = static_cast<double>(bytes);
  state.counters["robots"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_BuildFrame)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_SendFrame(benchmark::State& state) {
  Team team(static_cast<int>(state.range(0)));
  console::ConsoleFeed feed;
  next_frame(feed, team, 1);  // the first frame carries every report; the next ones what changed
  const std::string frame = next_frame(feed, team, 2);
  Served served;
  for (auto _ : state) served.send(frame);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * frame.size()));
  state.counters["frame_bytes"] = static_cast<double>(frame.size());
}
BENCHMARK(BM_SendFrame)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Seconds one update (build, serialise, send to one page) takes for `n` robots, the
// mean of a few.
double update_s(int n, Served& served) {
  Team team(n);
  console::ConsoleFeed feed;
  next_frame(feed, team, 0);  // the first frame carries every report
  constexpr int kUpdates = 5;
  const auto start = Clock::now();
  for (int i = 1; i <= kUpdates; ++i) served.send(next_frame(feed, team, i));
  return std::chrono::duration<double>(Clock::now() - start).count() / kUpdates;
}

// The largest team whose update takes at most `budget_s`: doubling, then halving the gap.
int largest_team(double budget_s, Served& served) {
  int lo = 10, hi = 10;
  while (update_s(hi, served) <= budget_s && hi < (1 << 22)) {
    lo = hi;
    hi *= 2;
  }
  while (hi - lo > lo / 20 + 1) {
    const int mid = (lo + hi) / 2;
    (update_s(mid, served) <= budget_s ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  Served served;
  const int at_10hz = largest_team(0.100, served);
  const int at_10hz_tenth = largest_team(0.010, served);
  std::printf("console: the largest team shown at 10 Hz on this machine: %d robots (an update in 100 ms: built, "
              "serialised, sent to one page); %d robots in 10 ms (10 %% of a core)\n",
              at_10hz, at_10hz_tenth);
  return 0;
}
