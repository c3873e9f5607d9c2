// --fault SPEC: what each kind of fault reads, and the message for one it cannot.
#include "cohort/sim/server/fault_plan.hpp"

#include <catch2/catch.hpp>

using cohort::sim::FaultPlan;

namespace {

// The robots of a two-robot run: "scouts-1" is 0, "scouts-2" is 1, or by number.
std::optional<std::int32_t> named(std::string_view name) {
  if (name == "scouts-1" || name == "0") return 0;
  if (name == "scouts-2" || name == "1") return 1;
  return std::nullopt;
}

std::string refusal(std::string_view spec) {
  FaultPlan plan;
  std::string error;
  CHECK_FALSE(cohort::sim::add_fault(spec, named, &plan, &error));
  CHECK(plan.empty());
  return error;
}

}  // namespace

TEST_CASE("every kind of fault reads its robot by name or number and its mission times") {
  FaultPlan plan;
  std::string error;
  REQUIRE(cohort::sim::add_fault("loss=0.2", named, &plan, &error));
  REQUIRE(cohort::sim::add_fault("teammates-latency=7", named, &plan, &error));
  REQUIRE(cohort::sim::add_fault("partition=scouts-2@100..150.5", named, &plan, &error));
  REQUIRE(cohort::sim::add_fault("kill=0@60", named, &plan, &error));
  REQUIRE(cohort::sim::add_fault("freeze=scouts-1@10..20", named, &plan, &error));
  REQUIRE(cohort::sim::add_fault("latency=0.5,jitter=0.2", named, &plan, &error));
  REQUIRE(cohort::sim::add_fault("clock-skew=scouts-2:-30.5", named, &plan, &error));
  CHECK(plan.loss == 0.2);
  CHECK(plan.teammates_latency_s == 7.0);
  REQUIRE(plan.partitions.size() == 1);
  CHECK(plan.partitions[0].robot_id == 1);
  CHECK(plan.partitions[0].from_s == 100.0);
  CHECK(plan.partitions[0].until_s == 150.5);
  REQUIRE(plan.kills.size() == 1);
  CHECK(plan.kills[0].robot_id == 0);
  CHECK(plan.kills[0].from_s == 60.0);
  REQUIRE(plan.freezes.size() == 1);
  CHECK(plan.freezes[0].until_s == 20.0);
  CHECK(plan.latency_s == 0.5);
  CHECK(plan.jitter_s == 0.2);
  CHECK(plan.skew_of(1) == -30.5);
  CHECK(plan.skew_of(0) == 0.0);
  CHECK(cohort::sim::describe_faults(plan) ==
        "loss=0.2\nlatency=0.5,jitter=0.2\nteammates-latency=7\nclock-skew=robot 1:-30.5\n"
        "partition=robot 1@100..150.5\nkill=robot 0@60\nfreeze=robot 0@10..20\n");
  FaultPlan alone;
  REQUIRE(cohort::sim::add_fault("latency=3", named, &alone, &error));
  CHECK(alone.latency_s == 3.0);
  CHECK(alone.jitter_s == 0.0);
  CHECK_FALSE(alone.sensors_only());
}

TEST_CASE("a robot is cut off from the start of its partition until, not including, its end") {
  FaultPlan plan;
  std::string error;
  REQUIRE(cohort::sim::add_fault("partition=scouts-2@100..150", named, &plan, &error));
  CHECK_FALSE(plan.partitioned(1, 99.9));
  CHECK(plan.partitioned(1, 100.0));
  CHECK(plan.partitioned(1, 149.9));
  CHECK_FALSE(plan.partitioned(1, 150.0));
  CHECK_FALSE(plan.partitioned(0, 120.0));
}

TEST_CASE("a fault that cannot be read is refused with what is wrong, naming the spec") {
  CHECK(refusal("loss") ==
        "--fault 'loss': takes KIND=VALUE: loss=P, latency=T[,jitter=J], teammates-latency=T, clock-skew=ROBOT:S, "
        "partition=ROBOT@T1..T2, kill=ROBOT@T or freeze=ROBOT@T1..T2");
  CHECK(refusal("loss=1.5") == "--fault 'loss=1.5': loss is a probability from 0 to 1");
  CHECK(refusal("loss=nan") == "--fault 'loss=nan': loss is a probability from 0 to 1");
  CHECK(refusal("drop=0.1") ==
        "--fault 'drop=0.1': no fault 'drop' (loss, latency, teammates-latency, clock-skew, partition, kill, freeze)");
  CHECK(refusal("latency=-1") == "--fault 'latency=-1': latency is a number of seconds >= 0");
  CHECK(refusal("latency=1,jitter=") == "--fault 'latency=1,jitter=': jitter is a number of seconds >= 0");
  CHECK(refusal("latency=1,spread=2") == "--fault 'latency=1,spread=2': takes latency=T or latency=T,jitter=J");
  CHECK(refusal("clock-skew=scouts-1") == "--fault 'clock-skew=scouts-1': takes clock-skew=ROBOT:S");
  CHECK(refusal("clock-skew=scouts-7:3") == "--fault 'clock-skew=scouts-7:3': no robot 'scouts-7' in the run");
  CHECK(refusal("clock-skew=scouts-1:x") == "--fault 'clock-skew=scouts-1:x': the skew 'x' is not a number of seconds");
  CHECK(refusal("teammates-latency=-1") == "--fault 'teammates-latency=-1': teammates-latency is a number of seconds >= 0");
  CHECK(refusal("kill=scouts-9@10") == "--fault 'kill=scouts-9@10': no robot 'scouts-9' in the run");
  CHECK(refusal("kill=scouts-1") == "--fault 'kill=scouts-1': takes ROBOT@T");
  CHECK(refusal("kill=scouts-1@-3") == "--fault 'kill=scouts-1@-3': the time '-3' is not a number of seconds >= 0");
  CHECK(refusal("partition=scouts-1@20") == "--fault 'partition=scouts-1@20': takes ROBOT@T1..T2");
  CHECK(refusal("freeze=scouts-1@20..10") ==
        "--fault 'freeze=scouts-1@20..10': the times '20..10' are not T1..T2 with 0 <= T1 < T2");
}
