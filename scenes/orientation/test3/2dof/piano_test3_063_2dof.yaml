# piano_test3_063: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000070: agent_radius=0.170 kind=bend bar=0.759x0.091 aspect=8.341 corridor=0.533 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.529 m past it), where a bar at its start yaw (along x, 0.759 m long) overlaps the walls of the 0.533 m leg: no placement unturned is in the goal
name: piano_test3_063_2dof
bounds: [-2.393, -1.836, 0.417, 0.417]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.993, -0.000]
object: {name: bar, shape: {box: [0.759, 0.091, 0.100]}, start: [-1.273, -0.201], mass: 0.3}
goal: {center: [0.000, -0.946], size: [0.513, 0.300]}
obstacles:
  - {shape: {box: [2.076, 0.100, 0.300]}, pose: [-1.305, 0.317]}
  - {shape: {box: [2.076, 0.100, 0.300]}, pose: [-1.305, -0.317]}
  - {shape: {box: [0.100, 0.533, 0.300]}, pose: [-2.293, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.317, 0.317]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.317, -0.317]}
  - {shape: {box: [0.733, 0.100, 0.300]}, pose: [0.000, 0.317]}
  - {shape: {box: [0.100, 0.733, 0.300]}, pose: [0.317, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.317, -0.317]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.317, -0.317]}
  - {shape: {box: [0.100, 1.419, 0.300]}, pose: [-0.317, -0.976]}
  - {shape: {box: [0.100, 1.419, 0.300]}, pose: [0.317, -0.976]}
  - {shape: {box: [0.733, 0.100, 0.300]}, pose: [0.000, -1.736]}
