// CNL's two figures (issue targets on the project's 2-core machine):
//  - the formation robot compiled from CNL against the hand-written C++ controller
//    of the same network, stepped side by side on the same perception (50
//    obstacles, 10 teammates, all six schemas): generated / hand-written <= 1.1;
//  - cnlc on a generated network of 10,000 nodes (read, check, schedule, emit):
//    under 200 ms.
// The two controllers are timed in alternating blocks so that a noisy machine
// slows both alike; the figures are medians over the blocks.

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/emitter.hpp"
#include "cohort/runtime/controllers/formation_robot.hpp"
#include "cohort/runtime/rng.hpp"
#include "crowded_perception.hpp"
#include "formation_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Nanoseconds per step over `steps` steps.
double time_steps(cohort::runtime::Controller& controller, const cohort::runtime::Perception& p, int steps) {
  cohort::runtime::Command command;
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) {
    controller.step(p, command);
    asm volatile("" : : "g"(&command) : "memory");  // keep every step
  }
  return std::chrono::duration<double, std::nano>(Clock::now() - start).count() / steps;
}

void step_ratio() {
  cohort::runtime::FormationRobotConfig config;
  config.detect_obstacle_range_m = 100;  // all 50 obstacles in view
  std::string error;
  auto hand = cohort::runtime::FormationRobot::create(config, &error);
  auto generated = cohort::generated::formation_robot::FormationRobot::create(1, &error);
  if (!hand || !generated || !generated->parameters().set("detect_obs_range", 100, &error)) {
    std::fprintf(stderr, "cnl_bench: %s\n", error.c_str());
    std::exit(1);
  }
  const auto p = cohort::bench::crowded_perception();
  // Both give the same command on this perception (the tests show it on whole runs).
  cohort::runtime::Command a, b;
  hand->step(p, a);
  generated->step(p, b);
  if (a.velocity_mps != b.velocity_mps) std::fprintf(stderr, "cnl_bench: the two controllers disagree\n");

  constexpr int kBlocks = 41;
  constexpr int kSteps = 20000;
  std::vector<double> hand_ns, generated_ns, ratios;
  for (int block = 0; block < kBlocks; ++block) {
    const double h = time_steps(*hand, p, kSteps);
    const double g = time_steps(*generated, p, kSteps);
    hand_ns.push_back(h);
    generated_ns.push_back(g);
    ratios.push_back(g / h);
  }
  std::printf("formation robot step, 50 obstacles, 10 teammates (median of %d blocks of %d steps)\n", kBlocks, kSteps);
  std::printf("  hand-written C++      %8.1f ns\n", median(hand_ns));
  std::printf("  generated from CNL    %8.1f ns\n", median(generated_ns));
  std::printf("  ratio generated/hand  %8.3f   (target <= 1.1)\n", median(ratios));
}

// A network of `blocks` * 10 nodes + 2, declared in a shuffled order (so the
// schedule has to reorder it), with a dependency chain through every block.
std::string big_network(int blocks) {
  std::vector<std::string> decls;
  for (int k = 0; k < blocks; ++k) {
    const std::string i = std::to_string(k);
    decls.push_back("node o" + i + " is own_position;\n");
    decls.push_back("node m" + i + " is mission;\n");
    decls.push_back("node g" + i + " is mission_goal_offset with step = m" + i + "; position = o" + i + "; nend\n");
    decls.push_back("node h" + i + " is mission_has_goal with step = m" + i + "; nend\n");
    decls.push_back("node go" + i + " is move_to_goal with goal_offset = g" + i + "; active = h" + i + "; nend\n");
    decls.push_back("node t" + i + " is detect_teammates;\n");
    decls.push_back("node ar" + i + " is avoid_robot with teammates = t" + i +
                    "; sphere_m = sphere; min_range_m = min_range; nend\n");
    decls.push_back("node c" + i + " is choose_vector with condition = h" + i + "; if_true = go" + i +
                    "; if_false = ar" + i + "; nend\n");
    decls.push_back("node n" + i + " is negate with a = h" + i + "; nend\n");
    decls.push_back("node s" + i + " is choose_vector with condition = n" + i + "; if_true = c" + i +
                    "; if_false = " + (k == 0 ? "c0" : "s" + std::to_string(k - 1)) + "; nend\n");
  }
  cohort::runtime::Rng rng(7);
  for (std::size_t i = decls.size() - 1; i > 0; --i)
    std::swap(decls[i], decls[static_cast<std::size_t>(rng.uniform(0, static_cast<double>(i + 1))) % (i + 1)]);
  std::string text = "use \"aura.cnl\";\nnetwork big;\nparam number sphere = 30;\nparam number min_range = 15;\n";
  for (const auto& d : decls) text += d;
  text += "public node sum is cooperative_sum with vectors = s" + std::to_string(blocks - 1) + "; gains = 1; nend\n";
  text += "public node drive is velocity_command with velocity = sum; nend\n";
  return text;
}

void compile_time() {
  const std::string text = big_network(1000);
  std::vector<double> ms;
  std::size_t nodes = 0, header_bytes = 0;
  for (int run = 0; run < 7; ++run) {
    cohort::support::FileLoader disk;
    // The network from memory, the library from disk (as cnlc reads it).
    struct Loader final : cohort::support::SourceLoader {
      cohort::support::FileLoader* disk;
      const std::string* text;
      bool load(const std::string& path, std::string* out, std::string* error) override {
        if (path == "big.cnl") {
          *out = *text;
          return true;
        }
        return disk->load(path, out, error);
      }
      bool exists(const std::string& path) override { return path == "big.cnl" || disk->exists(path); }
    } loader;
    loader.disk = &disk;
    loader.text = &text;
    const auto start = Clock::now();
    cohort::cnl::Program program;
    cohort::cnl::Network network;
    cohort::support::Diagnostics diagnostics;
    cohort::cnl::LoadOptions options;
    options.search_path.push_back(COHORT_CNL_LIBRARY_DIR);
    if (!cohort::cnl::compile("big.cnl", options, loader, program, network, diagnostics)) {
      std::fprintf(stderr, "%s", diagnostics.render().c_str());
      std::exit(1);
    }
    cohort::cnl::EmitOptions emit;
    emit.header_name = "big.hpp";
    emit.header_path = "big.hpp";
    emit.source_path = "big.cpp";
    emit.generator = "cnl_bench";
    const auto files = cohort::cnl::emit_cpp(program, network, emit);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    nodes = network.nodes.size();
    header_bytes = files.header.size() + files.source.size();
  }
  std::printf("cnlc on a generated network: %zu nodes, %zu bytes of C++ out\n", nodes, header_bytes);
  std::printf("  read + check + schedule + emit  %8.1f ms (median of %zu; target < 200 ms)\n", median(ms), ms.size());
}

}  // namespace

int main() {
  step_ratio();
  compile_time();
  return 0;
}
