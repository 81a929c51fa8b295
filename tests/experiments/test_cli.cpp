// The `regrasp` binary: info and render on valid scenes, exit code 2 and one stderr message on bad input.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "../planner/core/test_files.h"
#include "core/plan.h"

using Catch::Matchers::Contains;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs `regrasp ARGS` from the source root, capturing exit code, stdout and stderr.
Run run(const std::string& args) {
  regrasp::test::TempDir dir;
  const auto out = dir.path() / "out.txt", err = dir.path() / "err.txt";
  const std::string cmd = "cd '" + std::string(REGRASP_SOURCE_DIR) + "' && '" + REGRASP_BIN + "' " + args + " > '" +
                          out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace

TEST_CASE("info prints a summary of a valid scene", "[cli]") {
  const Run r = run("info scenes/test/mesh_obstacle.yaml");
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Contains("mesh_obstacle"));
  CHECK_THAT(r.out, Contains("disc r 0.150 m"));
  CHECK_THAT(r.out, Contains("robots/disc_agent.urdf"));
  CHECK_THAT(r.out, Contains("4 (1 box, 1 cylinder, 2 mesh)"));
  CHECK_THAT(r.out, Contains("rock.stl"));
}

TEST_CASE("render writes a PNG and an SVG", "[cli]") {
  regrasp::test::TempDir dir;
  const auto png = dir.path() / "scene.png";
  Run r = run("render scenes/test/mesh_obstacle.yaml -o '" + png.string() + "' --width 400");
  CHECK(r.code == 0);
  const std::string bytes = slurp(png);
  REQUIRE(bytes.size() > 1000);
  CHECK(bytes.substr(1, 3) == "PNG");
  const auto svg = dir.path() / "scene.svg";
  r = run("render scenes/test/basic.yaml -o '" + svg.string() + "'");
  CHECK(r.code == 0);
  CHECK_THAT(slurp(svg), Contains("<svg"));
}

TEST_CASE("bad input exits 2 with one message naming the file and key", "[cli]") {
  regrasp::test::TempDir dir;
  const auto scene = dir.write("typo.yaml", "name: t\nbounds: [-1, -1, 1, 1]\nrobots: x.urdf\n");
  const Run r = run("info '" + scene.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains(scene.string() + ":3: robots: unknown key 'robots'; did you mean 'robot'?"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);

  const auto urdf = dir.write("bad.urdf", "<robot name='a'>");
  const auto scene2 = dir.write("bad_robot.yaml", "name: t\nbounds: [-1, -1, 1, 1]\nrobot: bad.urdf\n"
                                                  "agent_start: [0, 0]\nobject: {shape: {box: [0.1, 0.1, 0.1]}, "
                                                  "start: [0.5, 0.5]}\ngoal: {center: [0, 0.5], size: [0.1, 0.1]}\n");
  const Run r2 = run("render '" + scene2.string() + "' -o '" + (dir.path() / "x.png").string() + "'");
  CHECK(r2.code == 2);
  CHECK_THAT(r2.err, Contains("robot: " + urdf.string() + ": not a valid URDF"));
  CHECK(std::count(r2.err.begin(), r2.err.end(), '\n') == 1);  // urdfdom's own logging is captured
}

TEST_CASE("usage errors exit 2, --help exits 0", "[cli]") {
  CHECK(run("info").code == 2);
  CHECK(run("render scenes/test/basic.yaml").code == 2);                  // no -o
  const Run bad_ext = run("render scenes/test/basic.yaml -o /tmp/regrasp-cli-test.jpg");
  CHECK(bad_ext.code == 2);
  CHECK_THAT(bad_ext.err, Contains(".png or .svg"));
  CHECK(run("info /nonexistent.yaml").code == 2);
  const Run help = run("render --help");
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Contains("--width"));
  CHECK_THAT(help.out, Contains(".png or .svg"));
}

