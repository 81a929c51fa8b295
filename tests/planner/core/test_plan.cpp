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
  CHECK_FALSE(j.contains("regrasps_before_shortcut"));  // left out unless the planner shortened the plan
  PlanFile shortened = f;
  shortened.regrasps_before_shortcut = 7;
  CHECK(to_json(shortened)["regrasps_before_shortcut"] == 7);
  CHECK(plan_from_json(to_json(shortened), "mem").regrasps_before_shortcut == 7);
  CHECK_FALSE(g.regrasps_before_shortcut.has_value());
}

TEST_CASE("fallbacks per phase and the search's own verdict round-trip, and bad ones name the field", "[plan]") {
  PlanFile f = sample();
  CHECK_FALSE(to_json(f).contains("fallbacks"));  // left out when no phase came by a fallback
  CHECK_FALSE(to_json(f)["phases"][1].contains("fallbacks"));
  CHECK_FALSE(to_json(f).contains("search_validated"));
  f.plan.phases[1].fallbacks = kFallbackSeed | kFallbackFreeGrasp;
  f.plan.phases[2].fallbacks = kFallbackSeed;
  f.plan.phases[3].fallbacks = kFallbackAcceptable | kFallbackUnconvergedWindow;
  f.validated = true;
  f.search_validated = false;
  const auto j = to_json(f);
  CHECK(j["phases"][1]["fallbacks"] == nlohmann::json({"seed", "free-grasp"}));
  CHECK(j["fallbacks"] == nlohmann::json({{"acceptable", 1}, {"free-grasp", 1}, {"seed", 2}, {"unconverged-window", 1}}));
  CHECK(j["search_validated"] == false);
  const PlanFile g = plan_from_json(j, "mem");
  for (size_t k = 0; k < 4; ++k) CHECK(g.plan.phases[k].fallbacks == f.plan.phases[k].fallbacks);
  CHECK(g.plan.fallback_counts() == f.plan.fallback_counts());
  CHECK(g.search_validated == std::optional<bool>(false));
  auto bad = j;
  bad["phases"][2]["fallbacks"] = {"seed", "magic"};
  CHECK_THROWS_WITH(plan_from_json(bad, "p.json"), Catch::Contains("phases[2].fallbacks") && Catch::Contains("magic"));
  bad = j;
  bad["search_validated"] = "yes";
  CHECK_THROWS_WITH(plan_from_json(bad, "p.json"), Catch::Contains("search_validated"));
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
  j["phases"][1]["path"][1][0] = 0.6;  // within a phase, a repeated time (the replay refused it as "plan: ...")
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"),
                    Catch::StartsWith("p.json: phases[1].path[1][0]: t = 0.6 s repeats the previous waypoint's time"));
  j = to_json(sample());
  j["phases"][2]["path"][0][0] = 1.0;  // a phase may start at the previous phase's last time
  CHECK_NOTHROW(plan_from_json(j, "p.json"));
  j = to_json(sample());
  j.erase("seed");
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Catch::Contains("seed") && Catch::Contains("missing"));
  j = to_json(sample());
  j["phases"][0]["kind"] = "fly";
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Catch::Contains("transit"));
  CHECK_THROWS_AS(read_plan_file("/nonexistent/plan.json"), InputError);
}

TEST_CASE("the search's attempts round-trip and malformed ones name the entry and field", "[plan]") {
  PlanFile f = sample();
  CHECK_FALSE(to_json(f).contains("attempts"));  // left out when the planner made none
  f.attempts.push_back({"use_grasp", "stick", 0, {1.0, 2.0}, {1.5, 2.0}, 3, 7, "none", 2, 0.25});
  f.attempts.push_back({"solve_lgp", "stick", 1, {1.5, 2.0}, {4.0, 0.5}, -1, -1, "nlp_infeasible", 5, 1.5});
  const nlohmann::json j = to_json(f);
  REQUIRE(j["attempts"].size() == 2);
  CHECK(j["attempts"][1]["cause"] == "nlp_infeasible");
  CHECK(j["attempts"][0]["from"] == nlohmann::json::array({1.0, 2.0}));
  CHECK(plan_from_json(j, "mem").attempts == f.attempts);
  nlohmann::json bad = j;
  bad["attempts"][1]["grasp"] = -2;
  CHECK_THROWS_WITH(plan_from_json(bad, "p.json"), Catch::StartsWith("p.json: attempts[1].grasp: "));
  bad = j;
  bad["attempts"][0].erase("cause");
  CHECK_THROWS_WITH(plan_from_json(bad, "p.json"), Catch::Contains("attempts[0].cause") && Catch::Contains("missing"));
  bad = j;
  bad["attempts"][0]["to"] = {1.0};
  CHECK_THROWS_WITH(plan_from_json(bad, "p.json"), Catch::Contains("attempts[0].to"));
  bad = j;
  bad["attempts"] = "many";
  CHECK_THROWS_WITH(plan_from_json(bad, "p.json"), Catch::StartsWith("p.json: attempts: "));
}

namespace {
/// The sample plan as JSON text with the first occurrence of `from` replaced by `to`.
std::string sample_text_with(const std::string& from, const std::string& to) {
  std::string text = to_json(sample()).dump();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}
std::string error_of(const std::string& text) {
  try {
    (void)parse_plan_text(text, "p.json");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("p.json: "));
    return e.what();
  }
  FAIL("the plan loaded, expected an InputError");
  return {};
}
}  // namespace

