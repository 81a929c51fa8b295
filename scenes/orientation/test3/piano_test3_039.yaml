# piano_test3_039: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000042: agent_radius=0.210 kind=room bar=0.867x0.182 aspect=4.764 corridor=0.688 room=1.364
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.066 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.086 m), carries it into the room (half side 0.682 m >= 0.584 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.584 m past it), where a bar at its start yaw (along x, 0.867 m long) overlaps the walls of the 0.688 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 161563 nodes expanded)
name: piano_test3_039
bounds: [-0.832, -0.832, 2.822, 2.602]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [2.382, 0.000]
object: {name: bar, shape: {box: [0.867, 0.182, 0.100]}, start: [1.569, 0.233], mass: 0.3}
goal: {center: [-0.000, 1.416], size: [0.668, 0.300]}
obstacles:
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [1.727, -0.394]}
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [1.727, 0.394]}
  - {shape: {box: [0.100, 0.688, 0.300]}, pose: [2.722, 0.000]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.732, -0.563]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.732, 0.563]}
  - {shape: {box: [1.564, 0.100, 0.300]}, pose: [-0.000, -0.732]}
  - {shape: {box: [0.100, 1.564, 0.300]}, pose: [-0.732, 0.000]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [0.563, 0.732]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [-0.563, 0.732]}
  - {shape: {box: [0.100, 1.770, 0.300]}, pose: [0.394, 1.567]}
  - {shape: {box: [0.100, 1.770, 0.300]}, pose: [-0.394, 1.567]}
  - {shape: {box: [0.888, 0.100, 0.300]}, pose: [-0.000, 2.502]}
