# piano_test3_022: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000025: agent_radius=0.100 kind=room bar=0.698x0.146 aspect=4.781 corridor=0.460 room=1.054
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.094 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.114 m), carries it into the room (half side 0.527 m >= 0.427 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.499 m past it), where a bar at its start yaw (along x, 0.698 m long) overlaps the walls of the 0.460 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 96438 nodes expanded)
name: piano_test3_022
bounds: [-2.454, -2.229, 0.677, 0.677]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-2.124, -0.000]
object: {name: bar, shape: {box: [0.698, 0.146, 0.100]}, start: [-1.505, -0.137], mass: 0.3}
goal: {center: [0.000, -1.176], size: [0.440, 0.300]}
obstacles:
  - {shape: {box: [1.877, 0.100, 0.300]}, pose: [-1.466, 0.280]}
  - {shape: {box: [1.877, 0.100, 0.300]}, pose: [-1.466, -0.280]}
  - {shape: {box: [0.100, 0.460, 0.300]}, pose: [-2.354, -0.000]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [-0.577, 0.429]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [-0.577, -0.429]}
  - {shape: {box: [1.254, 0.100, 0.300]}, pose: [0.000, 0.577]}
  - {shape: {box: [0.100, 1.254, 0.300]}, pose: [0.577, -0.000]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [-0.429, -0.577]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [0.429, -0.577]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [-0.280, -1.303]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [0.280, -1.303]}
  - {shape: {box: [0.660, 0.100, 0.300]}, pose: [0.000, -2.129]}