TEST_CASE("numbers beyond double range name the file and the field", "[plan][limits]") {
  // nlohmann throws out_of_range 406 for these; it used to escape as an internal error (exit 3).
  CHECK_THAT(error_of(sample_text_with("[0.5,1.5,2.0]", "[0.5,1e999,2.0]")),
             Catch::StartsWith("p.json: phases[0].path[1][1]: a number is too large"));
  CHECK_THAT(error_of(sample_text_with("\"nlp_solves\":0", "\"nlp_solves\":" + std::string(5000, '9'))),
             Catch::StartsWith("p.json: nlp_solves: a number is too large"));
  CHECK_THAT(error_of("1e999"), Catch::StartsWith("p.json: (top level): a number is too large"));
  CHECK_NOTHROW(parse_plan_text(to_json(sample()).dump(), "p.json"));
}

TEST_CASE("seeds and counts are integers in range", "[plan][limits]") {
  CHECK_THAT(error_of(sample_text_with("\"seed\":3", "\"seed\":-1")),
             Catch::Contains("p.json: seed: found -1, expected an integer in [0, 18446744073709551615]"));
  CHECK_THAT(error_of(sample_text_with("\"seed\":3", "\"seed\":3.5")), Catch::Contains("seed: found 3.5"));
  CHECK(parse_plan_text(sample_text_with("\"seed\":3", "\"seed\":18446744073709551615"), "p.json").seed ==
        18446744073709551615ULL);
  CHECK_THAT(error_of(sample_text_with("\"nlp_solves\":0", "\"nlp_solves\":1e308")),
             Catch::Contains("p.json: nlp_solves: found 1e+308, expected an integer in [0, 1000000000]"));
  CHECK_THAT(error_of(sample_text_with("\"regrasps\":0", "\"regrasps\":-2")), Catch::Contains("regrasps: found -2"));
  CHECK_THAT(error_of(sample_text_with("\"time_s\":1.5", "\"time_s\":-1.5")), Catch::Contains("time_s: found -1.5"));
  CHECK_THAT(error_of(sample_text_with("\"regrasps\":0", "\"regrasps\":0,\"regrasps_before_shortcut\":-1")),
             Catch::Contains("regrasps_before_shortcut: found -1"));
}

TEST_CASE("waypoints are in range and a plan lasts at most the stated duration", "[plan][limits]") {
  CHECK_THAT(error_of(sample_text_with("[0.5,1.5,2.0]", "[0.5,1e18,2.0]")),
             Catch::Contains("p.json: phases[0].path[1][1]: found 1e+18, expected a number in [-10000.0, 10000.0]"));
  CHECK_THAT(error_of(sample_text_with("[0.2,0.0]", "[0.2,-1e300]")), Catch::Contains("phases[1].grasp[1]: found"));
  CHECK_THAT(error_of(sample_text_with("[0.0,1.0,2.0]", "[100000000000000.0,1.0,2.0]")),
             Catch::Contains("phases[0].path[0][0]: found 100000000000000.0, expected a number in [-1000000000.0, "
                             "1000000000.0]"));
  CHECK_THAT(error_of(sample_text_with("[2.0,0.0,0.0]", "[1e4,0.0,0.0]")),
             Catch::Contains("p.json: phases[3].path[1][0]: t = 10000.0 s is 10000.0 s after the first waypoint; a "
                             "plan may last at most 3600.0 s"));
  CHECK_NOTHROW(parse_plan_text(sample_text_with("[2.0,0.0,0.0]", "[999.0,0.0,0.0]"), "p.json"));
}

TEST_CASE("slowed stretches one phase's waypoint times and shifts the later ones", "[plan]") {
  const Plan plan = sample().plan;
  const Plan s = slowed(plan, 1, 3.0);
  REQUIRE(s.phases.size() == plan.phases.size());
  CHECK(s.phases[0].path[1].t == plan.phases[0].path[1].t);  // before: unchanged
  CHECK(s.phases[1].path[0].t == Approx(0.6));               // the phase starts when it did
  CHECK(s.phases[1].path[1].t == Approx(0.6 + 3.0 * 0.4));   // and lasts three times as long
  CHECK(s.phases[2].path[0].t == Approx(1.1 + 0.8));         // later phases shift by the 0.8 s added
  CHECK(s.phases[3].path[1].t == Approx(2.0 + 0.8));
  for (std::size_t k = 0; k < s.phases.size(); ++k)
    for (std::size_t i = 0; i < s.phases[k].path.size(); ++i) {
      CHECK(s.phases[k].path[i].x == plan.phases[k].path[i].x);
      CHECK(s.phases[k].path[i].y == plan.phases[k].path[i].y);
    }
  CHECK(slowed(plan, 2, 1.0) == plan);
  CHECK_FALSE(s == plan);
  REQUIRE_THROWS_AS(slowed(plan, 4, 2.0), InputError);
  REQUIRE_THROWS_AS(slowed(plan, 0, 0.5), InputError);
  REQUIRE_THROWS_AS(slowed(plan, 0, std::nan("")), InputError);
}
