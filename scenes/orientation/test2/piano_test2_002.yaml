# piano_test2_002: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000002: agent_radius=0.160 kind=room bar=0.767x0.088 aspect=8.716 corridor=0.552 room=1.088
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.124 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.144 m), carries it into the room (half side 0.544 m >= 0.457 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.534 m past it), where a bar at its start yaw (along x, 0.767 m long) overlaps the walls of the 0.552 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 113147 nodes expanded)
name: piano_test2_002
bounds: [-2.573, -0.694, 0.694, 2.446]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-2.183, 0.000]
object: {name: bar, shape: {box: [0.767, 0.088, 0.100]}, start: [-1.470, -0.212], mass: 0.3}
goal: {center: [0.000, 1.228], size: [0.532, 0.300]}
obstacles:
  - {shape: {box: [1.979, 0.100, 0.300]}, pose: [-1.534, -0.326]}
  - {shape: {box: [1.979, 0.100, 0.300]}, pose: [-1.534, 0.326]}
  - {shape: {box: [0.100, 0.552, 0.300]}, pose: [-2.473, 0.000]}
  - {shape: {box: [0.100, 0.368, 0.300]}, pose: [-0.594, -0.460]}
  - {shape: {box: [0.100, 0.368, 0.300]}, pose: [-0.594, 0.460]}
  - {shape: {box: [1.288, 0.100, 0.300]}, pose: [0.000, -0.594]}
  - {shape: {box: [0.100, 1.288, 0.300]}, pose: [0.594, 0.000]}
  - {shape: {box: [0.368, 0.100, 0.300]}, pose: [-0.460, 0.594]}
  - {shape: {box: [0.368, 0.100, 0.300]}, pose: [0.460, 0.594]}
  - {shape: {box: [0.100, 1.752, 0.300]}, pose: [-0.326, 1.420]}
  - {shape: {box: [0.100, 1.752, 0.300]}, pose: [0.326, 1.420]}
  - {shape: {box: [0.752, 0.100, 0.300]}, pose: [0.000, 2.346]}
