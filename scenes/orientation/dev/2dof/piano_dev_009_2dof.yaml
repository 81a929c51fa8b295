# piano_dev_009: orientation dev problem of `regrasp scenes --family piano --set dev`. The 2-DoF twin.
# piano seed 11: agent_radius=0.250 kind=bend bar=1.195x0.142 aspect=8.415 corridor=0.725 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.748 m past it), where a bar at its start yaw (along x, 1.195 m long) overlaps the walls of the 0.725 m leg: no placement unturned is in the goal
name: piano_dev_009_2dof
bounds: [-2.863, -2.560, 0.513, 0.513]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.383, -0.000]
object: {name: bar, shape: {box: [1.195, 0.142, 0.100]}, start: [-1.366, -0.271], mass: 0.3}
goal: {center: [0.000, -1.260], size: [0.705, 0.300]}
obstacles:
  - {shape: {box: [2.451, 0.100, 0.300]}, pose: [-1.588, 0.413]}
  - {shape: {box: [2.451, 0.100, 0.300]}, pose: [-1.588, -0.413]}
  - {shape: {box: [0.100, 0.725, 0.300]}, pose: [-2.763, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.413, 0.413]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.413, -0.413]}
  - {shape: {box: [0.925, 0.100, 0.300]}, pose: [0.000, 0.413]}
  - {shape: {box: [0.100, 0.925, 0.300]}, pose: [0.413, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.413, -0.413]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.413, -0.413]}
  - {shape: {box: [0.100, 2.047, 0.300]}, pose: [-0.413, -1.386]}
  - {shape: {box: [0.100, 2.047, 0.300]}, pose: [0.413, -1.386]}
  - {shape: {box: [0.925, 0.100, 0.300]}, pose: [0.000, -2.460]}
