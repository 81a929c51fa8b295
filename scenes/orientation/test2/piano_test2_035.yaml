# piano_test2_035: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000039: agent_radius=0.120 kind=room bar=0.690x0.168 aspect=4.107 corridor=0.564 room=1.160
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.136 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.156 m), carries it into the room (half side 0.580 m >= 0.449 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.495 m past it), where a bar at its start yaw (along x, 0.690 m long) overlaps the walls of the 0.564 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 141920 nodes expanded)
name: piano_test2_035
bounds: [-0.730, -0.730, 2.651, 2.307]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [2.301, 0.000]
object: {name: bar, shape: {box: [0.690, 0.168, 0.100]}, start: [1.666, -0.178], mass: 0.3}
goal: {center: [-0.000, 1.225], size: [0.544, 0.300]}
obstacles:
  - {shape: {box: [2.021, 0.100, 0.300]}, pose: [1.591, -0.332]}
  - {shape: {box: [2.021, 0.100, 0.300]}, pose: [1.591, 0.332]}
  - {shape: {box: [0.100, 0.564, 0.300]}, pose: [2.551, 0.000]}
  - {shape: {box: [0.100, 0.398, 0.300]}, pose: [0.630, -0.481]}
  - {shape: {box: [0.100, 0.398, 0.300]}, pose: [0.630, 0.481]}
  - {shape: {box: [1.360, 0.100, 0.300]}, pose: [-0.000, -0.630]}
  - {shape: {box: [0.100, 1.360, 0.300]}, pose: [-0.630, 0.000]}
  - {shape: {box: [0.398, 0.100, 0.300]}, pose: [0.481, 0.630]}
  - {shape: {box: [0.398, 0.100, 0.300]}, pose: [-0.481, 0.630]}
  - {shape: {box: [0.100, 1.577, 0.300]}, pose: [0.332, 1.369]}
  - {shape: {box: [0.100, 1.577, 0.300]}, pose: [-0.332, 1.369]}
  - {shape: {box: [0.764, 0.100, 0.300]}, pose: [-0.000, 2.207]}
