// The architecture's coordination: every contribution of a robot's behaviors (or of
// one fsa state's) into one Command node. AuRA sums the vectors by gain; UGV's turn
// and speed arbiters weigh the steering and speed votes; actions go on either, and the
// command reports the behaviors it comes from with their gains.

#include "elaborator.hpp"

#include "cohort/support/quote.hpp"

namespace cohort::cdl::elaboration {

// The behaviors of `parts` and their gains, for the command to report (a UGV
// behavior's steer and speed votes are one behavior); "" when there is none.
std::string Elaborator::behaviors_node(const std::vector<Contribution>& parts) {
  std::vector<std::string> names, gains;
  const Contribution* previous = nullptr;
  for (const auto& c : parts) {
    if (c.channel == "action" || c.behavior.empty()) continue;
    const bool same = previous != nullptr && previous->behavior == c.behavior && previous->gain.cnl == c.gain.cnl &&
                      previous->channel != c.channel;
    previous = &c;
    if (same) continue;
    names.push_back("{" + support::double_quoted(c.behavior) + "}");
    gains.push_back(c.gain.cnl);
  }
  if (names.empty()) return "";
  const std::string node = fresh("behaviors");
  nodes_.push_back({node, "active_behaviors", {{"names", join(names)}, {"gains", join(gains)}}, false});
  return node;
}

// Contributions into one Command node: the architecture's coordination.
std::string Elaborator::finish(const std::vector<Contribution>& parts) {
  std::vector<std::string> vectors, gains, steer, speed, actions;
  for (const auto& c : parts) {
    if (c.channel == "vector") {
      vectors.push_back(c.node);
      gains.push_back(c.gain.cnl);
    } else if (c.channel == "steer") {
      steer.push_back(c.node);
    } else if (c.channel == "speed") {
      speed.push_back(c.node);
    } else if (c.channel == "action") {
      actions.push_back(c.node);
    }
  }
  const Where where = binding_->where;
  std::string command;
  if (arch_->name == "ugv") {
    const std::string turn = fresh("turn");
    std::vector<std::pair<std::string, std::string>> turn_inputs{{"arcs", shared("steering_arcs", where)}};
    if (!steer.empty()) turn_inputs.emplace_back("votes", join(steer));
    nodes_.push_back({turn, steer.empty() ? "no_turn" : "turn_arbiter", std::move(turn_inputs), false});
    std::vector<std::string*> reading_turn;
    for (const auto& c : parts)
      for (auto& n : nodes_)
        if (n.name == c.node)
          for (auto& input : n.inputs)
            if (input.second == kTurnSteerPending) reading_turn.push_back(&input.second);
    if (!reading_turn.empty()) {
      const std::string turn_steer = fresh("steer");
      for (auto* source : reading_turn) *source = turn_steer;
      nodes_.push_back({turn_steer, "turn_steer", {{"turn", turn}}, false});
    }
    const std::string pace = fresh("speed");
    if (speed.empty()) nodes_.push_back({pace, "no_speed", {}, false});
    else nodes_.push_back({pace, "speed_arbiter", {{"votes", join(speed)}}, false});
    command = fresh("command");
    std::vector<std::pair<std::string, std::string>> inputs{{"turn", turn}, {"speed", pace}};
    if (const std::string behaviors = behaviors_node(parts); !behaviors.empty()) inputs.emplace_back("behaviors", behaviors);
    nodes_.push_back({command, "steer_speed_command", std::move(inputs), false});
  } else {
    std::string velocity = "{0, 0}";
    if (!vectors.empty()) {
      velocity = fresh("sum");
      nodes_.push_back({velocity, "cooperative_sum",
                        {{"vectors", join(vectors)},
                         {"gains", join(gains)},
                         {"base_speed_mps", speed_node(where)},
                         {"max_speed_mps", arch_key("max_velocity", where)}},
                        false});
    }
    command = fresh("command");
    std::vector<std::pair<std::string, std::string>> inputs{{"velocity", velocity}};
    if (const std::string behaviors = behaviors_node(parts); !behaviors.empty()) inputs.emplace_back("behaviors", behaviors);
    nodes_.push_back({command, "velocity_command", std::move(inputs), false});
  }
  if (!actions.empty()) {
    const std::string action = fresh("action");
    nodes_.push_back({action, "first_action", {{"actions", join(actions)}}, false});
    const std::string with = fresh("command");
    nodes_.push_back({with, "with_action", {{"command", command}, {"action", action}}, false});
    command = with;
  }
  return command;
}

}  // namespace cohort::cdl::elaboration
