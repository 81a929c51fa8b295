# piano_test_037: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000042: agent_radius=0.150 kind=room bar=1.085x0.247 aspect=4.393 corridor=0.677 room=1.526
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.110 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.130 m), carries it into the room (half side 0.763 m >= 0.672 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.693 m past it), where a bar at its start yaw (along x, 1.085 m long) overlaps the walls of the 0.677 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 180104 nodes expanded)
name: piano_test_037
bounds: [-0.913, -0.913, 3.020, 2.624]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [2.640, 0.000]
object: {name: bar, shape: {box: [1.085, 0.247, 0.100]}, start: [1.778, 0.195], mass: 0.3}
goal: {center: [-0.000, 1.606], size: [0.657, 0.300]}
obstacles:
  - {shape: {box: [2.207, 0.100, 0.300]}, pose: [1.867, -0.389]}
  - {shape: {box: [2.207, 0.100, 0.300]}, pose: [1.867, 0.389]}
  - {shape: {box: [0.100, 0.677, 0.300]}, pose: [2.920, 0.000]}
  - {shape: {box: [0.100, 0.525, 0.300]}, pose: [0.813, -0.601]}
  - {shape: {box: [0.100, 0.525, 0.300]}, pose: [0.813, 0.601]}
  - {shape: {box: [1.726, 0.100, 0.300]}, pose: [-0.000, -0.813]}
  - {shape: {box: [0.100, 1.726, 0.300]}, pose: [-0.813, 0.000]}
  - {shape: {box: [0.525, 0.100, 0.300]}, pose: [0.601, 0.813]}
  - {shape: {box: [0.525, 0.100, 0.300]}, pose: [-0.601, 0.813]}
  - {shape: {box: [0.100, 1.711, 0.300]}, pose: [0.389, 1.619]}
  - {shape: {box: [0.100, 1.711, 0.300]}, pose: [-0.389, 1.619]}
  - {shape: {box: [0.877, 0.100, 0.300]}, pose: [-0.000, 2.524]}
