# piano_test2_025: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000029: agent_radius=0.220 kind=room bar=1.113x0.250 aspect=4.452 corridor=0.778 room=1.696
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.068 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.088 m), carries it into the room (half side 0.848 m >= 0.728 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.707 m past it), where a bar at its start yaw (along x, 1.113 m long) overlaps the walls of the 0.778 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 247586 nodes expanded)
name: piano_test2_025
bounds: [-0.998, -0.998, 3.260, 3.022]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [2.810, 0.000]
object: {name: bar, shape: {box: [1.113, 0.250, 0.100]}, start: [1.864, -0.244], mass: 0.3}
goal: {center: [-0.000, 1.705], size: [0.758, 0.300]}
obstacles:
  - {shape: {box: [2.362, 0.100, 0.300]}, pose: [2.029, -0.439]}
  - {shape: {box: [2.362, 0.100, 0.300]}, pose: [2.029, 0.439]}
  - {shape: {box: [0.100, 0.778, 0.300]}, pose: [3.160, 0.000]}
  - {shape: {box: [0.100, 0.559, 0.300]}, pose: [0.898, -0.669]}
  - {shape: {box: [0.100, 0.559, 0.300]}, pose: [0.898, 0.669]}
  - {shape: {box: [1.896, 0.100, 0.300]}, pose: [-0.000, -0.898]}
  - {shape: {box: [0.100, 1.896, 0.300]}, pose: [-0.898, 0.000]}
  - {shape: {box: [0.559, 0.100, 0.300]}, pose: [0.669, 0.898]}
  - {shape: {box: [0.559, 0.100, 0.300]}, pose: [-0.669, 0.898]}
  - {shape: {box: [0.100, 2.024, 0.300]}, pose: [0.439, 1.860]}
  - {shape: {box: [0.100, 2.024, 0.300]}, pose: [-0.439, 1.860]}
  - {shape: {box: [0.978, 0.100, 0.300]}, pose: [-0.000, 2.922]}
