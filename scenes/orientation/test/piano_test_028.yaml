# piano_test_028: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000033: agent_radius=0.230 kind=room bar=0.829x0.140 aspect=5.921 corridor=0.703 room=1.218
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.083 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.103 m), carries it into the room (half side 0.609 m >= 0.556 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.565 m past it), where a bar at its start yaw (along x, 0.829 m long) overlaps the walls of the 0.703 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 120723 nodes expanded)
name: piano_test_028
bounds: [-0.759, -0.759, 2.861, 2.356]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.401, 0.000]
object: {name: bar, shape: {box: [0.829, 0.140, 0.100]}, start: [1.587, -0.261], mass: 0.3}
goal: {center: [-0.000, 1.324], size: [0.683, 0.300]}
obstacles:
  - {shape: {box: [2.202, 0.100, 0.300]}, pose: [1.710, -0.401]}
  - {shape: {box: [2.202, 0.100, 0.300]}, pose: [1.710, 0.401]}
  - {shape: {box: [0.100, 0.703, 0.300]}, pose: [2.761, 0.000]}
  - {shape: {box: [0.100, 0.358, 0.300]}, pose: [0.659, -0.530]}
  - {shape: {box: [0.100, 0.358, 0.300]}, pose: [0.659, 0.530]}
  - {shape: {box: [1.418, 0.100, 0.300]}, pose: [-0.000, -0.659]}
  - {shape: {box: [0.100, 1.418, 0.300]}, pose: [-0.659, 0.000]}
  - {shape: {box: [0.358, 0.100, 0.300]}, pose: [0.530, 0.659]}
  - {shape: {box: [0.358, 0.100, 0.300]}, pose: [-0.530, 0.659]}
  - {shape: {box: [0.100, 1.597, 0.300]}, pose: [0.401, 1.408]}
  - {shape: {box: [0.100, 1.597, 0.300]}, pose: [-0.401, 1.408]}
  - {shape: {box: [0.903, 0.100, 0.300]}, pose: [-0.000, 2.256]}
