// The replay loop: drive the agent along the plan, grasp and release at phase boundaries, and measure
// every check after every step. Execution semantics are documented in replay.h.
#include "replay.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <optional>
#include <system_error>

#include "core/error.h"
#include "core/limits.h"
#include "frames.h"
#include "urdf_agent.h"

namespace regrasp::sim {
namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

void check_plan(const Plan& plan) {
  if (plan.phases.empty()) return;  // nothing to do: the world settles, then the final checks
  double last_t = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < plan.phases.size(); ++k) {
    const Phase& ph = plan.phases[k];
    const std::string where = "plan: phases[" + std::to_string(k) + "]";
    if (ph.path.empty()) throw InputError(where + ".path: empty; every phase needs at least one waypoint");
    if (ph.kind == PhaseKind::kTransfer && !ph.grasp)
      throw InputError(where + ".grasp: missing; a transfer phase needs its grasp [ux, uy]");
    for (std::size_t i = 0; i < ph.path.size(); ++i) {
      const Waypoint& w = ph.path[i];
      const std::string wp = where + ".path[" + std::to_string(i) + "]";
      if (!std::isfinite(w.t) || !std::isfinite(w.x) || !std::isfinite(w.y))
        throw InputError(wp + ": not finite; waypoints are [t, x, y] numbers");
      const bool first_of_phase = k > 0 && i == 0;  // may repeat the previous phase's last time
      if (w.t < last_t || (w.t == last_t && !first_of_phase))
        throw InputError(wp + ".t: " + std::to_string(w.t) + " s is not after the previous waypoint (" +
                         std::to_string(last_t) + " s); times must increase along the plan");
      last_t = w.t;
    }
  }
  const double duration = last_t - plan.phases.front().path.front().t;
  if (!(duration <= limits::kMaxPlanDuration))
    throw InputError("plan: phases: the plan lasts " + std::to_string(duration) + " s, more than the " +
                     std::to_string(limits::kMaxPlanDuration) + " s the replay accepts; split or shorten the plan");
}

void check_options(const ReplayOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError(std::string("replay options: ") + name + " must be a positive number");
  };
  positive(o.time_step_s, "time_step_s");
  if (!(o.time_step_s >= 1e-5 && o.time_step_s <= 0.1))
    throw InputError("replay options: time_step_s must be in [1e-5, 0.1] s (the default is 1/240)");
  positive(o.penetration_tolerance_m, "penetration_tolerance_m");
  positive(o.drift_tolerance_m, "drift_tolerance_m");
  positive(o.tracking_tolerance_m, "tracking_tolerance_m");
  positive(o.yaw_tracking_tolerance_rad, "yaw_tracking_tolerance_rad");
  positive(o.touch_tolerance_m, "touch_tolerance_m");
  positive(o.grasp_offset_tolerance_m, "grasp_offset_tolerance_m");
  positive(o.rest_speed_mps, "rest_speed_mps");
  positive(o.settle_error_m, "settle_error_m");
  if (!o.frames_dir.empty() || o.on_frame) positive(o.frame_interval_s, "frame_interval_s");
  if (!o.strobe_file.empty()) positive(o.strobe_interval_s, "strobe_interval_s");
  if (!o.frames_dir.empty() || !o.strobe_file.empty()) positive(o.frame_width_px, "frame_width_px");
  if (!(o.physics.position_gain > 0 && o.physics.position_gain <= 1))
    throw InputError("replay options: physics.position_gain must be in (0, 1]");
}

/// Where the agent's motors are told to go: centre p (m), velocity v (m/s), yaw (rad), yaw rate (rad/s).
struct AgentTarget final {
  Vec2 p{0.0, 0.0};
  Vec2 v{0.0, 0.0};
  double yaw = 0.0;
  double yaw_rate = 0.0;
};

/// The agent at rest at waypoint w.
AgentTarget at_rest(const Waypoint& w) { return {{w.x, w.y}, Vec2::Zero(), w.yaw, 0.0}; }

