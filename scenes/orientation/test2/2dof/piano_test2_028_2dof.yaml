# piano_test2_028: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000032: agent_radius=0.130 kind=room bar=0.852x0.204 aspect=4.176 corridor=0.544 room=1.242
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.576 m past it), where a bar at its start yaw (along x, 0.852 m long) overlaps the walls of the 0.544 m leg: no placement unturned is in the goal
name: piano_test2_028_2dof
bounds: [-0.771, -2.428, 2.453, 0.771]
robot: robots/disc_agent_r130.urdf
agent_start: [2.093, -0.000]
object: {name: bar, shape: {box: [0.852, 0.204, 0.100]}, start: [1.367, 0.150], mass: 0.3}
goal: {center: [-0.000, -1.347], size: [0.524, 0.300]}
obstacles:
  - {shape: {box: [1.782, 0.100, 0.300]}, pose: [1.512, 0.322]}
  - {shape: {box: [1.782, 0.100, 0.300]}, pose: [1.512, -0.322]}
  - {shape: {box: [0.100, 0.544, 0.300]}, pose: [2.353, -0.000]}
  - {shape: {box: [0.100, 0.449, 0.300]}, pose: [0.671, 0.497]}
  - {shape: {box: [0.100, 0.449, 0.300]}, pose: [0.671, -0.497]}
  - {shape: {box: [1.442, 0.100, 0.300]}, pose: [-0.000, 0.671]}
  - {shape: {box: [0.100, 1.442, 0.300]}, pose: [-0.671, -0.000]}
  - {shape: {box: [0.449, 0.100, 0.300]}, pose: [0.497, -0.671]}
  - {shape: {box: [0.449, 0.100, 0.300]}, pose: [-0.497, -0.671]}
  - {shape: {box: [0.100, 1.657, 0.300]}, pose: [0.322, -1.450]}
  - {shape: {box: [0.100, 1.657, 0.300]}, pose: [-0.322, -1.450]}
  - {shape: {box: [0.744, 0.100, 0.300]}, pose: [-0.000, -2.328]}