TEST_CASE("plan: option sets and --no-NAME flags - unknown ones exit 2 naming the valid ones", "[cli][options]") {
  const Run bad = run("plan scenes/maze1.yaml --method rmp+bogus");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.err, Contains("unknown option 'bogus'") && Contains("premap, tried, penalty") &&
                          Contains("agent-reach"));
  const Run misapplied = run("plan scenes/maze1.yaml --method rnd --no-tried");
  CHECK(misapplied.code == 2);
  CHECK_THAT(misapplied.err, Contains("'tried' does not apply to rnd"));
  const Run both = run("plan scenes/maze1.yaml --no-comfort --margin 0.02");
  CHECK(both.code == 2);
  CHECK_THAT(both.err, Contains("--margin"));
  const Run help = run("plan --help");
  CHECK(help.code == 0);
  for (const char* flag : {"--paper", "--no-premap", "--no-tried", "--no-penalty", "--no-lower-source",
                           "--no-regrasp-cost", "--no-comfort", "--no-agent-reach"})
    CHECK_THAT(help.out, Contains(flag));

  regrasp::test::TempDir dir;
  const auto plan = dir.path() / "plan.json";
  const Run ok = run("plan scenes/cage_small.yaml --no-premap --no-replay --time-limit 3600 -q -o '" + plan.string() + "'");
  CHECK(ok.code == 0);
  const std::string json = slurp(plan);
  CHECK_THAT(json, Contains("\"method\": \"rmp+no-premap\""));
  CHECK_THAT(json, !Contains("\"map_time_s\": 0.0,"));  // the map was built first
  const Run list = run("bench --suite quick --methods rmp+paper,rmpfix+tried --dry-run");
  CHECK(list.code == 0);
  CHECK_THAT(list.out, Contains(" rmp+paper 1") && Contains(" rmpfix+tried 1"));
  const Run bench_bad = run("bench --suite quick --methods rmp+nope --dry-run");
  CHECK(bench_bad.code == 2);
  CHECK_THAT(bench_bad.err, Contains("unknown option 'nope'"));
}

namespace {
/// scenes/test/basic.yaml with `from` replaced by `to`, written into `dir` (paths made absolute).
std::filesystem::path basic_with(const regrasp::test::TempDir& dir, const std::string& from, const std::string& to) {
  std::string text = slurp(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/basic.yaml");
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  const std::string rel = "../../robots/", abs = std::string(REGRASP_SOURCE_DIR) + "/robots/";
  const auto r = text.find(rel);
  REQUIRE(r != std::string::npos);
  text.replace(r, rel.size(), abs);
  return dir.write("scene.yaml", text);
}
}  // namespace

/// Runs `regrasp COMMAND scene` on basic.yaml edited (`from` -> `to`): exit 2, naming the file and `expected`.
void check_refused(const std::string& command, const std::string& from, const std::string& to,
                   const std::string& expected) {
  regrasp::test::TempDir dir;
  const auto scene = basic_with(dir, from, to);
  const Run r = run(command + " '" + scene.string() + "'");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains(scene.string() + ":") && Contains(expected));
}

TEST_CASE("a scene name of 30,000 characters exits 2 (it overflowed the stack in std::regex)", "[cli][limits]") {
  check_refused("info", "name: basic", "name: " + std::string(30000, 'a'), ": name: found a name of 30000 characters");
}

TEST_CASE("map: an obstacle at 1e18 m exits 2 at load (it overflowed int in the ESDF)", "[cli][limits]") {
  check_refused("map", "obstacles:\n", "obstacles:\n  - {shape: {box: [0.1, 0.1, 0.1]}, pose: [1e18, 0]}\n",
                "obstacles[0].pose[0]: found '1e18'");
}

TEST_CASE("map: grids too large are refused before the grasp NLPs, naming the file and key", "[cli][limits]") {
  regrasp::test::TempDir dir;
  const auto big = basic_with(dir, "bounds: [-1.0, -1.0, 1.0, 1.0]", "bounds: [-9000, -9000, 9000, 9000]");
  // Refused before the grasp NLPs (199 s of them before the check): with a 1 s limit a check after
  // them would exit 1 (the time limit ran out in the grasps), whatever the machine's load.
  const Run r = run("map '" + big.string() + "' --time-limit 1");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains(big.string() + ": bounds: the map grid with voxel 0.05") && Contains("cells, more than"));
  const Run esdf = run("map scenes/test/basic.yaml --esdf-voxel 0.00001");
  CHECK(esdf.code == 2);
  CHECK_THAT(esdf.err, Contains("scenes/test/basic.yaml: bounds: the ESDF grid with voxel"));
}

