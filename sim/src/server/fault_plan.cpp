#include "cohort/sim/server/fault_plan.hpp"

#include "cohort/support/format_number.hpp"
#include "cohort/support/parse_number.hpp"


namespace cohort::sim {
namespace {

std::optional<double> number(std::string_view text) {
  double value = 0.0;
  if (!support::parse_finite_number(text, &value)) return std::nullopt;
  return value;
}

// "ROBOT@T" or "ROBOT@T1..T2" (`span` says which), into `out`; why not, or "".
std::string robot_at(std::string_view value, bool span, const RobotNamed& robot_named, FaultSpan* out) {
  const auto at = value.rfind('@');
  if (at == std::string_view::npos || at == 0)
    return span ? "takes ROBOT@T1..T2" : "takes ROBOT@T";
  const auto robot = robot_named(value.substr(0, at));
  if (!robot) return "no robot '" + std::string(value.substr(0, at)) + "' in the run";
  out->robot_id = *robot;
  const std::string_view times = value.substr(at + 1);
  if (!span) {
    const auto t = number(times);
    if (!t || *t < 0.0) return "the time '" + std::string(times) + "' is not a number of seconds >= 0";
    out->from_s = out->until_s = *t;
    return "";
  }
  const auto dots = times.find("..");
  if (dots == std::string_view::npos) return "takes ROBOT@T1..T2";
  const auto from = number(times.substr(0, dots));
  const auto until = number(times.substr(dots + 2));
  if (!from || !until || *from < 0.0 || *until <= *from)
    return "the times '" + std::string(times) + "' are not T1..T2 with 0 <= T1 < T2";
  out->from_s = *from;
  out->until_s = *until;
  return "";
}

}  // namespace

bool FaultPlan::partitioned(std::int32_t robot_id, double t_s) const {
  for (const auto& p : partitions)
    if (p.robot_id == robot_id && t_s >= p.from_s && t_s < p.until_s) return true;
  return false;
}

bool add_fault(std::string_view spec, const RobotNamed& robot_named, FaultPlan* plan, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = "--fault '" + std::string(spec) + "': " + why;
    return false;
  };
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos)
    return fail("takes KIND=VALUE: loss=P, teammates-latency=T, partition=ROBOT@T1..T2, kill=ROBOT@T or "
                "freeze=ROBOT@T1..T2");
  const std::string_view kind = spec.substr(0, eq);
  const std::string_view value = spec.substr(eq + 1);
  if (kind == "teammates-latency") {
    const auto t = number(value);
    if (!t || *t < 0.0) return fail("teammates-latency is a number of seconds >= 0");
    plan->teammates_latency_s = *t;
    return true;
  }
  if (kind == "loss") {
    const auto p = number(value);
    if (!p || *p < 0.0 || *p > 1.0) return fail("loss is a probability from 0 to 1");
    plan->loss = *p;
    return true;
  }
  const bool span = kind == "partition" || kind == "freeze";
  if (!span && kind != "kill")
    return fail("no fault '" + std::string(kind) + "' (loss, teammates-latency, partition, kill, freeze)");
  FaultSpan f;
  if (const std::string why = robot_at(value, span, robot_named, &f); !why.empty()) return fail(why);
  (kind == "partition" ? plan->partitions : kind == "kill" ? plan->kills : plan->freezes).push_back(f);
  return true;
}

std::string describe_faults(const FaultPlan& plan) {
  std::string out;
  if (plan.loss > 0.0) out += "loss=" + support::shortest_number(plan.loss) + "\n";
  if (plan.teammates_latency_s > 0.0)
    out += "teammates-latency=" + support::shortest_number(plan.teammates_latency_s) + "\n";
  auto spans = [&](const char* kind, const std::vector<FaultSpan>& list, bool span) {
    for (const auto& f : list) {
      out += std::string(kind) + "=robot " + std::to_string(f.robot_id) + "@" + support::shortest_number(f.from_s);
      if (span) out += ".." + support::shortest_number(f.until_s);
      out += "\n";
    }
  };
  spans("partition", plan.partitions, true);
  spans("kill", plan.kills, false);
  spans("freeze", plan.freezes, true);
  return out;
}

}  // namespace cohort::sim
