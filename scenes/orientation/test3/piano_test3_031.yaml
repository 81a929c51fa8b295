# piano_test3_031: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000034: agent_radius=0.170 kind=room bar=0.878x0.091 aspect=9.648 corridor=0.554 room=1.290
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.103 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.123 m), carries it into the room (half side 0.645 m >= 0.511 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.589 m past it), where a bar at its start yaw (along x, 0.878 m long) overlaps the walls of the 0.554 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 163252 nodes expanded)
name: piano_test3_031
bounds: [-0.795, -0.795, 2.906, 2.352]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [2.506, 0.000]
object: {name: bar, shape: {box: [0.878, 0.091, 0.100]}, start: [1.727, -0.212], mass: 0.3}
goal: {center: [-0.000, 1.384], size: [0.534, 0.300]}
obstacles:
  - {shape: {box: [2.211, 0.100, 0.300]}, pose: [1.751, -0.327]}
  - {shape: {box: [2.211, 0.100, 0.300]}, pose: [1.751, 0.327]}
  - {shape: {box: [0.100, 0.554, 0.300]}, pose: [2.806, 0.000]}
  - {shape: {box: [0.100, 0.468, 0.300]}, pose: [0.695, -0.511]}
  - {shape: {box: [0.100, 0.468, 0.300]}, pose: [0.695, 0.511]}
  - {shape: {box: [1.490, 0.100, 0.300]}, pose: [-0.000, -0.695]}
  - {shape: {box: [0.100, 1.490, 0.300]}, pose: [-0.695, 0.000]}
  - {shape: {box: [0.468, 0.100, 0.300]}, pose: [0.511, 0.695]}
  - {shape: {box: [0.468, 0.100, 0.300]}, pose: [-0.511, 0.695]}
  - {shape: {box: [0.100, 1.557, 0.300]}, pose: [0.327, 1.424]}
  - {shape: {box: [0.100, 1.557, 0.300]}, pose: [-0.327, 1.424]}
  - {shape: {box: [0.754, 0.100, 0.300]}, pose: [-0.000, 2.252]}
