# piano_test3_007: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000008: agent_radius=0.220 kind=room bar=0.987x0.191 aspect=5.168 corridor=0.728 room=1.540
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.077 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.097 m), carries it into the room (half side 0.770 m >= 0.642 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.644 m past it), where a bar at its start yaw (along x, 0.987 m long) overlaps the walls of the 0.728 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 217963 nodes expanded)
name: piano_test3_007
bounds: [-0.920, -2.716, 3.162, 0.920]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.712, -0.000]
object: {name: bar, shape: {box: [0.987, 0.191, 0.100]}, start: [1.829, 0.248], mass: 0.3}
goal: {center: [-0.000, -1.564], size: [0.708, 0.300]}
obstacles:
  - {shape: {box: [2.342, 0.100, 0.300]}, pose: [1.941, 0.414]}
  - {shape: {box: [2.342, 0.100, 0.300]}, pose: [1.941, -0.414]}
  - {shape: {box: [0.100, 0.728, 0.300]}, pose: [3.062, -0.000]}
  - {shape: {box: [0.100, 0.506, 0.300]}, pose: [0.820, 0.617]}
  - {shape: {box: [0.100, 0.506, 0.300]}, pose: [0.820, -0.617]}
  - {shape: {box: [1.740, 0.100, 0.300]}, pose: [-0.000, 0.820]}
  - {shape: {box: [0.100, 1.740, 0.300]}, pose: [-0.820, -0.000]}
  - {shape: {box: [0.506, 0.100, 0.300]}, pose: [0.617, -0.820]}
  - {shape: {box: [0.506, 0.100, 0.300]}, pose: [-0.617, -0.820]}
  - {shape: {box: [0.100, 1.796, 0.300]}, pose: [0.414, -1.668]}
  - {shape: {box: [0.100, 1.796, 0.300]}, pose: [-0.414, -1.668]}
  - {shape: {box: [0.928, 0.100, 0.300]}, pose: [-0.000, -2.616]}
