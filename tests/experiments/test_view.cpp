// The viewer's data and page (experiments/view): what the page's script reads, checked from C++.
// The page itself is tested in headless Chromium by view_browser.py.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/error.h"
#include "core/scene.h"
#include "core/plan.h"
#include "planners/plan_record.h"
#include "planners/planner.h"
#include "view/view_data.h"
#include "view/view_page.h"
#include "view/views.h"

using namespace regrasp;
namespace fs = std::filesystem;

namespace {

Scene named_scene(const std::string& path) { return load_scene(fs::path(REGRASP_SOURCE_DIR) / "scenes" / path); }

/// The JSON the page carries: the text between the data element's tags.
nlohmann::json data_of(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"regrasp-data\">";
  const size_t a = page.find(open);
  REQUIRE(a != std::string::npos);
  const size_t b = page.find("</script>", a);
  REQUIRE(b != std::string::npos);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("regrasp-test-view-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

TEST_CASE("the page carries its data intact, with no tag a string could close", "[view]") {
  const nlohmann::json data = {{"kind", "scene"}, {"title", "a <b> & \"c\""},
                               {"text", "</script><script>alert(1)</script> <!-- @REGRASP_DATA@ /*@REGRASP_JS@*/"}};
  const std::string page = view::page_html(data);
  CHECK(count_of(page, "</script>") == 2);  // the data element's and the script's own
  CHECK(count_of(page, "<!--") == 0);
  CHECK(data_of(page) == data);
  CHECK(page.find("<title>a &lt;b&gt; &amp; &quot;c&quot;</title>") != std::string::npos);
  CHECK(page.find("regraspView") != std::string::npos);  // the script is inlined
  CHECK(page.find("src=") == std::string::npos);  // nothing loaded from elsewhere
}

TEST_CASE("scene data: static obstacles, the target first, footprints", "[view]") {
  const Scene scene = named_scene("test/blocked_corridor.yaml");
  const nlohmann::json j = view::scene_data(scene);
  CHECK(j["obstacles"].size() == scene.obstacles.size());
  REQUIRE(j["movables"].size() == 2);
  CHECK(j["movables"][0]["name"] == scene.object.name);
  CHECK(j["movables"][0]["target"] == true);
  CHECK(j["movables"][1]["name"] == "block");
  CHECK(j["movables"][1]["shape"]["polygons"][0].size() == 4);
  CHECK(j["agent_radius"].get<double>() == Approx(scene.agent.radius));
  // A scene whose movables became obstacles draws them as movables only.
  const nlohmann::json fixed = view::scene_data(movables_as_obstacles(scene));
  CHECK(fixed["obstacles"].size() == scene.obstacles.size());
}

TEST_CASE("bench data: rows typed, tables read, errors name the file", "[view]") {
  TempDir dir;
  {
    std::ofstream csv(dir.path / "results.csv");
    csv << "suite,scene,method,seed,solved,time_s,regrasps,status\n"
        << "s,maze1,rmp,1,true,1.5,2,solved\n"
        << "s,\"a,b\",rnd,2,false,60,0,timeout\n";
    std::ofstream(dir.path / "table1.md") << "| a | b |\n|---|---|\n| 1 | 2 |\n";
  }
  const nlohmann::json j = view::bench_data(dir.path);
  REQUIRE(j["rows"].size() == 2);
  CHECK(j["rows"][0]["time_s"] == 1.5);
  CHECK(j["rows"][0]["solved"] == true);
  CHECK(j["rows"][1]["scene"] == "a,b");
  CHECK(j["rows"][1]["status"] == "timeout");
  REQUIRE(j["tables"].size() == 1);
  CHECK(j["tables"][0]["file"] == "table1.md");
  { std::ofstream(dir.path / "results.csv", std::ios::app) << "s,x,rmp,3\n"; }
  CHECK_THROWS_WITH(view::bench_data(dir.path), Catch::Contains("results.csv: line 4: 4 fields, the header has 8"));
  fs::remove(dir.path / "results.csv");
  CHECK_THROWS_WITH(view::bench_data(dir.path), Catch::Contains("results.csv: not found"));
}

TEST_CASE("the recorded replay: frames in plan time order, tracking error as the verdict's", "[view]") {
  const Scene scene = named_scene("tunnel.yaml");
  const Vec2 s = scene.agent_start;
  Plan plan;
  plan.phases.push_back(Phase(PhaseKind::kTransit, std::nullopt,
                              {{0.0, s.x(), s.y()}, {1.0, s.x() + 0.1, s.y()}, {2.0, s.x() + 0.2, s.y()}}));
  const nlohmann::json j = view::recorded_replay(scene, plan, 100);
  const auto& frames = j["frames"];
  REQUIRE(frames.size() >= 40);  // 2 s of plan plus settling, every 0.04 s at least
  CHECK(frames.size() <= 100);
  double last_t = -1.0, worst = 0.0;
  for (size_t i = 0; i < frames.size(); ++i) {
    CHECK(frames[i][0].get<double>() >= last_t);
    last_t = frames[i][0].get<double>();
    worst = std::max(worst, j["tracking_error_m"][i].get<double>());
    CHECK(frames[i].size() == 9);  // no movables besides the target
  }
  CHECK(frames[0][3].get<double>() == Approx(s.x()).margin(1e-3));
  CHECK(worst <= j["verdict"]["max_tracking_error_m"].get<double>() + 1e-5);
  CHECK(worst > 0.0);
}

TEST_CASE("the replay's frames carry the bodies' yaws only where one turned", "[view][yaw]") {
  sim::FrameState f;
  f.p_WA = {1.0, 2.0};
  f.object = {0.5, 0.6, 0.0};
  f.movables = {{3.0, 4.0, 0.0}};
  sim::Verdict verdict;
  const nlohmann::json still = view::replay_data({f, f}, verdict);
  CHECK(still["frames"][0].size() == 11);  // the target and one movable, positions only
  sim::FrameState turned = f;
  turned.object.yaw = 0.8;
  const nlohmann::json j = view::replay_data({f, turned}, verdict);
  REQUIRE(j["frames"][1].size() == 13);  // then the target's yaw and the movable's
  CHECK(j["frames"][0][11].get<double>() == 0.0);
  CHECK(j["frames"][1][11].get<double>() == Approx(0.8));
  CHECK(j["frames"][1][12].get<double>() == 0.0);
  CHECK_THAT(j["columns"].get<std::string>(), Catch::Contains("object yaw, movables yaw"));
}

TEST_CASE("the search's attempts: one per refinement call, causes as the failure counts", "[view]") {
  const Scene scene = named_scene("cage.yaml");
  const CollisionWorld world(scene);
  PlannerOptions options;
  options.seed = 1;
  const Esdf esdf(scene, options.esdf_voxel_m);
  Termination termination = Termination::after(120.0);
  termination.max_nlp_solves = 40;
  const PlanResult r = make_planner("rmp", options)->solve({&scene, &world, &esdf}, termination);
  REQUIRE_FALSE(r.stats.attempts.empty());
  std::map<FailureCause, int> causes;
  int nlp = 0;
  for (const RefinementAttempt& a : r.stats.attempts) {
    if (a.cause != FailureCause::kNone) ++causes[a.cause];
    if (a.call == "use_grasp") {
      CHECK(a.grasp >= 0);
      CHECK(a.area >= 0);
    }
    nlp += a.nlp_solves;
  }
  for (int c = 1; c < kFailureCauses; ++c)
    CHECK(causes[static_cast<FailureCause>(c)] == r.stats.failures[static_cast<size_t>(c)]);
  CHECK(nlp <= r.stats.nlp_solves);  // the map's grasp NLPs are not refinement calls
  // PLAN.json keeps them (plan_record), so `regrasp view PLAN.json` lists what `plan --view` lists.
  const PlanFile file = plan_record(r, "cage.yaml", scene, "rmp", 1);
  REQUIRE(file.attempts.size() == r.stats.attempts.size());
  for (size_t i = 0; i < file.attempts.size(); ++i) {
    CHECK(file.attempts[i].cause == to_string(r.stats.attempts[i].cause));
    CHECK(file.attempts[i].grasp == r.stats.attempts[i].grasp);
  }
  CHECK(parse_plan_text(to_json(file).dump(), "plan.json").attempts == file.attempts);
  const nlohmann::json page = view::plan_view(scene, file, [] { view::ViewOptions o; o.map = o.replay = false; return o; }());
  REQUIRE(page["attempts"].size() == r.stats.attempts.size());
  CHECK(page["attempts"][0].contains("cause"));
  CHECK_FALSE(page["plan"].contains("attempts"));  // held once
}