/// Linear interpolation of `path` at time t (clamped), and its slope (0 outside).
AgentTarget interpolate(const std::vector<Waypoint>& path, double t) {
  if (t <= path.front().t) return at_rest(path.front());
  if (t >= path.back().t) return at_rest(path.back());
  const auto it = std::upper_bound(path.begin(), path.end(), t, [](double v, const Waypoint& w) { return v < w.t; });
  const Waypoint& b = *it;
  const Waypoint& a = *(it - 1);
  const double span = b.t - a.t;
  if (span <= 0) return at_rest(b);
  const double s = (t - a.t) / span;
  return {{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)},
          Vec2(b.x - a.x, b.y - a.y) / span,
          a.yaw + s * (b.yaw - a.yaw),
          (b.yaw - a.yaw) / span};
}

/// The circumradius of the chain's collision elements about the yaw axis (m), as AgentModel::radius has it.
double chain_circumradius(const AgentChain& chain) {
  CompoundShape all;
  for (const AgentChain::Part& p : chain.parts) {
    CompoundPart part;
    if (const auto* b = std::get_if<BoxShape>(&p.shape)) part.shape = *b;
    else part.shape = std::get<CylinderShape>(p.shape);
    part.pose = Pose2{p.p_LP.x(), p.p_LP.y(), p.yaw};
    all.parts.push_back(part);
  }
  return circumradius(Shape{all});
}

/// How far p lies outside r (m), 0 inside.
double outside(const Rect& r, const Vec2& p) {
  const double dx = std::max({r.lo.x() - p.x(), p.x() - r.hi.x(), 0.0});
  const double dy = std::max({r.lo.y() - p.y(), p.y() - r.hi.y(), 0.0});
  return std::hypot(dx, dy);
}

/// One replay: the world, the verdict being filled and the running state.
class Replayer {
 public:
  Replayer(const Scene& scene, const Plan& plan, const ReplayOptions& opt)
      : scene_(scene), plan_(plan), opt_(opt), chain_(read_agent_chain(scene.agent)),
        world_(scene, chain_, opt.physics, opt.time_step_s), agent_box_(scene.agent_center_bounds()) {
    bodies_.push_back(&scene.object);
    for (const MovableObject& m : scene.movables) bodies_.push_back(&m);
    for (const MovableObject* m : bodies_) {
      rest_.push_back(m->start);
      body_box_.push_back(scene.movable_center_bounds(*m));
    }
    const double radius = scene.agent.round() ? chain_.radius : chain_circumradius(chain_);
    if (std::abs(radius - scene.agent.radius) > 1e-9)
      throw InputError(scene.agent.urdf.string() + ": " + (scene.agent.round() ? "cylinder radius " : "circumradius ") +
                       std::to_string(radius) + " m differs from the scene's agent radius " +
                       std::to_string(scene.agent.radius) +
                       " m; load the scene from its file so both come from the same URDF");
    if (!opt.frames_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(opt.frames_dir, ec);
      if (ec) throw InputError(opt.frames_dir.string() + ": cannot create the frames folder: " + ec.message());
    }
  }

