/// \file Grasp feasibility scores with an ESDF pre-filter (see feasibility.h).
#include "map/feasibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "map/random.h"

namespace regrasp {
namespace {

/// Extra safety (m) on both ESDF decisions so that ties at a boundary always go to Bullet.
constexpr double kTieMargin = 1e-6;
/// object_path_free() does not split segments shorter than this (m).
constexpr double kMinStep = 1e-3;

}  // namespace

Rect footprint_bounds(const Footprint& f) {
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const auto& poly : f.polygons)
    for (const auto& v : poly) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  for (const auto& [c, rad] : f.discs) {
    lo = lo.cwiseMin(c - Vec2(rad, rad));
    hi = hi.cwiseMax(c + Vec2(rad, rad));
  }
  return {lo, hi};
}

std::vector<Vec2> perturbation_offsets(int samples, double epsilon, std::uint64_t seed) {
  if (samples < 1 || samples > 255)
    throw InputError("feasibility: samples = " + std::to_string(samples) +
                     " must be in [1, 255]; pass --samples 1..255");
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon))
    throw InputError("feasibility: epsilon = " + std::to_string(epsilon) +
                     " must be a finite length >= 0 m; pass --epsilon 0.02");
  SplitMix64 rng(seed ^ 0x7065727475726bull);
  const double rotation = rng.uniform(0.0, 2.0 * M_PI);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<Vec2> offsets;
  offsets.reserve(samples);
  for (int b = 0; b < samples; ++b) {
    const double rho = epsilon * std::sqrt((b + 0.5) / samples);
    const double a = rotation + b * golden;
    offsets.emplace_back(rho * std::cos(a), rho * std::sin(a));
  }
  return offsets;
}

FeasibilityChecker::FeasibilityChecker(const CollisionWorld& world, const std::vector<Vec2>& anchors,
                                       const FeasibilityOptions& options, const Esdf* esdf)
    : world_((options.clearance_m >= 0.0 && options.clearance_m < 1.0)
                 ? world
                 : throw InputError("feasibility: clearance = " + std::to_string(options.clearance_m) +
                                    " m must be in [0, 1); pass 0.004")),
      anchors_(anchors),
      esdf_(esdf),
      offsets_(perturbation_offsets(options.samples, options.epsilon, options.seed)),
      epsilon_(options.epsilon),
      radius_(world.agent_radius() + options.clearance_m - options.agent_relax_m),
      clearance_(options.clearance_m),
      agent_clearance_(options.clearance_m - options.agent_relax_m),
      esdf_error_(esdf ? esdf->error_bound() : 0.0),
      agent_bounds_(world.scene().agent_center_bounds()),
      object_bounds_(world.scene().object_center_bounds()) {
  if (!(options.agent_relax_m >= 0.0 && options.agent_relax_m < 1.0))
    throw InputError("feasibility: agent relaxation = " + std::to_string(options.agent_relax_m) +
                     " m must be in [0, 1); pass 0");
  for (const auto& o : offsets_) epsilon_ = std::max(epsilon_, o.norm());
  if (!esdf_) return;
  // Cover the footprint's bounding box by a grid of near-square cells; keep the cells that can touch
  // the footprint (their circumscribed discs cover it), and inscribed discs at cells inside it.
  const Shape& shape = world.scene().object.shape;
  const Footprint f = footprint(shape, Pose2{});
  const Rect box = footprint_bounds(f);
  const Vec2 lo = box.lo, hi = box.hi;
  const Vec2 size = hi - lo;
  const double side = std::max({std::min(size.x(), size.y()), std::max(size.x(), size.y()) / 24.0, 1e-6});
  const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / side - 1e-9)));
  const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / side - 1e-9)));
  const Vec2 cell(size.x() / nx, size.y() / ny);
  const double half_diagonal = 0.5 * cell.norm();
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = lo + Vec2((i + 0.5) * cell.x(), (j + 0.5) * cell.y());
      const double sd = signed_distance(f, c);
      if (sd <= half_diagonal) cover_.emplace_back(c, half_diagonal);
      if (sd < 0.0) inner_.emplace_back(c, -sd);
    }
  }
  if (inradius(shape) > 0.0) inner_.emplace_back(Vec2::Zero(), inradius(shape));
}

bool FeasibilityChecker::object_free(const Vec2& p_WO, CheckStats* stats) const {
  if (!object_bounds_.contains(p_WO)) return false;
  if (esdf_) {
    const double e = esdf_error_ + kTieMargin;
    for (const auto& [c, rho] : inner_) {
      if (esdf_->distance(p_WO + c) + e < rho + clearance_) {
        if (stats) ++stats->esdf_decided;
        return false;
      }
    }
    bool certainly_free = true;
    for (const auto& [c, rho] : cover_) {
      if (esdf_->distance(p_WO + c) - e < rho + clearance_) { certainly_free = false; break; }
    }
    if (certainly_free) {
      if (stats) ++stats->esdf_decided;
      return true;
    }
  }
  if (stats) ++stats->bullet_calls;
  return world_.object_free(p_WO, clearance_);
}

double FeasibilityChecker::object_clearance_bound(const Vec2& p_WO) const {
  if (!esdf_) return -std::numeric_limits<double>::infinity();
  double lb = std::numeric_limits<double>::infinity();
  for (const auto& [c, rho] : cover_) lb = std::min(lb, esdf_->distance(p_WO + c) - esdf_error_ - kTieMargin - rho);
  return lb;
}

