# piano_test_048: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000054: agent_radius=0.210 kind=room bar=0.911x0.152 aspect=5.993 corridor=0.679 room=1.278
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.087 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.107 m), carries it into the room (half side 0.639 m >= 0.582 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.606 m past it), where a bar at its start yaw (along x, 0.911 m long) overlaps the walls of the 0.679 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 129599 nodes expanded)
name: piano_test_048
bounds: [-0.789, -2.360, 2.950, 0.789]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [2.510, -0.000]
object: {name: bar, shape: {box: [0.911, 0.152, 0.100]}, start: [1.674, 0.244], mass: 0.3}
goal: {center: [-0.000, -1.395], size: [0.659, 0.300]}
obstacles:
  - {shape: {box: [2.261, 0.100, 0.300]}, pose: [1.769, 0.390]}
  - {shape: {box: [2.261, 0.100, 0.300]}, pose: [1.769, -0.390]}
  - {shape: {box: [0.100, 0.679, 0.300]}, pose: [2.850, -0.000]}
  - {shape: {box: [0.100, 0.399, 0.300]}, pose: [0.689, 0.539]}
  - {shape: {box: [0.100, 0.399, 0.300]}, pose: [0.689, -0.539]}
  - {shape: {box: [1.478, 0.100, 0.300]}, pose: [-0.000, 0.689]}
  - {shape: {box: [0.100, 1.478, 0.300]}, pose: [-0.689, -0.000]}
  - {shape: {box: [0.399, 0.100, 0.300]}, pose: [0.539, -0.689]}
  - {shape: {box: [0.399, 0.100, 0.300]}, pose: [-0.539, -0.689]}
  - {shape: {box: [0.100, 1.571, 0.300]}, pose: [0.390, -1.425]}
  - {shape: {box: [0.100, 1.571, 0.300]}, pose: [-0.390, -1.425]}
  - {shape: {box: [0.879, 0.100, 0.300]}, pose: [-0.000, -2.260]}
