// PLAN.json: round trip and precise errors for malformed input.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/plan.h"

using namespace regrasp;

namespace {
PlanFile sample() {
  PlanFile f;
  f.scene = "scenes/tunnel.yaml";
  f.scene_name = "tunnel";
  f.method = "rmp";
  f.seed = 3;
  f.solved = true;
  f.status = "solved";
  f.time_s = 1.5;
  f.plan.phases.push_back({PhaseKind::kTransit, std::nullopt, {{0.0, 1.0, 2.0}, {0.5, 1.5, 2.0}}});
  f.plan.phases.push_back({PhaseKind::kTransfer, Vec2(0.2, 0.0), {{0.6, 1.5, 2.0}, {1.0, 1.0, 1.0}}});
  f.plan.phases.push_back({PhaseKind::kTransit, std::nullopt, {{1.1, 1.0, 1.2}}});
  f.plan.phases.push_back({PhaseKind::kTransfer, Vec2(0.0, 0.2), {{1.2, 1.0, 1.2}, {2.0, 0.0, 0.0}}});
  return f;
}
}  // namespace

TEST_CASE("plan file round trip", "[plan]") {
  const PlanFile f = sample();
  const PlanFile g = plan_from_json(to_json(f), "mem");
  CHECK(g.scene == f.scene);
  CHECK(g.scene_name == "tunnel");
  CHECK(g.seed == 3);
  CHECK_FALSE(g.validated.has_value());
  REQUIRE(g.plan.phases.size() == 4);
  CHECK(g.plan.phases[1].grasp->x() == 0.2);
  CHECK(g.plan.regrasps() == 1);
  CHECK(g.plan.duration() == 2.0);
  const auto j = to_json(f);
  for (const char* k : {"scene", "method", "seed", "solved", "validated", "time_s", "map_time_s",
                        "refine_time_s", "nlp_solves", "regrasps", "phases"})
    CHECK(j.contains(k));
  CHECK(j["validated"].is_null());
  CHECK(j["phases"][0]["grasp"].is_null());
}

TEST_CASE("malformed plan files name the field", "[plan]") {
  auto j = to_json(sample());
  j["phases"][1]["grasp"] = nullptr;
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Catch::Contains("p.json") && Catch::Contains("phases[1].grasp"));
  j = to_json(sample());
  j["phases"][0]["path"][1] = {0.5, 1.0};
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Catch::Contains("phases[0].path[1]"));
  j = to_json(sample());
  j["phases"][2]["path"][0][0] = 0.1;  // time goes backwards
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Catch::Contains("backwards"));
  j = to_json(sample());
  j.erase("seed");
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Catch::Contains("seed") && Catch::Contains("missing"));
  j = to_json(sample());
  j["phases"][0]["kind"] = "fly";
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Catch::Contains("transit"));
  CHECK_THROWS_AS(read_plan_file("/nonexistent/plan.json"), InputError);
}
