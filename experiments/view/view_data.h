#pragma once
/// \file The data of the viewer page (`regrasp view`, `regrasp plan --view`): the scene, the regrasp
/// map, a plan, its physics replay, the search's refinement attempts and a bench folder, each as JSON
/// that the page's script (experiments/view/assets/view.js) draws. Lengths in metres, times in seconds.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plan.h"
#include "core/scene.h"
#include "map/regrasp_plans.h"
#include "planners/planner.h"
#include "sim/frames.h"
#include "sim/replay.h"

namespace regrasp::view {

/// The scene as drawn: name, bounds, goal, agent radius and start, the static obstacles' footprints
/// (obstacles that stand for a resting movable are left out), and every movable (the target first)
/// with its footprint in its own frame and its start.
[[nodiscard]] nlohmann::json scene_data(const Scene& scene);

/// The map level kept: grid (origin, voxel, nx, ny), anchors, min_regrasps, the best path as (area,
/// grasp) rows, and as packed arrays ({type, length, deflated_base64}: little-endian values, zlib,
/// base64) the area id per cell (int32), phi per cell and grasp as a byte 0..255 (uint8, cell * K + k),
/// each area's signature (uint32 pairs, low word first) and goal flag (uint8).
[[nodiscard]] nlohmann::json map_data(const RegraspPlans& plans);

/// PLAN.json's fields (to_json(PlanFile)) but `attempts`, as the page reads them.
[[nodiscard]] nlohmann::json plan_data(const PlanFile& file);

/// The replay: every recorded frame as [plan_time, sim_time, phase, agent x, y, planned x, y, then x, y
/// of each movable in scene_data's order; where a body turned (by more than 1e-3 rad), then the yaw of
/// each (rad, relative to its shape at the start)], the tracking error per frame, and the verdict
/// (sim::to_json).
[[nodiscard]] nlohmann::json replay_data(const std::vector<sim::FrameState>& frames, const sim::Verdict& verdict);

/// A bench folder (`regrasp bench --out DIR`): the rows of DIR/results.csv (numbers as numbers,
/// true/false as booleans) and the text of every DIR/*.md. Throws InputError naming the file when
/// results.csv is missing or a row has another number of fields than the header.
[[nodiscard]] nlohmann::json bench_data(const std::filesystem::path& dir);

/// Replays `plan` in `scene` recording up to `max_frames` frames (the interval grows for long plans,
/// at least every 0.04 s of simulated time): replay_data of the result.
[[nodiscard]] nlohmann::json recorded_replay(const Scene& scene, const Plan& plan, int max_frames = 4000);

}  // namespace regrasp::view
