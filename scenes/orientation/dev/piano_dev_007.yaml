# piano_dev_007: orientation dev problem of `regrasp scenes --family piano --set dev`.
# piano seed 8: agent_radius=0.160 kind=room bar=1.167x0.168 aspect=6.946 corridor=0.623 room=1.462
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.115 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.135 m), carries it into the room (half side 0.731 m >= 0.669 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.734 m past it), where a bar at its start yaw (along x, 1.167 m long) overlaps the walls of the 0.623 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 146219 nodes expanded)
name: piano_dev_007
bounds: [-0.881, -0.881, 3.154, 2.930]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [2.764, 0.000]
object: {name: bar, shape: {box: [1.167, 0.168, 0.100]}, start: [1.851, 0.208], mass: 0.3}
goal: {center: [-0.000, 1.615], size: [0.603, 0.300]}
obstacles:
  - {shape: {box: [2.373, 0.100, 0.300]}, pose: [1.918, -0.362]}
  - {shape: {box: [2.373, 0.100, 0.300]}, pose: [1.918, 0.362]}
  - {shape: {box: [0.100, 0.623, 0.300]}, pose: [3.054, 0.000]}
  - {shape: {box: [0.100, 0.520, 0.300]}, pose: [0.781, -0.571]}
  - {shape: {box: [0.100, 0.520, 0.300]}, pose: [0.781, 0.571]}
  - {shape: {box: [1.662, 0.100, 0.300]}, pose: [-0.000, -0.781]}
  - {shape: {box: [0.100, 1.662, 0.300]}, pose: [-0.781, 0.000]}
  - {shape: {box: [0.520, 0.100, 0.300]}, pose: [0.571, 0.781]}
  - {shape: {box: [0.520, 0.100, 0.300]}, pose: [-0.571, 0.781]}
  - {shape: {box: [0.100, 2.049, 0.300]}, pose: [0.362, 1.755]}
  - {shape: {box: [0.100, 2.049, 0.300]}, pose: [-0.362, 1.755]}
  - {shape: {box: [0.823, 0.100, 0.300]}, pose: [-0.000, 2.830]}
