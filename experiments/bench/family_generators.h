#pragma once
/// \file Internal to the generality families (scene_families.h): the generator of each family, one
/// file per family (family_grids.cpp: maze, staircase, serpentine; family_slot.cpp: slot), and the
/// helpers they share (scene_families.cpp). Not for use outside experiments/bench.
#include <string>

#include "bench/rng.h"
#include "bench/scene_families.h"

namespace regrasp::bench::detail {

/// `v` printed with the printf format `f` (one double).
[[nodiscard]] std::string fmt(const char* f, double v);
/// `v` with 3 decimals.
[[nodiscard]] std::string f3(double v);
/// The agent radius (m): the option's, else 0.10, 0.11, ..., 0.25 drawn from `rng`.
[[nodiscard]] double draw_radius(const FamilyOptions& o, Rng& rng);

/// Fills `p` (agent, object, walls, starts, goal, layout, params) with a maze, staircase or
/// serpentine problem (o.family) drawn from `rng`.
void make_grid_family(const FamilyOptions& o, Rng& rng, FamilyProblem& p);
/// Fills `p` with a slot problem drawn from `rng`; InputError if the set options admit no stick.
void make_slot(const FamilyOptions& o, Rng& rng, FamilyProblem& p);

}  // namespace regrasp::bench::detail
