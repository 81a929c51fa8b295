# sofa_test_055: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000056: agent_radius=0.180 box=0.534x0.314 doorway=0.409 wall=0.205 yaw=1.778 rooms=1.624+1.434x1.624
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.510 m along y, more than the 0.409 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.672 m) puts it wholly past the wall
name: sofa_test_055_2dof
bounds: [-1.789, -0.962, 1.774, 0.962]
robot: robots/disc_agent_r180.urdf
agent_start: [1.135, -0.012]
object: {name: bar, shape: {box: [0.534, 0.314, 0.100]}, start: [0.812, 0.456, -1.778], mass: 0.3}
goal: {center: [-0.822, 0.482], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.463, 0.100, 0.300]}, pose: [-0.007, -0.862]}
  - {shape: {box: [3.463, 0.100, 0.300]}, pose: [-0.007, 0.862]}
  - {shape: {box: [0.100, 1.624, 0.300]}, pose: [1.674, 0.000]}
  - {shape: {box: [0.100, 1.624, 0.300]}, pose: [-1.689, 0.000]}
  - {shape: {box: [0.205, 1.090, 0.300]}, pose: [-0.103, -0.267]}
  - {shape: {box: [0.205, 0.126, 0.300]}, pose: [-0.103, 0.749]}
