#include "cohort/runtime/fsa/trigger.hpp"

#include "cohort/runtime/config_check.hpp"

#include <limits>

namespace cohort::runtime {
namespace {

bool matches(const Trigger& t, const ObjectReading& o) {
  return (t.object_kind.empty() || t.object_kind == o.kind) && (t.colour.empty() || t.colour == o.colour);
}

bool sees(const Trigger& t, const Perception& p, double within_m) {
  for (const auto& o : p.objects) {
    if (!matches(t, o) || !is_finite(o.offset_m)) continue;
    if (o.offset_m.norm() <= within_m) return true;
  }
  return false;
}

bool holds(const Trigger& t, const Perception& p) {
  return p.holding_object_id >= 0 && (t.object_kind.empty() || t.object_kind == p.holding_kind);
}

bool condition(const Trigger& t, const Perception& p, const TriggerContext& c) {
  switch (t.kind) {
    case TriggerKind::immediate: return true;
    case TriggerKind::at_goal: {
      if (t.use_mission_goal && !p.mission.has_goal) return false;
      const Vec2 goal = t.use_mission_goal ? p.mission.goal_m : t.goal_m;
      const Vec2 d = goal - p.pose.position_m;
      return is_finite(d) && d.norm() <= t.distance_m;
    }
    case TriggerKind::detect: return sees(t, p, std::numeric_limits<double>::infinity());
    case TriggerKind::near: return sees(t, p, t.distance_m);
    case TriggerKind::holding: return holds(t, p);
    case TriggerKind::lost: return !holds(t, p) && !sees(t, p, std::numeric_limits<double>::infinity());
    case TriggerKind::timeout: return p.time_s - c.state_entered_s >= t.timeout_s;
    case TriggerKind::mission_step:
      return p.mission.command == t.command && (!t.new_step_only || p.mission.step_index != c.step_index_at_entry);
    case TriggerKind::custom: return t.custom != nullptr && t.custom(p, t.custom_context);
  }
  return false;
}

}  // namespace

bool validate(const Trigger& t, std::string* error) {
  ConfigCheck check("trigger", error);
  check.non_negative("distance_m", t.distance_m);
  check.non_negative("timeout_s", t.timeout_s);
  if (t.kind == TriggerKind::custom && t.custom == nullptr) check.fail("custom", 0, "a custom trigger needs a function");
  return check.ok();
}

bool evaluate(const Trigger& t, const Perception& p, const TriggerContext& c) {
  return condition(t, p, c) != t.negate;
}

Trigger immediate() { return {}; }

Trigger at_goal(double radius_m) {
  Trigger t;
  t.kind = TriggerKind::at_goal;
  t.distance_m = radius_m;
  return t;
}

Trigger detect(std::string_view object_kind, std::string_view colour) {
  Trigger t;
  t.kind = TriggerKind::detect;
  t.object_kind = object_kind;
  t.colour = colour;
  return t;
}

Trigger near(std::string_view object_kind, double distance_m, std::string_view colour) {
  Trigger t = detect(object_kind, colour);
  t.kind = TriggerKind::near;
  t.distance_m = distance_m;
  return t;
}

Trigger holding(std::string_view object_kind) {
  Trigger t;
  t.kind = TriggerKind::holding;
  t.object_kind = object_kind;
  return t;
}

Trigger lost(std::string_view object_kind, std::string_view colour) {
  Trigger t = detect(object_kind, colour);
  t.kind = TriggerKind::lost;
  return t;
}

Trigger timeout(double seconds) {
  Trigger t;
  t.kind = TriggerKind::timeout;
  t.timeout_s = seconds;
  return t;
}

Trigger mission_step(MissionCommand command) {
  Trigger t;
  t.kind = TriggerKind::mission_step;
  t.command = command;
  return t;
}

Trigger negated(Trigger t) {
  t.negate = !t.negate;
  return t;
}

}  // namespace cohort::runtime
