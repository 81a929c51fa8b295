# piano_test_042: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000048: agent_radius=0.180 kind=room bar=1.139x0.153 aspect=7.444 corridor=0.658 room=1.584
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.125 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.145 m), carries it into the room (half side 0.792 m >= 0.660 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.720 m past it), where a bar at its start yaw (along x, 1.139 m long) overlaps the walls of the 0.658 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 221927 nodes expanded)
name: piano_test_042
bounds: [-3.255, -3.053, 0.942, 0.942]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-2.845, -0.000]
object: {name: bar, shape: {box: [1.139, 0.153, 0.100]}, start: [-1.926, 0.233], mass: 0.3}
goal: {center: [0.000, -1.662], size: [0.638, 0.300]}
obstacles:
  - {shape: {box: [2.413, 0.100, 0.300]}, pose: [-1.999, 0.379]}
  - {shape: {box: [2.413, 0.100, 0.300]}, pose: [-1.999, -0.379]}
  - {shape: {box: [0.100, 0.658, 0.300]}, pose: [-3.155, -0.000]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [-0.842, 0.611]}
  - {shape: {box: [0.100, 0.563, 0.300]}, pose: [-0.842, -0.611]}
  - {shape: {box: [1.784, 0.100, 0.300]}, pose: [0.000, 0.842]}
  - {shape: {box: [0.100, 1.784, 0.300]}, pose: [0.842, -0.000]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [-0.611, -0.842]}
  - {shape: {box: [0.563, 0.100, 0.300]}, pose: [0.611, -0.842]}
  - {shape: {box: [0.100, 2.111, 0.300]}, pose: [-0.379, -1.848]}
  - {shape: {box: [0.100, 2.111, 0.300]}, pose: [0.379, -1.848]}
  - {shape: {box: [0.858, 0.100, 0.300]}, pose: [0.000, -2.953]}
