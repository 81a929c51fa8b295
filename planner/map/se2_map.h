#pragma once
/// \file The regrasp map in SE(2) (issue 30, items 2-3): the design, written before the code so that
/// the next session starts from it. Nothing is declared here yet; this module will hold it.
///
/// What exists (issue 30, first stage): scenes carry yaws (MovableObject::yaw, Scene::goal_yaw), an
/// agent URDF may have a yaw joint (AgentModel::yaw), PLAN.json waypoints carry the agent's yaw and
/// the replay drives the joint (a turned joint turns the carried object: sim/yaw_replay_test.cpp).
/// Every planner holds the yaw at 0; a turned start is folded into the object's shape (turned()), so
/// the 2-D map of today is the SE(2) map's bin of the start yaw with no turn links.
///
/// Design.
/// - Yaw bins. B bins (16 to start, 32 when a level has no path, as Algorithm 1 halves the voxel), bin
///   b holding the object at yaw theta_b = theta_start + 2 pi b / B, so that the start lies on bin 0's
///   centre. The goal's bins are those whose yaw lies within Scene::goal_yaw's tolerance (all bins
///   without a goal yaw); with a tolerance under pi / B, the bin nearest the goal yaw, and the refiner's
///   place NLP fixes the exact yaw.
/// - Grasps fix the relative pose. An anchor u_k = p_OA is computed once, in the object frame, by the
///   grasp NLPs and k-means of map/grasps.h on the unturned shape: it does not depend on the yaw. In
///   bin b the agent stands at q + R(theta_b) u_k for an object centre q, and for an agent with a yaw
///   joint the agent's yaw is theta_b - theta_start + psi_k, psi_k the joint's value when it grasped
///   (the disc is round: psi only matters for the joint limits, which bound the bins reachable with
///   grasp k).
/// - Per bin, today's map: MapGrid over the turned shape's centre bounds, phi(q, u_k) of the turned
///   footprint (map/feasibility.h, ESDF pre-filter, exact Bullet checks at ties), signatures, areas and
///   regrasp / transport edges inside the bin, unchanged. Node = (bin, area, grasp).
/// - Turn links across bins. With grasp k held, turning from theta_b to theta_{b+-1} turns the object
///   about the agent centre p_A = q + R(theta_b) u_k, so its centre moves to
///   q' = p_A - R(theta_{b+-1}) u_k. Link (b, area(q), k) to (b+-1, area(q'), k) where both cells are
///   valid for k and the sweep between them is free: the turned footprint checked at 4 intermediate
///   yaws (a 22.5 degree bin in 5.6 degree steps), each widened by the arc its farthest point runs
///   between two checks (4.4 cm for tunnel's 0.9 m stick turned about one end), so the check is
///   conservative. Weighted as transport edges (Eq. 4 with
///   the smaller phi of the two cells), plus a turn weight that starts at 0 and is set on the
///   development set, never on the test set.
/// - Search: Dijkstra as map/graph_search.h over (bin, area, grasp) nodes, start (bin 0, area of the
///   start, every valid grasp), goal nodes in the goal's bins. A 2-DoF agent has no turn links: its
///   SE(2) map is bin 0 alone, and must give the same map_hash as today's 2-D map (the regression
///   anchor).
/// - Refiner: the trajectory NLPs get a yaw per waypoint only for an agent with a yaw joint, bounded by
///   its limits and its angular speed (YawJoint::max_velocity); a 2-joint agent keeps no yaw variable.
///
/// Measured cost (the input for the 10x target), tunnel (scenes/tunnel.yaml, the 0.9 m stick), cold
/// (--no-grasp-cache), median of 3, 2 shared cores at load 13-15, 2026-12-24: the 2-D map 0.75 s, of
/// which the grasp NLPs 0.63 s. The same map of the stick turned to each of 16 bins (start yaw
/// k pi / 8, one `regrasp map` per bin): 0.62 to 0.95 s each, 12.5 s in all (16.6x), of which grasp
/// NLPs 10.3 s; without them 2.15 s. With the grasps computed once (they are yaw-invariant), 16 bins
/// cost 0.63 + 2.15 = 2.8 s, 3.7x the 2-D map, before the turn links. Only bins 0, 1, 8, 9 (the stick
/// within 22.5 degrees of the slot's axis) have a start-to-goal path (1 regrasp); the 12 others
/// descend Algorithm 1 to its finest voxel (0.0125 m) looking for one, which is most of the 2.15 s: an
/// SE(2) map builds every bin at the level it is at, so per bin a level costs what tunnel's 0.05 m
/// level costs (0.02 s of scores, segmentation and graph).
