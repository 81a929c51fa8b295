# piano_test_054: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000061: agent_radius=0.230 kind=room bar=0.968x0.190 aspect=5.095 corridor=0.735 room=1.580
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.065 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.085 m), carries it into the room (half side 0.790 m >= 0.641 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.634 m past it), where a bar at its start yaw (along x, 0.968 m long) overlaps the walls of the 0.735 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 236396 nodes expanded)
name: piano_test_054
bounds: [-0.940, -2.597, 3.078, 0.940]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.618, -0.000]
object: {name: bar, shape: {box: [0.968, 0.190, 0.100]}, start: [1.734, -0.252], mass: 0.3}
goal: {center: [-0.000, -1.574], size: [0.715, 0.300]}
obstacles:
  - {shape: {box: [2.238, 0.100, 0.300]}, pose: [1.909, 0.418]}
  - {shape: {box: [2.238, 0.100, 0.300]}, pose: [1.909, -0.418]}
  - {shape: {box: [0.100, 0.735, 0.300]}, pose: [2.978, -0.000]}
  - {shape: {box: [0.100, 0.523, 0.300]}, pose: [0.840, 0.629]}
  - {shape: {box: [0.100, 0.523, 0.300]}, pose: [0.840, -0.629]}
  - {shape: {box: [1.780, 0.100, 0.300]}, pose: [-0.000, 0.840]}
  - {shape: {box: [0.100, 1.780, 0.300]}, pose: [-0.840, -0.000]}
  - {shape: {box: [0.523, 0.100, 0.300]}, pose: [0.629, -0.840]}
  - {shape: {box: [0.523, 0.100, 0.300]}, pose: [-0.629, -0.840]}
  - {shape: {box: [0.100, 1.657, 0.300]}, pose: [0.418, -1.619]}
  - {shape: {box: [0.100, 1.657, 0.300]}, pose: [-0.418, -1.619]}
  - {shape: {box: [0.935, 0.100, 0.300]}, pose: [-0.000, -2.497]}
