#pragma once
/// Whoever watches a run as it goes (the web console): told when it starts, at every
/// turn of the run loop, and when it ends; and asked to wait when the loop holds a
/// tick back (a pause, or the wall clock's pace), so that it can go on answering
/// (its pages' controls) meanwhile. A run with no observer goes exactly as before.

#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/mlab/run/operator_event.hpp"
#include "cohort/mlab/run/progress.hpp"
#include "cohort/mlab/run/team_view.hpp"
#include "cohort/render/world_state.hpp"
#include "cohort/runtime/params/parameter_store.hpp"
#include "cohort/runtime/params/personality.hpp"

#include <chrono>
#include <span>
#include <vector>

namespace cohort::mlab {

class TeamLink;

/// What is known when a run starts.
struct RunStart {
  const Plan& plan;
  const render::WorldState& world;  ///< The world as it starts: area, obstacles, walls, objects, robots.
  bool simulated = true;            ///< In mlab's simulator (it can be paced); false: robots out there.
  /// The robots' parameters, with their ranges, when mlab knows them (the default
  /// robot's); empty otherwise.
  std::span<const runtime::Parameter> parameters;
  /// The run's personality (the traits the operator may move); null: none.
  const runtime::Personality* personality = nullptr;
};

/// One turn of the run loop.
struct RunTurn {
  const TeamView& view;
  const MissionExecutor& executor;
  const std::vector<ProgressEvent>& events;  ///< What happened this turn.
  const std::vector<OperatorEvent>& operated;  ///< The operator's actions this turn, carried out or refused.
  TeamLink& link;                            ///< For what the robots report (TeamLink::reports).
  /// No tick went since the turn before (the run is paused, or waits for the wall clock).
  bool held = false;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_start(const RunStart& start) = 0;
  virtual void on_turn(const RunTurn& turn) = 0;
  /// The loop holds the next tick back: wait up to `duration`, handling what comes.
  virtual void wait(std::chrono::steady_clock::duration duration) = 0;
  /// The run is over (the last turn's view).
  virtual void on_end(const RunTurn& last) = 0;
};

}  // namespace cohort::mlab
