#pragma once
/// Faults put into a run on purpose (`--fault SPEC`, repeatable, on mlab and
/// simserver), to see a team live through them. Times are mission (simulated) seconds.
///   loss=P                 every perception and command the server sends or takes is
///                          dropped with probability P (0..1), seeded by the run's seed;
///   partition=ROBOT@T1..T2 nothing goes to or comes from ROBOT from T1 until T2;
///   kill=ROBOT@T           ROBOT's process is killed (SIGKILL) at T;
///   freeze=ROBOT@T1..T2    ROBOT's process is stopped (SIGSTOP) at T1, continued at T2;
///   teammates-latency=T    the teammates' position reports arrive T seconds late (as
///                          over the UGVs' radios: report, section 2.6), the rest on time;
///   latency=T[,jitter=J]   every perception reaches its robot, and every command its
///                          vehicle, T seconds late, each by T+-J drawn afresh (seeded),
///                          in mission time (lockstep stays exact);
///   clock-skew=ROBOT:S     ROBOT's clock is S seconds off the others' (its perceptions
///                          are stamped S later; its answers echo its own clock).
/// The server carries out loss, latency, skew and partitions; kill and freeze need the
/// processes, which only mlab has.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::sim {

/// A robot's clock, off by `offset_s`.
struct ClockSkew {
  std::int32_t robot_id = -1;
  double offset_s = 0.0;
};

/// A robot's span of mission time.
struct FaultSpan {
  std::int32_t robot_id = -1;
  double from_s = 0.0;
  double until_s = 0.0;  ///< == from_s for a fault at one instant (kill)
};

struct FaultPlan {
  double loss = 0.0;
  double teammates_latency_s = 0.0;
  double latency_s = 0.0;  ///< Every perception and command, each way.
  double jitter_s = 0.0;   ///< Each message's latency is latency_s +- jitter_s (uniform, >= 0).
  std::vector<ClockSkew> skews;
  std::vector<FaultSpan> partitions;
  std::vector<FaultSpan> kills;
  std::vector<FaultSpan> freezes;

  bool empty() const {
    return teammates_latency_s == 0.0 && sensors_only();
  }
  /// Whether only the sensors' faults are asked for (which a run in process has too).
  bool sensors_only() const {
    return loss == 0.0 && latency_s == 0.0 && jitter_s == 0.0 && skews.empty() && partitions.empty() &&
           kills.empty() && freezes.empty();
  }
  /// How far `robot_id`'s clock is off (0 for a robot without a skew).
  double skew_of(std::int32_t robot_id) const;
  /// Whether `robot_id` is cut off at mission time `t_s`.
  bool partitioned(std::int32_t robot_id, double t_s) const;
};

/// A robot's id from its name or number as a fault names it; nullopt if none.
using RobotNamed = std::function<std::optional<std::int32_t>(std::string_view)>;

/// Adds the fault `spec` to `plan`. False, with `error` saying what is wrong with the
/// spec ("--fault 'loss=1.5': loss is a probability from 0 to 1"), when it cannot.
bool add_fault(std::string_view spec, const RobotNamed& robot_named, FaultPlan* plan, std::string* error);

/// The faults, as a user would write them, one per line (for the run's summary).
std::string describe_faults(const FaultPlan& plan);

}  // namespace cohort::sim