TEST_CASE("map of a mesh object finishes quickly - --time-limit is honoured", "[cli][limits]") {
  regrasp::test::TempDir dir;
  const auto json = dir.path() / "m.json";
  // How fast (157 s before the grasp NLPs used the mesh footprint, ~1 s now) is bench_map's to
  // measure; no wall-time assertion here. Five million grasp samples never finish: the limit ends them.
  const Run r = run("map scenes/test/mesh_object.yaml --json '" + json.string() + "'");
  INFO(r.out << r.err);
  CHECK((r.code == 0 || r.code == 1));
  const std::string j = slurp(json);
  CHECK_THAT(j, Contains("\"grasps_s\""));
  const Run limited = run("map scenes/test/mesh_object.yaml --grasp-samples 5000000 --time-limit 1");
  CHECK(limited.code == 1);
  CHECK_THAT(limited.err, Contains("scenes/test/mesh_object.yaml: grasps: the time limit ran out after"));
  CHECK(run("map scenes/test/mesh_object.yaml --time-limit -1").code == 2);
}

TEST_CASE("map: the grasp cache beside the scene gives the same map, --no-grasp-cache skips it", "[cli][cache]") {
  // The suite points REGRASP_GRASP_CACHE into the build tree; here it is unset to test the default place.
  regrasp::test::TempDir dir;
  std::string scene = slurp(regrasp::test::source("scenes/tunnel.yaml"));
  const std::string robot = "../robots/";
  scene.replace(scene.find(robot), robot.size(), regrasp::test::source("robots").string() + "/");
  const auto file = dir.write("tunnel.yaml", scene);
  const auto cache = dir.path() / ".regrasp-cache";
  auto map_hash = [&](const std::string& flags) {
    const auto json = dir.path() / "m.json";
    const Run r = run("map '" + file.string() + "' --json '" + json.string() + "' " + flags);
    INFO(r.out << r.err);
    CHECK(r.code == 0);
    const std::string j = slurp(json);
    const size_t at = j.find("\"map_hash\"");
    return at == std::string::npos ? std::string() : j.substr(at, 32);
  };
  const char* suite_cache = std::getenv("REGRASP_GRASP_CACHE");
  const std::string restore = suite_cache ? suite_cache : "";
  ::setenv("REGRASP_GRASP_CACHE", "", 1);  // inherited by the child; empty means unset
  const std::string fresh = map_hash("--no-grasp-cache");
  CHECK_FALSE(std::filesystem::exists(cache));
  CHECK(map_hash("") == fresh);  // computed and stored
  CHECK(std::filesystem::is_directory(cache));
  CHECK(map_hash("") == fresh);  // read back
  CHECK_FALSE(fresh.empty());
  if (suite_cache) ::setenv("REGRASP_GRASP_CACHE", restore.c_str(), 1); else ::unsetenv("REGRASP_GRASP_CACHE");
}

