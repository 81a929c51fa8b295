# piano_test3_022: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000025: agent_radius=0.100 kind=room bar=0.698x0.146 aspect=4.781 corridor=0.460 room=1.054
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.499 m past it), where a bar at its start yaw (along x, 0.698 m long) overlaps the walls of the 0.460 m leg: no placement unturned is in the goal
name: piano_test3_022_2dof
bounds: [-2.454, -2.229, 0.677, 0.677]
robot: robots/disc_agent_r100.urdf
agent_start: [-2.124, -0.000]
object: {name: bar, shape: {box: [0.698, 0.146, 0.100]}, start: [-1.505, -0.137], mass: 0.3}
goal: {center: [0.000, -1.176], size: [0.440, 0.300]}
obstacles:
  - {shape: {box: [1.877, 0.100, 0.300]}, pose: [-1.466, 0.280]}
  - {shape: {box: [1.877, 0.100, 0.300]}, pose: [-1.466, -0.280]}
  - {shape: {box: [0.100, 0.460, 0.300]}, pose: [-2.354, -0.000]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [-0.577, 0.429]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [-0.577, -0.429]}
  - {shape: {box: [1.254, 0.100, 0.300]}, pose: [0.000, 0.577]}
  - {shape: {box: [0.100, 1.254, 0.300]}, pose: [0.577, -0.000]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [-0.429, -0.577]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [0.429, -0.577]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [-0.280, -1.303]}
  - {shape: {box: [0.100, 1.552, 0.300]}, pose: [0.280, -1.303]}
  - {shape: {box: [0.660, 0.100, 0.300]}, pose: [0.000, -2.129]}
