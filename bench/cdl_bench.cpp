// cdlc + cnlc on a generated configuration of 1,000 agents (issue target: under
// 500 ms together on the project's 2-core machine): cdlc reads the configuration
// and elaborates the 1,000 bindings into CNL networks; cnlc reads, checks,
// schedules and emits C++ for each, parsing the behavior library once (a
// ParseCache) as one cnlc run over many networks does. Both from memory except
// Cohort's libraries, read from disk once.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/emitter.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

// Files from memory; others from disk, kept after the first read.
class CachingLoader final : public cohort::support::SourceLoader {
 public:
  std::map<std::string, std::string> files;
  bool load(const std::string& path, std::string* text, std::string* error) override {
    const auto it = files.find(path);
    if (it != files.end()) {
      *text = it->second;
      return true;
    }
    if (!disk_.load(path, text, error)) return false;
    files[path] = *text;
    return true;
  }
  bool exists(const std::string& path) override { return files.count(path) != 0 || disk_.exists(path); }

 private:
  cohort::support::FileLoader disk_;
};

std::string configuration(int agents) {
  std::string text =
      "assemblage Patrol(goal: point, spacing: number = 20) = coop {\n"
      "  move_to_goal(goal: goal)                          gain ^patrol_goal_gain = 1;\n"
      "  avoid_obstacles(sphere_m: ^sphere = 10)           gain 1.5;\n"
      "  avoid_robots(sphere_m: 20, min_range_m: 5)        gain 2;\n"
      "  noise(persistence_cycles: 10)                     gain 0.2;\n"
      "};\n";
  for (int i = 0; i < agents; ++i) {
    const std::string n = std::to_string(i);
    text += "agent Robot" + n + " = fsa {\n"
            "  start state Go = Patrol(goal: (" + n + ", " + std::to_string(i % 37) + "));\n"
            "  state Back = Patrol(goal: (0, 0));\n"
            "  state Rest = stop();\n"
            "  Go -> Rest when at_goal(radius_m: 2) or timeout(seconds: " + std::to_string(30 + i % 50) + ");\n"
            "  Rest -> Back when timeout(seconds: 5);\n"
            "  any -> Rest when mission_is(stop);\n"
            "};\n"
            "bind Robot" + n + " to aura on holonomic;\n";
  }
  return text;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main() {
  constexpr int kAgents = 1000;
  const std::string text = configuration(kAgents);
  std::vector<double> cdl_ms, cnl_ms, total_ms;
  std::size_t nodes = 0, cxx_bytes = 0;
  CachingLoader loader;
  loader.files["team.cdl"] = text;
  for (int run = 0; run < 5; ++run) {
    const auto start = Clock::now();
    cohort::cdl::Program program;
    cohort::support::Diagnostics diagnostics;
    cohort::cdl::LoadOptions options;
    options.search_path.push_back(COHORT_CDL_LIBRARY_DIR);
    std::vector<cohort::cdl::CompiledRobot> robots;
    if (!cohort::cdl::load_program("team.cdl", options, loader, program, diagnostics) ||
        !cohort::cdl::elaborate(program, "", robots, diagnostics)) {
      std::fprintf(stderr, "%s", diagnostics.render().c_str());
      return 1;
    }
    const auto middle = Clock::now();
    nodes = 0;
    cxx_bytes = 0;
    // One cnlc run over every network, as a build driving cnlc in one process would:
    // the library is parsed once.
    cohort::cnl::ParseCache cache;
    for (const auto& r : robots) {
      loader.files[r.network + ".cnl"] = r.cnl;
      cohort::cnl::Program cnl_program;
      cohort::cnl::Network network;
      cohort::support::Diagnostics cnl_diagnostics;
      cohort::cnl::LoadOptions cnl_options;
      cnl_options.search_path.push_back(COHORT_CNL_LIBRARY_DIR);
      cnl_options.cache = &cache;
      if (!cohort::cnl::compile(r.network + ".cnl", cnl_options, loader, cnl_program, network, cnl_diagnostics)) {
        std::fprintf(stderr, "%s", cnl_diagnostics.render().c_str());
        return 1;
      }
      cohort::cnl::EmitOptions emit;
      emit.header_name = r.network + ".hpp";
      emit.header_path = emit.header_name;
      emit.source_path = r.network + ".cpp";
      emit.generator = "cdl_bench";
      const auto files = cohort::cnl::emit_cpp(cnl_program, network, emit);
      nodes += network.nodes.size();
      cxx_bytes += files.header.size() + files.source.size();
    }
    const auto end = Clock::now();
    cdl_ms.push_back(std::chrono::duration<double, std::milli>(middle - start).count());
    cnl_ms.push_back(std::chrono::duration<double, std::milli>(end - middle).count());
    total_ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
  }
  std::printf("a configuration of %d agents: %zu CNL nodes, %zu bytes of C++ (median of %zu runs)\n", kAgents, nodes,
              cxx_bytes, total_ms.size());
  std::printf("  cdlc: read + check + elaborate          %8.1f ms\n", median(cdl_ms));
  std::printf("  cnlc: %d networks, read ... emit      %8.1f ms\n", kAgents, median(cnl_ms));
  std::printf("  together                                %8.1f ms   (target < 500 ms)\n", median(total_ms));
  return 0;
}
