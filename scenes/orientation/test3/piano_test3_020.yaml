# piano_test3_020: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000023: agent_radius=0.250 kind=room bar=1.193x0.143 aspect=8.343 corridor=0.771 room=1.680
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.108 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.128 m), carries it into the room (half side 0.840 m >= 0.714 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.747 m past it), where a bar at its start yaw (along x, 1.193 m long) overlaps the walls of the 0.771 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 247402 nodes expanded)
name: piano_test3_020
bounds: [-3.532, -3.127, 0.990, 0.990]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-3.052, -0.000]
object: {name: bar, shape: {box: [1.193, 0.143, 0.100]}, start: [-2.035, 0.294], mass: 0.3}
goal: {center: [0.000, -1.737], size: [0.751, 0.300]}
obstacles:
  - {shape: {box: [2.642, 0.100, 0.300]}, pose: [-2.161, 0.436]}
  - {shape: {box: [2.642, 0.100, 0.300]}, pose: [-2.161, -0.436]}
  - {shape: {box: [0.100, 0.771, 0.300]}, pose: [-3.432, -0.000]}
  - {shape: {box: [0.100, 0.555, 0.300]}, pose: [-0.890, 0.663]}
  - {shape: {box: [0.100, 0.555, 0.300]}, pose: [-0.890, -0.663]}
  - {shape: {box: [1.880, 0.100, 0.300]}, pose: [0.000, 0.890]}
  - {shape: {box: [0.100, 1.880, 0.300]}, pose: [0.890, -0.000]}
  - {shape: {box: [0.555, 0.100, 0.300]}, pose: [-0.663, -0.890]}
  - {shape: {box: [0.555, 0.100, 0.300]}, pose: [0.663, -0.890]}
  - {shape: {box: [0.100, 2.137, 0.300]}, pose: [-0.436, -1.908]}
  - {shape: {box: [0.100, 2.137, 0.300]}, pose: [0.436, -1.908]}
  - {shape: {box: [0.971, 0.100, 0.300]}, pose: [0.000, -3.027]}
