#pragma once
// The parts of a frame that pages also get on their own when they open: a robot's
// report and an event.

#include "cohort/console/frame.hpp"
#include "cohort/mlab/run/team_view.hpp"

#include <nlohmann/json.hpp>

namespace cohort::console {

/// {"id":..,"reported":..,"state":"..","behaviors":[[name,gain],..],"parameters":{key:value,..}}
nlohmann::json report_json(const mlab::RobotReport& report);

/// {"kind":"step_started","t":12.3,"step":1,"text":"..."}
nlohmann::json event_json(const FrameEvent& event);

}  // namespace cohort::console
