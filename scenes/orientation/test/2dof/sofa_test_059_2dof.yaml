# sofa_test_059: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000060: agent_radius=0.100 box=0.340x0.150 doorway=0.240 wall=0.142 yaw=1.558 rooms=1.140+1.240x1.140
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.325 m along y, more than the 0.240 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.512 m) puts it wholly past the wall
name: sofa_test_059_2dof
bounds: [-1.532, -0.720, 1.290, 0.720]
robot: robots/disc_agent_r100.urdf
agent_start: [0.946, 0.113]
object: {name: bar, shape: {box: [0.340, 0.150, 0.100]}, start: [0.570, -0.280, -1.558], mass: 0.3}
goal: {center: [-0.662, -0.031], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.722, 0.100, 0.300]}, pose: [-0.121, -0.620]}
  - {shape: {box: [2.722, 0.100, 0.300]}, pose: [-0.121, 0.620]}
  - {shape: {box: [0.100, 1.140, 0.300]}, pose: [1.190, 0.000]}
  - {shape: {box: [0.100, 1.140, 0.300]}, pose: [-1.432, 0.000]}
  - {shape: {box: [0.142, 0.419, 0.300]}, pose: [-0.071, -0.361]}
  - {shape: {box: [0.142, 0.481, 0.300]}, pose: [-0.071, 0.329]}
