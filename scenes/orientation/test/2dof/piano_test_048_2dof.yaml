# piano_test_048: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000054: agent_radius=0.210 kind=room bar=0.911x0.152 aspect=5.993 corridor=0.679 room=1.278
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.606 m past it), where a bar at its start yaw (along x, 0.911 m long) overlaps the walls of the 0.679 m leg: no placement unturned is in the goal
name: piano_test_048_2dof
bounds: [-0.789, -2.360, 2.950, 0.789]
robot: robots/disc_agent_r210.urdf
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
