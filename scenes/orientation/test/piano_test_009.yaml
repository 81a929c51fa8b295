# piano_test_009: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000010: agent_radius=0.140 kind=room bar=1.134x0.162 aspect=7.000 corridor=0.529 room=1.566
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.067 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.087 m), carries it into the room (half side 0.783 m >= 0.642 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.717 m past it), where a bar at its start yaw (along x, 1.134 m long) overlaps the walls of the 0.529 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 194026 nodes expanded)
name: piano_test_009
bounds: [-3.056, -2.960, 0.933, 0.933]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-2.686, -0.000]
object: {name: bar, shape: {box: [1.134, 0.162, 0.100]}, start: [-1.809, -0.164], mass: 0.3}
goal: {center: [0.000, -1.650], size: [0.509, 0.300]}
obstacles:
  - {shape: {box: [2.223, 0.100, 0.300]}, pose: [-1.895, 0.315]}
  - {shape: {box: [2.223, 0.100, 0.300]}, pose: [-1.895, -0.315]}
  - {shape: {box: [0.100, 0.529, 0.300]}, pose: [-2.956, -0.000]}
  - {shape: {box: [0.100, 0.619, 0.300]}, pose: [-0.833, 0.574]}
  - {shape: {box: [0.100, 0.619, 0.300]}, pose: [-0.833, -0.574]}
  - {shape: {box: [1.766, 0.100, 0.300]}, pose: [0.000, 0.833]}
  - {shape: {box: [0.100, 1.766, 0.300]}, pose: [0.833, -0.000]}
  - {shape: {box: [0.619, 0.100, 0.300]}, pose: [-0.574, -0.833]}
  - {shape: {box: [0.619, 0.100, 0.300]}, pose: [0.574, -0.833]}
  - {shape: {box: [0.100, 2.027, 0.300]}, pose: [-0.315, -1.797]}
  - {shape: {box: [0.100, 2.027, 0.300]}, pose: [0.315, -1.797]}
  - {shape: {box: [0.729, 0.100, 0.300]}, pose: [0.000, -2.860]}
