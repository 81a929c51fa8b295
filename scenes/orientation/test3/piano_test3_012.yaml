# piano_test3_012: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000013: agent_radius=0.100 kind=room bar=0.663x0.069 aspect=9.609 corridor=0.371 room=0.954
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.082 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.102 m), carries it into the room (half side 0.477 m >= 0.372 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.482 m past it), where a bar at its start yaw (along x, 0.663 m long) overlaps the walls of the 0.371 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 83221 nodes expanded)
name: piano_test3_012
bounds: [-0.627, -2.208, 2.284, 0.627]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [1.954, -0.000]
object: {name: bar, shape: {box: [0.663, 0.069, 0.100]}, start: [1.353, 0.131], mass: 0.3}
goal: {center: [-0.000, -1.109], size: [0.351, 0.300]}
obstacles:
  - {shape: {box: [1.757, 0.100, 0.300]}, pose: [1.356, 0.236]}
  - {shape: {box: [1.757, 0.100, 0.300]}, pose: [1.356, -0.236]}
  - {shape: {box: [0.100, 0.371, 0.300]}, pose: [2.184, -0.000]}
  - {shape: {box: [0.100, 0.391, 0.300]}, pose: [0.527, 0.381]}
  - {shape: {box: [0.100, 0.391, 0.300]}, pose: [0.527, -0.381]}
  - {shape: {box: [1.154, 0.100, 0.300]}, pose: [-0.000, 0.527]}
  - {shape: {box: [0.100, 1.154, 0.300]}, pose: [-0.527, -0.000]}
  - {shape: {box: [0.391, 0.100, 0.300]}, pose: [0.381, -0.527]}
  - {shape: {box: [0.391, 0.100, 0.300]}, pose: [-0.381, -0.527]}
  - {shape: {box: [0.100, 1.581, 0.300]}, pose: [0.236, -1.267]}
  - {shape: {box: [0.100, 1.581, 0.300]}, pose: [-0.236, -1.267]}
  - {shape: {box: [0.571, 0.100, 0.300]}, pose: [-0.000, -2.108]}