  Verdict run() {
    const std::size_t n = plan_.phases.size();
    if (n == 0) {  // an empty plan (the object starts in the goal): settle, then the final checks
      hold(AgentTarget{scene_.agent_start, Vec2::Zero(), 0.0, 0.0}, 0.0, -1, opt_.settle_s, false);
      finish(0.0, -1);
      return v_;
    }
    double t = plan_.phases.front().path.front().t;
    for (std::size_t k = 0; k < n; ++k) {
      const int phase = static_cast<int>(k);
      const Phase& ph = plan_.phases[k];
      // Boundary at the phase's first waypoint: settle there, release, grasp.
      hold(at_rest(ph.path.front()), t, phase, opt_.boundary_settle_s, true);
      if (k > 0 && plan_.phases[k - 1].kind == PhaseKind::kTransfer) release();
      if (ph.kind == PhaseKind::kTransfer) grasp(*ph.grasp, body_of(ph), t, phase);
      // The phase's path, and the gap up to the next phase's first waypoint (the agent should stay put).
      std::vector<Waypoint> seg = ph.path;
      if (k + 1 < n && plan_.phases[k + 1].path.front().t > seg.back().t)
        seg.push_back(plan_.phases[k + 1].path.front());
      // Advance by step count from the segment start: adding dt to a large t may not change it.
      const double t_start = t, t_end = seg.back().t;
      const double steps = t_end > t_start ? std::ceil((t_end - t_start) / opt_.time_step_s - 1e-9) : 0.0;
      for (long i = 1; i <= static_cast<long>(steps); ++i) {
        t = i == static_cast<long>(steps) ? t_end : std::min(t_start + static_cast<double>(i) * opt_.time_step_s, t_end);
        step(interpolate(seg, t), t, phase);
        if (v_.steps % 256 == 0 && std::chrono::steady_clock::now() >= opt_.deadline) {
          v_.failures.push_back({"deadline", "the time limit came during the replay", t, phase});
          v_.failure_reason = v_.failures.back().reason;
          v_.failure_time_s = t;
          v_.failure_phase = phase;
          return v_;
        }
      }
      if (opt_.stop_at_first_failure && !v_.failures.empty()) {  // the poses where it stopped
        v_.final_object_pose = object_pose();
        v_.final_agent_position = world_.agent_position();
        conclude(t, phase);
        return v_;
      }
    }
    const int last = static_cast<int>(n) - 1;
    const AgentTarget final_target = at_rest(plan_.phases.back().path.back());
    hold(final_target, t, last, opt_.boundary_settle_s, true);
    if (plan_.phases.back().kind == PhaseKind::kTransfer) release();
    hold(final_target, t, last, opt_.settle_s, false);
    finish(t, last);
    return v_;
  }

 private:
  void record(const char* check, std::string reason, double t, int phase) {
    for (const Failure& f : v_.failures)
      if (f.check == check) return;
    v_.failures.push_back({check, std::move(reason), t, phase});
  }

  /// Holds the agent at `target` for up to `duration` s (plan clock paused), stopping early once the
  /// agent has settled if `until_settled`.
  void hold(const AgentTarget& target, double t, int phase, double duration, bool until_settled) {
    const int max_steps = static_cast<int>(std::ceil(duration / opt_.time_step_s - 1e-9));
    for (int i = 0; i < max_steps; ++i) {
      if (until_settled && world_.agent_velocity().norm() <= opt_.rest_speed_mps &&
          (world_.agent_position() - target.p).norm() <= opt_.settle_error_m)
        return;
      step(target, t, phase);
    }
  }

  /// The body a transfer phase carries: 0 for the target (also when unnamed), k for Scene::movables[k - 1].
  std::size_t body_of(const Phase& ph) const {
    for (std::size_t k = 1; k < bodies_.size(); ++k)
      if (bodies_[k]->name == ph.object) return k;
    return 0;  // replay() refused names that are no movable's
  }

  /// The name of body k in messages: "object" for the target, "movable 'bar'" for the others.
  std::string body_name(std::size_t k) const { return k == 0 ? "object" : "movable '" + bodies_[k]->name + "'"; }

