#pragma once
/// The robot executables mlab starts for a run, one process per robot: started with
/// their id, the LCM URL and their parameters, and stopped at the end (QUIT over
/// LCM first, then SIGTERM, then SIGKILL for one that will not go).

#include <cstdint>
#include <string>
#include <sys/types.h>
#include <vector>

namespace cohort::mlab {

struct RobotLaunch {
  std::int32_t id = -1;
  std::string executable;           ///< A path.
  std::vector<std::string> args;    ///< After the executable's name.
};

class RobotProcesses {
 public:
  RobotProcesses() = default;
  ~RobotProcesses();
  RobotProcesses(const RobotProcesses&) = delete;
  RobotProcesses& operator=(const RobotProcesses&) = delete;

  /// Starts every robot; their standard output is discarded, their errors go to
  /// mlab's. False (with a message naming the executable) when one cannot be started;
  /// those already started keep running until stop().
  bool start(const std::vector<RobotLaunch>& robots, std::string* error);
  /// Robots whose process has exited since the last call, with how it ended.
  std::vector<std::pair<std::int32_t, std::string>> reap();
  /// Waits up to `grace_s` for every process to exit, then terminates the rest.
  void stop(double grace_s);
  std::size_t running() const;
  /// Sends `signal` to robot `id`'s process; false when it is not running.
  bool signal(std::int32_t id, int signal);

 private:
  struct Child {
    std::int32_t id = -1;
    pid_t pid = -1;
    bool running = false;
  };
  std::vector<Child> children_;
};

}  // namespace cohort::mlab