TEST_CASE("numeric options: seeds are integers >= 0, limits and margins finite and in range", "[cli][limits]") {
  // CLI11 read --seed -1 as 2^64 - 1 and let NaN through CLI::Range; --time-limit 1e308 overflowed
  // the clock (a deadline in the past: exit 1 at once); bench took --time-limit 0 or nan as its default.
  const auto refused = [](const std::string& args, const std::string& expected) {
    const Run r = run(args);
    INFO(args << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains(expected));
  };
  refused("plan scenes/test/basic.yaml --seed -1 --no-replay", "--seed: Value -1 is not an integer >= 0");
  refused("map scenes/test/basic.yaml --seed -3", "--seed: Value -3 is not an integer >= 0");
  refused("bench --seed -1 --dry-run", "--seed: Value -1 is not an integer >= 0");
  refused("plan scenes/test/basic.yaml --time-limit inf --no-replay", "--time-limit: must be a positive number");
  refused("plan scenes/test/basic.yaml --margin nan --no-replay", "--margin: Value nan is not a finite number in [0, 1]");
  refused("plan scenes/test/basic.yaml --narrow-margin nan --no-replay", "--narrow-margin: Value nan is not a finite");
  refused("plan scenes/test/basic.yaml --grasps 0 --no-replay", "--grasps: Value 0 not in range 1 to 64");
  refused("plan scenes/test/basic.yaml --max-depth 0 --no-replay", "--max-depth: Value 0 not in range 1 to 64");
  refused("bench --time-limit nan --dry-run", "--time-limit: Value nan is not a finite number in (0, 1e+07]");
  refused("bench --time-limit 0 --dry-run", "--time-limit: Value 0 is not a finite number");
  refused("bench --grace inf --dry-run", "--grace: Value inf is not a finite number");
  const Run huge = run("plan scenes/cage_small.yaml --time-limit 1e308 --no-replay");
  INFO(huge.out << huge.err);
  CHECK(huge.code == 0);  // a limit this long is cut to limits::kMaxTimeLimit, not wrapped round
}

TEST_CASE("info and render read rai .g files and show the movables", "[cli][rai][movables]") {
  Run r = run("info tests/data/rai/lock.g");
  CHECK((r.code == 0 && r.err.empty()));
  for (const char* line : {"disc r 0.150 m", "a disc built in memory from the .g file",
                           "movables       1 besides the object",
                           "'objL'      compound of 3 parts (3 box, 0 cylinder), 0.80 x 0.80 m",
                           "    part       box 0.60 x 0.20 x 0.20 m at (0.400, 0.300)"})
    CHECK_THAT(r.out, Contains(line));
  r = run("info scenes/test/movables.yaml");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("('ell')"));
  CHECK_THAT(r.out, Contains("'knob'"));
  regrasp::test::TempDir dir;
  const auto png = dir.path() / "blocks.png";
  r = run("render tests/data/rai/blocks.g -o '" + png.string() + "' --width 300");
  CHECK(r.code == 0);
  CHECK(slurp(png).substr(1, 3) == "PNG");
}

TEST_CASE("map without a path exits 1 and says which end it cannot hold the object at", "[cli]") {
  // The goal lies deep in a slot the object fits and the agent does not.
  Run r = run("map scenes/test/goal_out_of_reach.yaml");
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Contains("best path: none"));
  CHECK_THAT(r.out, Contains("why no path (at the first level, voxel 0.0500 m): no object position in the goal has a "
                             "feasible grasp"));
  r = run("map scenes/test/basic.yaml");  // a path: no such line
  CHECK(r.code == 0);
  CHECK_THAT(r.out, !Contains("why no path"));
}

TEST_CASE("map and plan --fixed-movables keep the movables fixed and say so", "[cli][movables]") {
  regrasp::test::TempDir dir;
  const auto json = dir.path() / "m.json";
  Run r = run("map tests/data/rai/blocks.g --json '" + json.string() + "'");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("blocks: 2 movables besides the object 'obj' are fixed obstacles in this map"));
  CHECK_THAT(slurp(json), Contains("\"fixed_movables\": [\n    \"obj1\",\n    \"obj2\"\n  ]"));
  const auto plan = dir.path() / "p.json";
  r = run("plan scenes/test/movables.yaml --fixed-movables --time-limit 3600 -o '" + plan.string() + "'");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("movables: 2 besides the object 'ell', kept fixed as obstacles where they start"));
  CHECK_THAT(r.out, Contains("validated: true"));
  const std::string p = slurp(plan);
  CHECK_THAT(p, Contains("\"fixed_movables\": [\n  \"bar\",\n  \"knob\"\n ]"));
  CHECK_THAT(p, Contains("\"object\": \"ell\""));  // each transfer names what it carries
  r = run("replay '" + plan.string() + "'");
  CHECK(r.code == 0);
}