  void grasp(const Vec2& planned_p_OA, std::size_t body, double t, int phase) {
    const Vec2 p_WA = world_.agent_position();
    const Pose2 X_WO = world_.body_pose(body);
    const Footprint object = footprint(bodies_[body]->shape, X_WO);
    const double distance =
        scene_.agent.round() ? signed_distance(object, p_WA) - chain_.radius
                             : separation(object, footprint(*scene_.agent.body, Pose2{p_WA.x(), p_WA.y(), world_.agent_yaw()}));
    const Vec2 d = p_WA - X_WO.position();
    const double c = std::cos(X_WO.yaw), s = std::sin(X_WO.yaw);
    const Vec2 p_OA{c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
    const double offset_error = (p_OA - planned_p_OA).norm();
    v_.max_grasp_distance_m = grasps_ == 0 ? distance : std::max(v_.max_grasp_distance_m, distance);
    v_.max_grasp_offset_error_m = std::max(v_.max_grasp_offset_error_m, offset_error);
    ++grasps_;
    if (distance > opt_.touch_tolerance_m) {
      v_.grasps_touched = false;
      record("touch",
             fmt("the agent at (%.4f, %.4f) does not touch the %s at (%.4f, %.4f): distance %.4f m > "
                 "%.4f m; it is not grasped",
                 p_WA.x(), p_WA.y(), body_name(body).c_str(), X_WO.x, X_WO.y, distance, opt_.touch_tolerance_m),
             t, phase);
      return;
    }
    if (offset_error > opt_.grasp_offset_tolerance_m)
      record("grasp_offset",
             fmt("actual grasp (%.4f, %.4f) is %.4f m from the planned grasp (%.4f, %.4f) > %.4f m",
                 p_OA.x(), p_OA.y(), offset_error, planned_p_OA.x(), planned_p_OA.y(),
                 opt_.grasp_offset_tolerance_m),
             t, phase);
    world_.attach(body);
  }

  void release() {
    if (!world_.attached()) return;
    const auto held = static_cast<std::size_t>(world_.held_body());
    world_.detach();
    rest_[held] = world_.body_pose(held).position();
  }

  void step(const AgentTarget& at, double t, int phase) {
    const Vec2& target = at.p;
    world_.set_agent_target(target, at.v);
    if (chain_.yaw_link >= 0) world_.set_agent_yaw_target(at.yaw, at.yaw_rate);
    world_.step();
    ++v_.steps;
    v_.simulated_time_s += opt_.time_step_s;
    const Vec2 p_WA = world_.agent_position();
    const ContactSummary c = world_.contacts(target);

    if (chain_.yaw_link >= 0) {
      const double yaw = world_.agent_yaw(), yaw_err = std::abs(yaw - at.yaw);
      v_.max_yaw_tracking_error_rad = std::max(v_.max_yaw_tracking_error_rad, yaw_err);
      if (yaw_err > opt_.yaw_tracking_tolerance_rad)
        record("yaw_tracking",
               fmt("agent yaw %.4f rad is %.4f rad from its planned yaw %.4f rad > %.4f rad", yaw, yaw_err, at.yaw,
                   opt_.yaw_tracking_tolerance_rad),
               t, phase);
    }

    const double err = (p_WA - target).norm();
    v_.max_tracking_error_m = std::max(v_.max_tracking_error_m, err);
    if (err > opt_.tracking_tolerance_m)
      record("tracking",
             fmt("agent at (%.4f, %.4f) is %.4f m from its planned position (%.4f, %.4f) > %.4f m%s", p_WA.x(),
                 p_WA.y(), err, target.x(), target.y(), opt_.tracking_tolerance_m,
                 c.agent_touches_obstacle ? " (blocked by an obstacle)" : ""),
             t, phase);

    v_.max_penetration_m = std::max({v_.max_penetration_m, c.static_penetration_m, c.agent_object_penetration_m});
    if (c.static_penetration_m > opt_.penetration_tolerance_m) {
      const std::string movable =
          c.static_obstacle >= 0 ? scene_.obstacles[static_cast<std::size_t>(c.static_obstacle)].movable : "";
      const std::string named = movable.empty() ? "" : " (the resting movable '" + movable + "')";
      record("penetration",
             fmt("%s penetrates obstacles[%d]%s by %.4f m > %.4f m (physical depth plus the planned position "
                 "beyond the contact)",
                 c.static_by_agent ? "agent" : "object", c.static_obstacle, named.c_str(), c.static_penetration_m,
                 opt_.penetration_tolerance_m),
             t, phase);
    }
    if (c.agent_object_penetration_m > opt_.penetration_tolerance_m)
      record("pushing",
             fmt("agent pushes into the free %s by %.4f m > %.4f m",
                 body_name(static_cast<std::size_t>(std::max(c.pushed_body, 0))).c_str(),
                 c.agent_object_penetration_m, opt_.penetration_tolerance_m),
             t, phase);
    check_bodies(p_WA, t, phase);

    const bool frame = (!opt_.frames_dir.empty() || opt_.on_frame) && v_.simulated_time_s + 1e-9 >= next_frame_s_;
    const bool strobe = !opt_.strobe_file.empty() && v_.simulated_time_s + 1e-9 >= next_strobe_s_;
    if (frame || strobe) {
      const FrameState state = frame_state(t, phase, p_WA, target);
      if (strobe) {
        next_strobe_s_ += opt_.strobe_interval_s;
        strobe_.push_back(state);
      }
      if (frame) {
        next_frame_s_ += opt_.frame_interval_s;
        if (opt_.on_frame) opt_.on_frame(state);
        if (!opt_.frames_dir.empty()) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%05d.png", v_.frames_written);
          write_frame(scene_, chain_.radius, state, opt_.frames_dir / name, opt_.frame_width_px);
          ++v_.frames_written;
        }
      }
    }
  }

