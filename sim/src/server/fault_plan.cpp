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

double FaultPlan::skew_of(std::int32_t robot_id) const {
  for (const auto& s : skews)
    if (s.robot_id == robot_id) return s.offset_s;
  return 0.0;
}

bool add_fault(std::string_view spec, const RobotNamed& robot_named, FaultPlan* plan, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = "--fault '" + std::string(spec) + "': " + why;
    return false;
  };
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos)
    return fail("takes KIND=VALUE: loss=P, latency=T[,jitter=J], teammates-latency=T, clock-skew=ROBOT:S, "
                "partition=ROBOT@T1..T2, kill=ROBOT@T or freeze=ROBOT@T1..T2");
  const std::string_view kind = spec.substr(0, eq);
  const std::string_view value = spec.substr(eq + 1);
  if (kind == "teammates-latency") {
    const auto t = number(value);
    if (!t || *t < 0.0) return fail("teammates-latency is a number of seconds >= 0");
    plan->teammates_latency_s = *t;
    return true;
  }
  if (kind == "latency") {
    std::string_view t_text = value, jitter_text;
    if (const auto comma = value.find(','); comma != std::string_view::npos) {
      t_text = value.substr(0, comma);
      const std::string_view rest = value.substr(comma + 1);
      if (rest.substr(0, 7) != "jitter=") return fail("takes latency=T or latency=T,jitter=J");
      jitter_text = rest.substr(7);
    }
    const auto t = number(t_text);
    if (!t || *t < 0.0) return fail("latency is a number of seconds >= 0");
    double jitter = 0.0;
    if (!jitter_text.empty() || value.find(',') != std::string_view::npos) {
      const auto j = number(jitter_text);
      if (!j || *j < 0.0) return fail("jitter is a number of seconds >= 0");
      jitter = *j;
    }
    plan->latency_s = *t;
    plan->jitter_s = jitter;
    return true;
  }
  if (kind == "clock-skew") {
    const auto colon = value.rfind(':');
    if (colon == std::string_view::npos || colon == 0) return fail("takes clock-skew=ROBOT:S");
    const auto robot = robot_named(value.substr(0, colon));
    if (!robot) return fail("no robot '" + std::string(value.substr(0, colon)) + "' in the run");
    const auto s = number(value.substr(colon + 1));
    if (!s) return fail("the skew '" + std::string(value.substr(colon + 1)) + "' is not a number of seconds");
    for (auto& k : plan->skews)
      if (k.robot_id == *robot) return (k.offset_s = *s), true;
    plan->skews.push_back({*robot, *s});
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
    return fail("no fault '" + std::string(kind) +
                "' (loss, latency, teammates-latency, clock-skew, partition, kill, freeze)");
  FaultSpan f;
  if (const std::string why = robot_at(value, span, robot_named, &f); !why.empty()) return fail(why);
  (kind == "partition" ? plan->partitions : kind == "kill" ? plan->kills : plan->freezes).push_back(f);
  return true;
}

std::string describe_faults(const FaultPlan& plan) {
  std::string out;
  if (plan.loss > 0.0) out += "loss=" + support::shortest_number(plan.loss) + "\n";
  if (plan.latency_s > 0.0 || plan.jitter_s > 0.0) {
    out += "latency=" + support::shortest_number(plan.latency_s);
    if (plan.jitter_s > 0.0) out += ",jitter=" + support::shortest_number(plan.jitter_s);
    out += "\n";
  }
  if (plan.teammates_latency_s > 0.0)
    out += "teammates-latency=" + support::shortest_number(plan.teammates_latency_s) + "\n";
  for (const auto& s : plan.skews)
    out += "clock-skew=robot " + std::to_string(s.robot_id) + ":" + support::shortest_number(s.offset_s) + "\n";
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
