# piano_test2_044: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000049: agent_radius=0.120 kind=room bar=0.809x0.084 aspect=9.631 corridor=0.426 room=1.070
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.082 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.102 m), carries it into the room (half side 0.535 m >= 0.453 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.555 m past it), where a bar at its start yaw (along x, 0.809 m long) overlaps the walls of the 0.426 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 87620 nodes expanded)
name: piano_test2_044
bounds: [-0.685, -2.255, 2.247, 0.685]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [1.897, -0.000]
object: {name: bar, shape: {box: [0.809, 0.084, 0.100]}, start: [1.203, -0.151], mass: 0.3}
goal: {center: [-0.000, -1.240], size: [0.406, 0.300]}
obstacles:
  - {shape: {box: [1.662, 0.100, 0.300]}, pose: [1.366, 0.263]}
  - {shape: {box: [1.662, 0.100, 0.300]}, pose: [1.366, -0.263]}
  - {shape: {box: [0.100, 0.426, 0.300]}, pose: [2.147, -0.000]}
  - {shape: {box: [0.100, 0.422, 0.300]}, pose: [0.585, 0.424]}
  - {shape: {box: [0.100, 0.422, 0.300]}, pose: [0.585, -0.424]}
  - {shape: {box: [1.270, 0.100, 0.300]}, pose: [-0.000, 0.585]}
  - {shape: {box: [0.100, 1.270, 0.300]}, pose: [-0.585, -0.000]}
  - {shape: {box: [0.422, 0.100, 0.300]}, pose: [0.424, -0.585]}
  - {shape: {box: [0.422, 0.100, 0.300]}, pose: [-0.424, -0.585]}
  - {shape: {box: [0.100, 1.570, 0.300]}, pose: [0.263, -1.320]}
  - {shape: {box: [0.100, 1.570, 0.300]}, pose: [-0.263, -1.320]}
  - {shape: {box: [0.626, 0.100, 0.300]}, pose: [-0.000, -2.155]}
