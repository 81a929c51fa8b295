# piano_test2_058: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000064: agent_radius=0.130 kind=room bar=1.063x0.141 aspect=7.539 corridor=0.527 room=1.488
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.106 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.126 m), carries it into the room (half side 0.744 m >= 0.597 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.682 m past it), where a bar at its start yaw (along x, 1.063 m long) overlaps the walls of the 0.527 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 192455 nodes expanded)
name: piano_test2_058
bounds: [-0.894, -0.894, 3.186, 2.829]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [2.826, 0.000]
object: {name: bar, shape: {box: [1.063, 0.141, 0.100]}, start: [1.995, -0.173], mass: 0.3}
goal: {center: [-0.000, 1.576], size: [0.507, 0.300]}
obstacles:
  - {shape: {box: [2.392, 0.100, 0.300]}, pose: [1.940, -0.314]}
  - {shape: {box: [2.392, 0.100, 0.300]}, pose: [1.940, 0.314]}
  - {shape: {box: [0.100, 0.527, 0.300]}, pose: [3.086, 0.000]}
  - {shape: {box: [0.100, 0.581, 0.300]}, pose: [0.794, -0.554]}
  - {shape: {box: [0.100, 0.581, 0.300]}, pose: [0.794, 0.554]}
  - {shape: {box: [1.688, 0.100, 0.300]}, pose: [-0.000, -0.794]}
  - {shape: {box: [0.100, 1.688, 0.300]}, pose: [-0.794, 0.000]}
  - {shape: {box: [0.581, 0.100, 0.300]}, pose: [0.554, 0.794]}
  - {shape: {box: [0.581, 0.100, 0.300]}, pose: [-0.554, 0.794]}
  - {shape: {box: [0.100, 1.935, 0.300]}, pose: [0.314, 1.712]}
  - {shape: {box: [0.100, 1.935, 0.300]}, pose: [-0.314, 1.712]}
  - {shape: {box: [0.727, 0.100, 0.300]}, pose: [-0.000, 2.729]}