TEST_CASE("plan moves a blocker out of the way, names it, and the replay validates the plan", "[cli][movables][blockers]") {
  regrasp::test::TempDir dir;
  const auto plan = dir.path() / "p.json";
  Run r = run("plan scenes/test/blocked_corridor.yaml --time-limit 3600 -o '" + plan.string() + "'");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("moved out of the way where they block it"));
  CHECK_THAT(r.out, Contains("moved blockers: block"));
  CHECK_THAT(r.out, Contains("fallbacks in the plan: "));  // printed without -v, "none" or the counts
  CHECK_THAT(r.out, Contains("validated: true"));
  const std::string p = slurp(plan);
  CHECK_THAT(p, Contains("\"object\": \"block\""));
  CHECK_THAT(p, Contains("\"object\": \"target\""));
  CHECK_THAT(p, !Contains("fixed_movables"));
  CHECK_THAT(p, !Contains("search_validated"));  // put together from several searches: the judge alone
  r = run("replay '" + plan.string() + "'");
  CHECK(r.code == 0);
  r = run("plan scenes/test/blocked_corridor.yaml --fixed-movables --time-limit 10 --no-replay");
  CHECK(r.code == 1);
  r = run("plan scenes/test/blocked_corridor.yaml --blocker-depth 0 --time-limit 10 --no-replay");
  CHECK(r.code == 1);  // no blocker may move: the same as fixed
  r = run("plan scenes/test/blocked_corridor.yaml --blocker-depth 9");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--blocker-depth"));
}

TEST_CASE("plan --no-grid-reasoning switches the blocker search's grid reasoning off", "[cli][movables][blockers]") {
  // boxes_in_row (three boxes in a corridor): with the grid reasoning they come out nearest first within
  // 40 NLP solves; without it the route's order of first contact spends them all and
  // moves nothing (24 and 40 solves on 774ce0f; README, "Movables families and the blocker search's grid reasoning").
  Run r = run("plan scenes/test/boxes_in_row.yaml --seed 1 --max-nlp-solves 40 --time-limit 3600");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("moved blockers: box1 box2 box3"));
  // The rule stack alone (--no-namo: the NAMO search orders the boxes by itself, grid reasoning or not).
  r = run("plan scenes/test/boxes_in_row.yaml --seed 1 --max-nlp-solves 40 --time-limit 3600 --no-grid-reasoning "
          "--no-namo --no-replay");
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Contains("moved blockers: none"));
}

