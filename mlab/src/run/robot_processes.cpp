#include "cohort/mlab/run/robot_processes.hpp"

#include "cohort/support/stop_with_parent.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <string>
#include <string_view>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace cohort::mlab {
namespace {

std::string how_it_ended(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status));
  return "ended";
}

}  // namespace

RobotProcesses::~RobotProcesses() { stop(1.0); }

bool RobotProcesses::start(const std::vector<RobotLaunch>& robots, std::string* error) {
  // This process's environment, and its pid for the children to stop with it
  // (support::stop_with_parent): were mlab killed outright, they would run on.
  std::vector<std::string> variables;
  const std::string parent_prefix = std::string(support::kParentPidVariable) + "=";
  for (char** e = environ; *e != nullptr; ++e)
    if (std::string_view(*e).substr(0, parent_prefix.size()) != parent_prefix) variables.emplace_back(*e);
  variables.push_back(parent_prefix + std::to_string(getpid()));
  std::vector<char*> envp;
  for (auto& v : variables) envp.push_back(v.data());
  envp.push_back(nullptr);
  for (const auto& r : robots) {
    std::vector<std::string> words{r.executable};
    words.insert(words.end(), r.args.begin(), r.args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, r.executable.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      if (error) *error = "cannot start " + r.executable + ": " + std::strerror(rc);
      return false;
    }
    children_.push_back({r.id, pid, true});
  }
  return true;
}

std::vector<std::pair<std::int32_t, std::string>> RobotProcesses::reap() {
  std::vector<std::pair<std::int32_t, std::string>> out;
  for (auto& c : children_) {
    if (!c.running) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      c.running = false;
      out.emplace_back(c.id, how_it_ended(status));
    }
  }
  return out;
}

bool RobotProcesses::signal(std::int32_t id, int signal) {
  for (const auto& c : children_)
    if (c.id == id && c.running) return ::kill(c.pid, signal) == 0;
  return false;
}

void RobotProcesses::stop(double grace_s) {
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + std::chrono::duration<double>(grace_s);
  while (running() > 0 && Clock::now() < until) {
    reap();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (int sig : {SIGTERM, SIGKILL}) {
    if (running() == 0) break;
    for (auto& c : children_)
      if (c.running) kill(c.pid, sig);
    const auto wait_until = Clock::now() + std::chrono::milliseconds(500);
    while (running() > 0 && Clock::now() < wait_until) {
      reap();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  reap();
}

std::size_t RobotProcesses::running() const {
  std::size_t n = 0;
  for (const auto& c : children_) n += c.running ? 1 : 0;
  return n;
}

}  // namespace cohort::mlab
