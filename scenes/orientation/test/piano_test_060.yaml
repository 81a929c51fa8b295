# piano_test_060: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000067: agent_radius=0.230 kind=room bar=0.802x0.089 aspect=9.011 corridor=0.644 room=1.188
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.075 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.095 m), carries it into the room (half side 0.594 m >= 0.512 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.551 m past it), where a bar at its start yaw (along x, 0.802 m long) overlaps the walls of the 0.644 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 121079 nodes expanded)
name: piano_test_060
bounds: [-0.744, -0.744, 2.734, 2.235]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.274, 0.000]
object: {name: bar, shape: {box: [0.802, 0.089, 0.100]}, start: [1.473, -0.258], mass: 0.3}
goal: {center: [-0.000, 1.295], size: [0.624, 0.300]}
obstacles:
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [1.639, -0.372]}
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [1.639, 0.372]}
  - {shape: {box: [0.100, 0.644, 0.300]}, pose: [2.634, 0.000]}
  - {shape: {box: [0.100, 0.372, 0.300]}, pose: [0.644, -0.508]}
  - {shape: {box: [0.100, 0.372, 0.300]}, pose: [0.644, 0.508]}
  - {shape: {box: [1.388, 0.100, 0.300]}, pose: [-0.000, -0.644]}
  - {shape: {box: [0.100, 1.388, 0.300]}, pose: [-0.644, 0.000]}
  - {shape: {box: [0.372, 0.100, 0.300]}, pose: [0.508, 0.644]}
  - {shape: {box: [0.372, 0.100, 0.300]}, pose: [-0.508, 0.644]}
  - {shape: {box: [0.100, 1.491, 0.300]}, pose: [0.372, 1.340]}
  - {shape: {box: [0.100, 1.491, 0.300]}, pose: [-0.372, 1.340]}
  - {shape: {box: [0.844, 0.100, 0.300]}, pose: [-0.000, 2.135]}