  /// What a frame shows now: the agent at p_WA (planned at `target`), every movable where it is.
  FrameState frame_state(double t, int phase, const Vec2& p_WA, const Vec2& target) const {
    FrameState f;
    f.sim_time_s = v_.simulated_time_s;
    f.plan_time_s = t;
    f.phase = phase;
    f.p_WA = p_WA;
    f.agent_yaw = world_.agent_yaw();
    f.target = target;
    f.object = world_.object_pose();
    f.grasped = world_.held_body() == 0;
    for (std::size_t k = 1; k < bodies_.size(); ++k) f.movables.push_back(world_.body_pose(k));
    f.held_movable = world_.held_body() - 1;
    return f;
  }

  /// Bounds of the agent and of every movable; drift of every movable not held.
  void check_bodies(const Vec2& p_WA, double t, int phase) {
    double out = outside(agent_box_, p_WA);
    Vec2 where = p_WA;
    std::string who = "agent";
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const Vec2 p = world_.body_pose(k).position();
      if (const double o = outside(body_box_[k], p); o > out) {
        out = o;
        where = p;
        who = body_name(k);
      }
      if (world_.held_body() == static_cast<int>(k)) continue;
      const double drift = (p - rest_[k]).norm();
      v_.max_object_drift_m = std::max(v_.max_object_drift_m, drift);
      if (drift > opt_.drift_tolerance_m)
        record("drift",
               fmt("%s moved %.4f m from its rest position (%.4f, %.4f) while not grasped > %.4f m",
                   body_name(k).c_str(), drift, rest_[k].x(), rest_[k].y(), opt_.drift_tolerance_m),
               t, phase);
    }
    v_.max_bounds_violation_m = std::max(v_.max_bounds_violation_m, out);
    if (out > opt_.penetration_tolerance_m)
      record("bounds",
             fmt("%s centre (%.4f, %.4f) is %.4f m outside the scene bounds (shrunk by its size) > %.4f m",
                 who.c_str(), where.x(), where.y(), out, opt_.penetration_tolerance_m),
             t, phase);
  }

  /// The target's pose now: the body's centre, and its yaw plus the start yaw its shape was turned by.
  Pose2 object_pose() const {
    Pose2 X_WO = world_.object_pose();
    if (scene_.object.yaw != 0.0) X_WO.yaw = std::remainder(X_WO.yaw + scene_.object.yaw, 2.0 * M_PI);
    return X_WO;
  }

  void finish(double t, int phase) {
    v_.final_object_pose = object_pose();
    v_.final_agent_position = world_.agent_position();
    const double radius = circumradius(scene_.object.shape);
    v_.final_object_speed_mps = world_.object_velocity().norm() + world_.object_angular_speed() * radius;
    v_.object_at_rest = v_.final_object_speed_mps <= opt_.rest_speed_mps;
    // Every goal (Scene::targets(): the target's, and with Scene::goals each named movable's).
    bool in_goal = true;
    for (const Goal& g : scene_.targets()) {
      std::size_t k = 0;
      for (std::size_t i = 0; i < scene_.movables.size(); ++i)
        if (scene_.movables[i].name == g.object) k = i + 1;
      const Vec2 p = world_.body_pose(k).position();
      if (g.region.contains(p)) continue;
      in_goal = false;
      record("goal",
             fmt("final centre of %s (%.4f, %.4f) is not in the goal [%.3f, %.3f] x [%.3f, %.3f]",
                 k == 0 ? "the object" : ("'" + g.object + "'").c_str(), p.x(), p.y(), g.region.lo.x(),
                 g.region.hi.x(), g.region.lo.y(), g.region.hi.y()),
             t, phase);
    }
    bool yaw_met = true;
    if (const auto& g = scene_.goal_yaw) {
      v_.final_yaw_error_rad = angle_between(v_.final_object_pose.yaw, g->yaw);
      yaw_met = *v_.final_yaw_error_rad <= g->tolerance;
      if (!yaw_met)
        record("goal_yaw",
               fmt("final object yaw %.4f rad is %.4f rad from the goal yaw %.4f rad > tolerance %.4f rad",
                   v_.final_object_pose.yaw, *v_.final_yaw_error_rad, g->yaw, g->tolerance),
               t, phase);
    }
    v_.goal_reached = in_goal && yaw_met && v_.object_at_rest;
    if (!v_.object_at_rest)
      record("rest",
             fmt("object still moving at %.4f m/s %.1f s after the plan > %.4f m/s", v_.final_object_speed_mps,
                 opt_.settle_s, opt_.rest_speed_mps),
             t, phase);
    conclude(t, phase);
  }

  /// The verdict's summary from the failures recorded so far, the state hash, the strobe picture.
  void conclude(double t, int phase) {
    std::stable_sort(v_.failures.begin(), v_.failures.end(),
                     [](const Failure& a, const Failure& b) { return a.time_s < b.time_s; });
    v_.validated = v_.failures.empty();
    if (!v_.failures.empty()) {
      v_.failure_reason = v_.failures.front().reason;
      v_.failure_time_s = v_.failures.front().time_s;
      v_.failure_phase = v_.failures.front().phase;
    }
    v_.state_hash = world_.state_hash();
    if (!opt_.strobe_file.empty()) {
      strobe_.push_back(frame_state(t, phase, v_.final_agent_position, v_.final_agent_position));
      write_strobe(scene_, chain_.radius, strobe_, opt_.strobe_file, opt_.frame_width_px);
    }
  }

  const Scene& scene_;
  const Plan& plan_;
  const ReplayOptions& opt_;
  AgentChain chain_;
  PhysicsWorld world_;
  std::vector<const MovableObject*> bodies_;  ///< body k of the world: the target, then Scene::movables
  std::vector<Vec2> rest_;                    ///< per body: its start, or where it was last released
  Rect agent_box_;
  std::vector<Rect> body_box_;                ///< per body: Scene::movable_center_bounds
  int grasps_ = 0;
  double next_frame_s_ = 0.0;
  double next_strobe_s_ = 0.0;
  std::vector<FrameState> strobe_;
  Verdict v_;
};

}  // namespace

