// `regrasp replay`: exit codes, the printed verdict, the JSON and the precise messages for bad input.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "../planner/core/test_files.h"
#include "box_agent_plan.h"
#include "core/plan.h"
#include "sim_fixtures.h"

using namespace regrasp;
using namespace regrasp::test;
using Catch::Matchers::Contains;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs `regrasp replay ARGS` in `dir`, capturing the exit code, stdout and stderr.
Run replay_cmd(const TempDir& dir, const std::string& args) {
  const auto out = dir.path() / "stdout.txt", err = dir.path() / "stderr.txt";
  const std::string cmd = "cd '" + dir.path().string() + "' && '" + REGRASP_BIN + "' replay " + args + " > '" +
                          out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

/// Writes scene.yaml and plan.json (the plan naming scene.yaml) into `dir`.
void write_case(const TempDir& dir, const Plan& plan, const std::string& scene_name = "sim_test") {
  dir.write("scene.yaml", scene_yaml());
  PlanFile f;
  f.scene = "scene.yaml";
  f.scene_name = scene_name;
  f.method = "hand";
  f.solved = true;
  f.status = "solved";
  f.plan = plan;
  f.regrasps = plan.regrasps();
  write_plan_file(f, dir.path() / "plan.json");
}

}  // namespace

TEST_CASE("replay of a valid plan prints validated: true, writes the JSON and exits 0", "[sim][cli]") {
  TempDir dir;
  write_case(dir, make_plan());
  const Run r = replay_cmd(dir, "plan.json --json verdict.json --frames frames --fps 2");
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("validated: true"));
  const auto j = nlohmann::json::parse(read_text(dir.path() / "verdict.json"));
  for (const char* key : {"validated", "goal_reached", "max_penetration_m", "max_object_drift_m",
                          "max_tracking_error_m", "failure_reason", "failure_time_s", "failure_phase"})
    CHECK(j.contains(key));
  CHECK(j.at("validated") == true);
  CHECK(j.at("max_object_drift_m").get<double>() <= 0.005);
  CHECK(std::filesystem::exists(dir.path() / "frames" / "frame_00000.png"));
  CHECK(j.at("frames_written").get<int>() >= 14);  // 2 per second over > 7 s
}

TEST_CASE("replay of a plan that releases early exits 1 with the failure in the JSON", "[sim][cli]") {
  TempDir dir;
  write_case(dir, make_plan(0.0, 0.5));
  const Run r = replay_cmd(dir, "plan.json --scene scene.yaml --json verdict.json");
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Contains("validated: false"));
  const auto j = nlohmann::json::parse(read_text(dir.path() / "verdict.json"));
  CHECK(j.at("validated") == false);
  CHECK(j.at("goal_reached") == false);
  CHECK(j.at("failure_phase") == 2);
  CHECK_THAT(j.at("failure_reason").get<std::string>(), Contains("not in the goal"));
}

TEST_CASE("replay refuses bad input with exit 2 and a precise message", "[sim][cli]") {
  TempDir dir;
  write_case(dir, make_plan());
  SECTION("truncated plan") {
    const std::string text = read_text(dir.path() / "plan.json");
    dir.write("cut.json", text.substr(0, text.size() / 2));
    const Run r = replay_cmd(dir, "cut.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("cut.json") && Contains("not valid JSON"));
  }
  SECTION("plan for another scene (scene_name)") {
    write_case(dir, make_plan(), "tunnel");
    const Run r = replay_cmd(dir, "plan.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("scene_name") && Contains("'tunnel'") && Contains("'sim_test'"));
  }
  SECTION("plan starting away from the agent start") {
    write_case(dir, make_plan(0.5));
    const Run r = replay_cmd(dir, "plan.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("phases[0].path[0]") && Contains("(-1.0000, 0.5000)"));
  }
  SECTION("missing scene file") {
    std::filesystem::remove(dir.path() / "scene.yaml");
    const Run r = replay_cmd(dir, "plan.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("scene.yaml") && Contains("--scene"));
  }
  SECTION("missing plan file") {
    const Run r = replay_cmd(dir, "nothing.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("nothing.json"));
  }
  SECTION("a number beyond double range (was exit 3, internal error)") {
    std::string text = read_text(dir.path() / "plan.json");
    const auto at = text.find("\"time_s\": 0.0");
    REQUIRE(at != std::string::npos);
    dir.write("huge.json", text.replace(at, 14, "\"time_s\": 1e999"));
    const Run r = replay_cmd(dir, "huge.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("huge.json: time_s: a number is too large"));
  }
  SECTION("a plan shifted to 1e14 s or lasting 1e4 s is refused at load") {
    Plan shifted = make_plan();
    for (auto& ph : shifted.phases)
      for (auto& w : ph.path) w.t += 1e14;
    write_case(dir, shifted);
    Run r = replay_cmd(dir, "plan.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("plan.json: phases[0].path[0][0]: found 1"));
    Plan longer = make_plan();
    longer.phases.back().path.push_back(longer.phases.back().path.back());
    longer.phases.back().path.back().t = 1e4;
    write_case(dir, longer);
    r = replay_cmd(dir, "plan.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("plan.json: phases[") && Contains("a plan may last at most 3600.0 s"));
  }
  SECTION("two waypoints of a phase at the same time are refused at load, naming the file") {
    // The replay refused them too, but as "plan: phases[0].path[1].t: ...", without the file.
    Plan twice = make_plan();
    twice.phases.front().path[1].t = twice.phases.front().path[0].t;
    write_case(dir, twice);
    const Run r = replay_cmd(dir, "plan.json");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains("plan.json: phases[0].path[1][0]: t = ") && Contains("repeats the previous waypoint's time"));
  }
}

TEST_CASE("replay of a turning pusher's plan (a box agent) validates, with its strobe picture", "[sim][cli][body]") {
  // scenes/test/pusher_doorway.yaml: the pusher turns to pass the doorway and pushes the box into the goal.
  TempDir dir;
  PlanFile f;
  f.scene = (std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/pusher_doorway.yaml").string();
  f.scene_name = "pusher_doorway";
  f.method = "hand";
  f.solved = true;
  f.status = "solved";
  f.plan = pusher_doorway_plan();
  f.regrasps = f.plan.regrasps();
  write_plan_file(f, dir.path() / "plan.json");
  const Run r = replay_cmd(dir, "plan.json --json verdict.json --strobe strobe.png");
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("validated: true"));
  CHECK(std::filesystem::file_size(dir.path() / "strobe.png") > 1000);
  // Held at yaw 0 the pusher hits the doorway's wall: exit 1.
  f.plan = pusher_doorway_plan(false);
  write_plan_file(f, dir.path() / "flat.json");
  const Run flat = replay_cmd(dir, "flat.json");
  CHECK(flat.code == 1);
  CHECK_THAT(flat.out, Contains("validated: false"));
}
