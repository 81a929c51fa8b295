# piano_test2_053: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000059: agent_radius=0.220 kind=room bar=0.868x0.103 aspect=8.427 corridor=0.642 room=1.238
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.079 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.099 m), carries it into the room (half side 0.619 m >= 0.541 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.584 m past it), where a bar at its start yaw (along x, 0.868 m long) overlaps the walls of the 0.642 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 128354 nodes expanded)
name: piano_test2_053
bounds: [-2.631, -2.588, 0.769, 0.769]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-2.181, -0.000]
object: {name: bar, shape: {box: [0.868, 0.103, 0.100]}, start: [-1.357, 0.250], mass: 0.3}
goal: {center: [0.000, -1.353], size: [0.622, 0.300]}
obstacles:
  - {shape: {box: [1.962, 0.100, 0.300]}, pose: [-1.600, 0.371]}
  - {shape: {box: [1.962, 0.100, 0.300]}, pose: [-1.600, -0.371]}
  - {shape: {box: [0.100, 0.642, 0.300]}, pose: [-2.531, -0.000]}
  - {shape: {box: [0.100, 0.398, 0.300]}, pose: [-0.669, 0.520]}
  - {shape: {box: [0.100, 0.398, 0.300]}, pose: [-0.669, -0.520]}
  - {shape: {box: [1.438, 0.100, 0.300]}, pose: [0.000, 0.669]}
  - {shape: {box: [0.100, 1.438, 0.300]}, pose: [0.669, -0.000]}
  - {shape: {box: [0.398, 0.100, 0.300]}, pose: [-0.520, -0.669]}
  - {shape: {box: [0.398, 0.100, 0.300]}, pose: [0.520, -0.669]}
  - {shape: {box: [0.100, 1.819, 0.300]}, pose: [-0.371, -1.528]}
  - {shape: {box: [0.100, 1.819, 0.300]}, pose: [0.371, -1.528]}
  - {shape: {box: [0.842, 0.100, 0.300]}, pose: [0.000, -2.488]}