Verdict replay(const Scene& scene, const Plan& plan, const ReplayOptions& options) {
  check_options(options);
  check_plan(plan);
  for (std::size_t i = 0; i < plan.phases.size(); ++i) {
    const std::string& carried = plan.phases[i].object;
    if (!carried.empty() && !scene.find_movable(carried))
      throw InputError("plan: phases[" + std::to_string(i) + "].object: the scene has no movable '" + carried +
                       "'; replay the plan with the scene it was planned for");
  }
  return Replayer(scene, plan, options).run();
}

PlanCheck to_check(const Verdict& v) {
  if (v.validated) return {};
  if (!v.failures.empty() && v.failures.back().check == "deadline") return {false, -1, v.failure_reason, true};
  return {false, v.failure_phase, v.failure_reason};
}

PlanValidator plan_validator(ReplayOptions options, std::function<void(const Plan&, const Verdict&)> on_accepted) {
  options.stop_at_first_failure = true;
  check_options(options);
  return [options, on_accepted = std::move(on_accepted)](const Scene& scene, const Plan& plan) -> PlanCheck {
    try {
      const Verdict v = replay(scene, plan, options);
      if (v.validated && on_accepted) on_accepted(plan, v);
      return to_check(v);
    } catch (const InputError& e) {
      return {false, -1, e.what()};
    }
  };
}

}  // namespace regrasp::sim
