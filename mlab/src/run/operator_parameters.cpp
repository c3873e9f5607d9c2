#include "operator_parameters.hpp"

#include <utility>

namespace cohort::mlab {
namespace {

// The keys an action changes on a robot with `personality`.
std::vector<std::string> keys_of(const OperatorAction& a, const runtime::Personality& personality) {
  if (a.verb == OperatorVerb::param) return {a.name};
  std::vector<std::string> keys;
  if (const runtime::Slider* slider = personality.find(a.name))
    for (const auto& p : slider->parameters) keys.push_back(p.key);
  return keys;
}

}  // namespace

bool change_parameters(const OperatorAction& a, const std::vector<runtime::Controller*>& controllers,
                       const runtime::Personality* personality, std::string* why) {
  const runtime::Personality none;
  // What each controller had, to put back when one refuses.
  std::vector<std::pair<std::size_t, std::vector<std::pair<std::string, double>>>> before;
  auto undo = [&] {
    for (auto it = before.rbegin(); it != before.rend(); ++it)
      for (auto kv = it->second.rbegin(); kv != it->second.rend(); ++kv)
        controllers[it->first]->parameters().set(kv->first, kv->second, nullptr);
  };
  bool trait_found = false;
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    if (a.verb == OperatorVerb::param && a.robot_id >= 0 && static_cast<std::size_t>(a.robot_id) != i) continue;
    // The run's personality file, and the traits the robot declares that it does not have.
    const runtime::Personality traits =
        runtime::merge_personalities(personality ? *personality : none, controllers[i]->personality());
    // A trait moves on the robots that have it.
    if (a.verb == OperatorVerb::personality && traits.find(a.name) == nullptr) continue;
    trait_found = true;
    runtime::ParameterStore& store = controllers[i]->parameters();
    std::vector<std::pair<std::string, double>> old;
    for (const auto& key : keys_of(a, traits))
      if (const auto v = store.get(key)) old.emplace_back(key, *v);
    std::string error;
    const bool ok = a.verb == OperatorVerb::param ? store.set(a.name, a.value, &error)
                                                  : runtime::apply_slider(traits, a.name, a.value, store, &error);
    if (!ok) {
      undo();
      *why = "robot " + std::to_string(i) + ": " + error;
      return false;
    }
    before.emplace_back(i, std::move(old));
  }
  if (a.verb == OperatorVerb::personality && !trait_found) {
    *why = personality == nullptr ? "the run has no personality file, and no robot declares trait '" + a.name + "'"
                                  : "neither the personality file nor any robot has trait '" + a.name + "'";
    return false;
  }
  if (a.verb == OperatorVerb::param && a.robot_id >= 0 && static_cast<std::size_t>(a.robot_id) >= controllers.size()) {
    *why = "no robot " + std::to_string(a.robot_id);
    return false;
  }
  return true;
}

lcmt_parameter_change parameter_message(const OperatorAction& a, std::int32_t target_robot_id, std::int64_t utime) {
  lcmt_parameter_change m{};
  m.utime = utime;
  m.target_robot_id = target_robot_id;
  if (a.verb == OperatorVerb::personality) {
    m.kind = lcmt_parameter_change::KIND_SLIDER;
    m.slider_title = a.name;
    m.slider_position = a.value;
  } else {
    m.kind = lcmt_parameter_change::KIND_KEY_VALUE;
    m.key = a.name;
    m.value = a.value;
  }
  return m;
}

}  // namespace cohort::mlab