double FeasibilityChecker::object_clearance(const Vec2& p_WO, double cutoff, CheckStats* stats) const {
  if (stats) ++stats->bullet_calls;
  return std::min(cutoff, world_.object_nearest(p_WO, cutoff).distance);
}

bool FeasibilityChecker::segment_free(const Vec2& a, const Vec2& b, double clear_a, double clear_b,
                                      CheckStats* stats) const {
  const double length = (b - a).norm();
  if (clear_a + clear_b >= length) return true;
  if (length <= kMinStep) return true;  // both ends are free; not split further
  const Vec2 m = 0.5 * (a + b);
  if (!object_free(m, stats)) return false;
  const double clear_m = object_clearance(m, length, stats);
  return segment_free(a, m, clear_a, clear_m, stats) && segment_free(m, b, clear_m, clear_b, stats);
}

bool FeasibilityChecker::object_path_free(const Vec2& a, const Vec2& b, CheckStats* stats) const {
  const double length = (b - a).norm();
  if (esdf_ && object_clearance_bound(a) + object_clearance_bound(b) >= length) {
    if (stats) ++stats->esdf_decided;
    return true;
  }
  return segment_free(a, b, object_clearance(a, length, stats), object_clearance(b, length, stats), stats);
}

int FeasibilityChecker::esdf_agent(const Vec2& p, double slack) const {
  const double d = esdf_->distance(p);
  const double e = esdf_error_ + kTieMargin;
  if (d - e >= radius_ + slack) return 1;   // radius_ includes the clearance
  if (d + e < radius_ - slack) return -1;
  return 0;
}

FeasibilityChecker::FeasibilityChecker(const CollisionWorld& world, const std::vector<Vec2>& anchors,
                                       const std::vector<double>& yaws, const FeasibilityOptions& options,
                                       const Esdf* esdf)
    : FeasibilityChecker(world, anchors, options, esdf) {
  if (yaws.size() != anchors.size())
    throw std::invalid_argument("FeasibilityChecker: " + std::to_string(yaws.size()) + " yaws for " +
                                std::to_string(anchors.size()) + " anchors");
  if (world.agent_round()) return;
  yaws_ = &yaws;
  inner_radius_ = inradius(*world.scene().agent.body);
}

int FeasibilityChecker::body_free_samples(const Vec2& centre, int k, CheckStats* stats) const {
  const int B = samples();
  if (esdf_) {
    const double d = esdf_->distance(centre), e = esdf_error_ + kTieMargin;
    // The circumscribed disc free for every sample: each body is (it lies inside its disc).
    if (d - e >= radius_ + epsilon_ && agent_bounds_.shrunk(epsilon_ + kTieMargin).contains(centre)) {
      if (stats) ++stats->esdf_decided;
      return B;
    }
    // An obstacle inside the inscribed disc of every sample (shrunk by the clearance): each collides.
    if (d + e < inner_radius_ + agent_clearance_ - epsilon_) {
      if (stats) ++stats->esdf_decided;
      return 0;
    }
  }
  int free = 0;
  for (const auto& o : offsets_) {
    const Vec2 p = centre + o;
    if (!agent_bounds_.contains(p)) continue;
    if (stats) ++stats->bullet_calls;
    free += world_.agent_free(Pose2{p.x(), p.y(), (*yaws_)[static_cast<std::size_t>(k)]}, agent_clearance_) ? 1 : 0;
  }
  return free;
}

int FeasibilityChecker::free_samples(const Vec2& p_WO, int k, CheckStats* stats) const {
  const Vec2 centre = p_WO + anchors_[k];
  if (yaws_) return body_free_samples(centre, k, stats);
  const int B = samples();
  if (esdf_) {
    // One look-up decides all B samples when the disc of radius r + epsilon is certainly free (and
    // inside the bounds) or the disc of radius r - epsilon certainly collides.
    const int verdict = esdf_agent(centre, epsilon_);
    if (verdict < 0) {
      if (stats) ++stats->esdf_decided;
      return 0;
    }
    if (verdict > 0 && agent_bounds_.shrunk(epsilon_ + kTieMargin).contains(centre)) {
      if (stats) ++stats->esdf_decided;
      return B;
    }
  }
  // The samples inside the bounds go to the collision world together (one broad phase, exact outline
  // distances: cheaper than an ESDF look-up per sample, measured on a 24 x 24 m maze).
  thread_local std::vector<Vec2> ask;
  thread_local std::vector<std::uint8_t> answer;
  ask.clear();
  for (const auto& o : offsets_)
    if (agent_bounds_.contains(centre + o)) ask.push_back(centre + o);
  if (stats) stats->bullet_calls += static_cast<long long>(ask.size());
  answer.resize(ask.size());
  world_.agent_free(ask, agent_clearance_, answer);
  int free = 0;
  for (std::uint8_t a : answer) free += a;
  return free;
}

void FeasibilityChecker::scores(const Vec2& p_WO, std::uint8_t* counts, CheckStats* stats) const {
  for (int k = 0; k < grasps(); ++k) counts[k] = static_cast<std::uint8_t>(free_samples(p_WO, k, stats));
}

}  // namespace regrasp