TEST_CASE("a bad .g file exits 2 with one message naming the file, line and key", "[cli][rai]") {
  regrasp::test::TempDir dir;
  const auto g = dir.write("bad.g", "floor { shape:ssBox, size:[2 2 .1 .01], contact:1, logical:{table} }\n"
                                    "ego (floor) { shape:ssBox, size:[.2 .2 .02 .01], joint:transXYPhi, contact:0,\n"
                                    "  logical:{gripper} }\n");
  const Run r = run("info '" + g.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains(g.string() + ":2: ego.contact: the agent has no colliding shape"));
  CHECK_THAT(r.err, Contains("; give it (or a frame below it) shape:ssBox or shape:ssCylinder, a size and contact:1"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

TEST_CASE("orientation: info shows yaws, an unmet goal yaw exits 1 with the turn named before any map",
          "[cli][yaw]") {
  const Run info = run("info scenes/test/turned_bar_goal_turned.yaml");
  CHECK(info.code == 0);
  CHECK_THAT(info.out, Contains("yaw 0.600 rad"));
  CHECK_THAT(info.out, Contains("yaw 0.000 rad within 0.100 rad"));
  CHECK_THAT(info.out, Contains("out of reach"));
  regrasp::test::TempDir dir;
  const auto plan = dir.path() / "plan.json";
  const Run r = run("plan scenes/test/turned_bar_goal_turned.yaml --time-limit 30 -o '" + plan.string() + "'");
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Contains("status: infeasible - the goal asks for yaw 0.0000 rad"));
  CHECK_THAT(r.out, Contains("a turn of -0.6000 rad"));
  CHECK_THAT(r.out, Contains("map 0.000"));  // no map was built
  CHECK_THAT(slurp(plan), Contains("\"status\": \"infeasible\""));
  const Run agent = run("info scenes/test/yaw_agent.yaml");
  CHECK(agent.code == 0);
  CHECK_THAT(agent.out, Contains("yaw joint    'yaw' revolute"));
  CHECK_THAT(agent.out, Contains("plans as the 2-DoF disc (yaw held at its start)"));
  CHECK_THAT(agent.out, Contains("RMP from the start, RND and RNDh"));
  CHECK_THAT(agent.out, Contains("Algorithm 3 over the SE(2) map"));
  CHECK_THAT(agent.out, !Contains("not built yet"));
  const Run yaw_goal = run("info scenes/test/turned_bar_goal_turned_yaw.yaml");  // the yaw disc turns to it
  CHECK(yaw_goal.code == 0);
  CHECK_THAT(yaw_goal.out, Contains("turn needed"));
  CHECK_THAT(yaw_goal.out, !Contains("out of reach the goal"));
  // The summary counts the turning fallback apart: bar_corner_side is solved by one turning attempt.
  const Run turned = run("plan scenes/test/bar_corner_side.yaml --seed 1 --time-limit 3600 --no-replay");
  CHECK(turned.code == 0);
  CHECK_THAT(turned.out, Contains("turning attempts: 1 (1 reached the goal, 0 failed)"));
}

TEST_CASE("orientation: a turned bar plans and validates, and the yaw agent writes [t, x, y, yaw]", "[cli][yaw]") {
  regrasp::test::TempDir dir;
  const auto plan = dir.path() / "plan.json";
  const Run bar = run("plan scenes/test/turned_bar.yaml --time-limit 60 -q -o '" + plan.string() + "'");
  CHECK(bar.code == 0);
  // The judge: `validated` from a fresh replay after the search, the search's own verdict beside it.
  CHECK_THAT(slurp(plan), Contains("\"validated\": true") && Contains("\"search_validated\": true"));
  const auto verdict = dir.path() / "verdict.json";
  const Run replay = run("replay '" + plan.string() + "' --json '" + verdict.string() + "'");
  CHECK(replay.code == 0);
  CHECK_THAT(slurp(verdict), Contains("\"final_yaw_error_rad\""));
  CHECK_THAT(slurp(verdict), Contains("\"validated\": true"));
  const auto yaw_plan = dir.path() / "yaw.json";
  const Run yaw = run("plan scenes/test/yaw_agent.yaml --time-limit 60 -q -o '" + yaw_plan.string() + "'");
  CHECK(yaw.code == 0);
  const std::string text = slurp(yaw_plan);
  const auto at = text.find("\"path\"");
  REQUIRE(at != std::string::npos);
  // The first waypoint: [t, x, y, yaw] with the yaw held at 0.
  const std::string first = text.substr(at, text.find(']', text.find('[', text.find('[', at) + 1)) - at + 1);
  INFO(first);
  CHECK(std::count(first.begin(), first.end(), ',') == 3);
  CHECK(run("replay '" + yaw_plan.string() + "'").code == 0);
  // A plan with yaw waypoints replayed on the scene with the 2-DoF agent: exit 2, the reason named.
  std::string flat = slurp(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/yaw_agent.yaml");
  const std::string robot = "../../robots/disc_agent_yaw.urdf";
  flat.replace(flat.find(robot), robot.size(), std::string(REGRASP_SOURCE_DIR) + "/robots/disc_agent.urdf");
  const auto flat_scene = dir.write("yaw_agent.yaml", flat);
  const Run wrong = run("replay '" + yaw_plan.string() + "' --scene '" + flat_scene.string() + "'");
  CHECK(wrong.code == 2);
  CHECK_THAT(wrong.err, Contains("has no yaw joint"));
}

TEST_CASE("orientation: the disc with a yaw joint plans the 2-DoF disc's waypoints, its yaw 0", "[cli][yaw]") {
  // yaw_agent.yaml is basic.yaml with robots/disc_agent_yaw.urdf: same seed, same [t, x, y].
  regrasp::test::TempDir dir;
  const auto flat = dir.path() / "flat.json", yaw = dir.path() / "yaw.json";
  // Without the wall budgets that a loaded machine hits at different points of the two runs (premap's
  // 0.5 s root solve_lgp, the shortcut's time share, the 60 s limit): the plans differed by ~1e-4 m
  // at load average 10-15 on 2 cores, and were equal on a rerun.
  const std::string budget = " --no-premap --no-shortcut --time-limit 3600";
  REQUIRE(run("plan scenes/test/basic.yaml -q --no-replay" + budget + " -o '" + flat.string() + "'").code == 0);
  REQUIRE(run("plan scenes/test/yaw_agent.yaml -q --no-replay" + budget + " -o '" + yaw.string() + "'").code == 0);
  const regrasp::PlanFile a = regrasp::read_plan_file(flat), b = regrasp::read_plan_file(yaw);
  CHECK_FALSE(a.plan.with_yaw);
  CHECK(b.plan.with_yaw);
  REQUIRE(a.plan.phases.size() == b.plan.phases.size());
  for (std::size_t i = 0; i < a.plan.phases.size(); ++i) {
    const auto &p = a.plan.phases[i].path, &q = b.plan.phases[i].path;
    REQUIRE(p.size() == q.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      CHECK(p[k].t == q[k].t);
      CHECK(p[k].x == q[k].x);
      CHECK(p[k].y == q[k].y);
      CHECK(q[k].yaw == 0.0);
    }
  }
}

TEST_CASE("an object that starts in the goal: plan exits 0 with an empty plan that replay validates",
          "[cli][plan]") {
  // It exited 2 with "plan: phases: empty" naming no file; with --no-replay it wrote a plan replay refused.
  regrasp::test::TempDir dir;
  const auto basic = basic_with(dir, "goal: {center: [0.5, 0.6], size: [0.2, 0.2]}",
                                "goal: {center: [0.0, -0.5], size: [0.3, 0.3]}");
  // The movables scene (the blocker planner's path): the target 'ell' starts at (0.2, -0.5).
  std::string text = slurp(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/movables.yaml");
  const std::string goal = "goal: {center: [0.5, 0.6], size: [0.3, 0.3]}", robot = "../../robots/";
  REQUIRE(text.find(goal) != std::string::npos);
  text.replace(text.find(goal), goal.size(), "goal: {center: [0.2, -0.5], size: [0.4, 0.4]}");
  text.replace(text.find(robot), robot.size(), std::string(REGRASP_SOURCE_DIR) + "/robots/");
  const auto movables = dir.write("movables.yaml", text);
  for (const auto& scene : {basic, movables}) {
    for (const std::string flags : {"", " --no-replay"}) {
      DYNAMIC_SECTION(scene.filename().string() << " plan" << flags) {
        const auto plan = dir.path() / "p.json";
        Run r = run("plan '" + scene.string() + "'" + flags + " -o '" + plan.string() + "'");
        INFO(r.out << r.err);
        CHECK(r.code == 0);
        CHECK_THAT(r.out, Contains("solved: true"));
        if (flags.empty()) CHECK_THAT(r.out, Contains("validated: true"));
        CHECK_THAT(slurp(plan), Contains("\"phases\": []") && Contains("\"regrasps\": 0"));
        r = run("replay '" + plan.string() + "'");
        INFO(r.out << r.err);
        CHECK(r.code == 0);
        CHECK_THAT(r.out, Contains("validated: true"));
      }
    }
  }
}

TEST_CASE("SE(2) map: the yaw disc turns the bar round the corner, the 2-DoF disc has no way", "[cli][yaw][se2]") {
  regrasp::test::TempDir dir;
  const auto json = dir.path() / "m.json";
  const auto picture = dir.path() / "path.png";
  const Run yaw = run("map scenes/test/bar_corner.yaml --json '" + json.string() + "' --path-picture '" +
                      picture.string() + "'");
  INFO(yaw.out << yaw.err);
  CHECK(yaw.code == 0);
  CHECK_THAT(yaw.out, Contains("SE(2) map, 32 yaw bins of 11.2 deg"));
  CHECK_THAT(yaw.out, Contains("turn(s) (+90.0 deg in all)"));
  const std::string j = slurp(json);
  for (const char* key : {"\"yaw_bins\": 32", "\"turn_links\"", "\"path_turns\"", "\"path_regrasps\"", "\"steps\"",
                          "\"map_hash\"", "\"min_regrasps\": 1", "\"kind\": \"turn\""})
    CHECK_THAT(j, Contains(key));
  CHECK(std::filesystem::file_size(picture) > 1000);
  const Run flat_map = run("map scenes/test/bar_corner_2dof.yaml");
  CHECK(flat_map.code == 1);
  const Run flat_picture = run("map scenes/test/bar_corner_2dof.yaml --path-picture '" + picture.string() + "'");
  CHECK(flat_picture.code == 2);
  CHECK_THAT(flat_picture.err, Contains("this agent has no yaw joint; drop the option or use --graph-picture"));
  CHECK_THAT(flat_map.out, Contains("min_regrasps -1") && Contains("why no path"));
  const Run flat = run("plan scenes/test/bar_corner_2dof.yaml --no-replay --time-limit 60 -o '" +
                       (dir.path() / "p.json").string() + "'");
  CHECK(flat.code == 1);
  CHECK_THAT(flat.out, Contains("status: infeasible - the regrasp map has no start-to-goal path"));
  const Run bad = run("map scenes/test/bar_corner.yaml --yaw-bins 0");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.err, Contains("yaw bins = 0 must be in [1, 1024]; pass --yaw-bins 16"));
}

TEST_CASE("a box or several-shape agent: info, render and map take it, plan exits 2 naming what is missing",
          "[cli][yaw][body]") {
  const Run pusher = run("info scenes/test/pusher_doorway.yaml");
  CHECK(pusher.code == 0);
  CHECK_THAT(pusher.out, Contains("agent          box 0.15 x 0.50 x 0.20 m (circumradius 0.261 m)"));
  CHECK_THAT(pusher.out, Contains("not planned for yet"));
  const Run hand = run("info scenes/test/hand_corner.yaml");
  CHECK(hand.code == 0);
  CHECK_THAT(hand.out, Contains("compound of 3 parts (3 box, 0 cylinder)"));
  CHECK_THAT(hand.out, Contains("part       box 0.16 x 0.04 x 0.20 m at (0.080, 0.090)"));
  regrasp::test::TempDir dir;
  const Run render = run("render scenes/test/hand_corner.yaml -o '" + (dir.path() / "hand.png").string() + "'");
  CHECK(render.code == 0);
  CHECK(std::filesystem::file_size(dir.path() / "hand.png") > 1000);
  const Run plan = run("plan scenes/test/pusher_doorway.yaml --time-limit 5 --no-replay");
  CHECK(plan.code == 2);
  CHECK_THAT(plan.err, Contains("robot: the agent's collision geometry is") &&
                           Contains("is not supported for it yet") && Contains("trajectory NLPs") &&
                           Contains("plan with a disc agent"));
  // The SE(2) map of each, on the body's grasp poses; its path picture draws the body turning.
  for (const std::string name : {"pusher_doorway", "hand_corner"}) {
    const auto json = dir.path() / (name + ".json");
    const auto picture = dir.path() / (name + ".png");
    const Run r = run("map scenes/test/" + name + ".yaml --grasps 16 --json '" + json.string() + "' --path-picture '" +
                      picture.string() + "'");
    INFO(name << "\n" << r.out << r.err);
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Contains("SE(2) map"));
    const auto j = nlohmann::json::parse(std::ifstream(json));
    CHECK(j["grasp_yaws"].size() == 16);
    CHECK(j["min_regrasps"].get<int>() >= 0);
    CHECK(std::filesystem::file_size(picture) > 1000);
  }
}
