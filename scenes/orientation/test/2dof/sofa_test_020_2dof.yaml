# sofa_test_020: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000020: agent_radius=0.190 box=0.520x0.233 doorway=0.420 wall=0.246 yaw=1.598 rooms=1.494+1.420x1.494
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.497 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.706 m) puts it wholly past the wall
name: sofa_test_020_2dof
bounds: [-1.644, -0.897, 1.816, 0.897]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.123, -0.324]
object: {name: bar, shape: {box: [0.520, 0.233, 0.100]}, start: [-0.747, 0.192, -1.598], mass: 0.3}
goal: {center: [0.856, -0.334], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.360, 0.100, 0.300]}, pose: [0.086, 0.797]}
  - {shape: {box: [3.360, 0.100, 0.300]}, pose: [0.086, -0.797]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [-1.544, -0.000]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [1.716, -0.000]}
  - {shape: {box: [0.246, 0.871, 0.300]}, pose: [0.123, 0.312]}
  - {shape: {box: [0.246, 0.203, 0.300]}, pose: [0.123, -0.646]}
