# piano_test_064: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000071: agent_radius=0.150 kind=room bar=1.168x0.137 aspect=8.526 corridor=0.590 room=1.430
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.133 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.153 m), carries it into the room (half side 0.715 m >= 0.651 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.734 m past it), where a bar at its start yaw (along x, 1.168 m long) overlaps the walls of the 0.590 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 143833 nodes expanded)
name: piano_test_064
bounds: [-0.865, -0.865, 2.849, 2.706]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [2.469, 0.000]
object: {name: bar, shape: {box: [1.168, 0.137, 0.100]}, start: [1.565, -0.207], mass: 0.3}
goal: {center: [-0.000, 1.599], size: [0.570, 0.300]}
obstacles:
  - {shape: {box: [2.084, 0.100, 0.300]}, pose: [1.757, -0.345]}
  - {shape: {box: [2.084, 0.100, 0.300]}, pose: [1.757, 0.345]}
  - {shape: {box: [0.100, 0.590, 0.300]}, pose: [2.749, 0.000]}
  - {shape: {box: [0.100, 0.520, 0.300]}, pose: [0.765, -0.555]}
  - {shape: {box: [0.100, 0.520, 0.300]}, pose: [0.765, 0.555]}
  - {shape: {box: [1.630, 0.100, 0.300]}, pose: [-0.000, -0.765]}
  - {shape: {box: [0.100, 1.630, 0.300]}, pose: [-0.765, 0.000]}
  - {shape: {box: [0.520, 0.100, 0.300]}, pose: [0.555, 0.765]}
  - {shape: {box: [0.520, 0.100, 0.300]}, pose: [-0.555, 0.765]}
  - {shape: {box: [0.100, 1.841, 0.300]}, pose: [0.345, 1.636]}
  - {shape: {box: [0.100, 1.841, 0.300]}, pose: [-0.345, 1.636]}
  - {shape: {box: [0.790, 0.100, 0.300]}, pose: [-0.000, 2.606]}
