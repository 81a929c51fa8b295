# piano_test2_055: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000061: agent_radius=0.130 kind=bend bar=0.713x0.145 aspect=4.917 corridor=0.514 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.507 m past it), where a bar at its start yaw (along x, 0.713 m long) overlaps the walls of the 0.514 m leg: no placement unturned is in the goal
name: piano_test2_055_2dof
bounds: [-2.289, -0.407, 0.407, 2.009]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.929, 0.000]
object: {name: bar, shape: {box: [0.713, 0.145, 0.100]}, start: [-1.272, 0.165], mass: 0.3}
goal: {center: [0.000, 0.914], size: [0.494, 0.300]}
obstacles:
  - {shape: {box: [1.982, 0.100, 0.300]}, pose: [-1.248, -0.307]}
  - {shape: {box: [1.982, 0.100, 0.300]}, pose: [-1.248, 0.307]}
  - {shape: {box: [0.100, 0.514, 0.300]}, pose: [-2.189, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.307, -0.307]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.307, 0.307]}
  - {shape: {box: [0.714, 0.100, 0.300]}, pose: [0.000, -0.307]}
  - {shape: {box: [0.100, 0.714, 0.300]}, pose: [0.307, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.307, 0.307]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.307, 0.307]}
  - {shape: {box: [0.100, 1.602, 0.300]}, pose: [-0.307, 1.058]}
  - {shape: {box: [0.100, 1.602, 0.300]}, pose: [0.307, 1.058]}
  - {shape: {box: [0.714, 0.100, 0.300]}, pose: [0.000, 1.909]}
