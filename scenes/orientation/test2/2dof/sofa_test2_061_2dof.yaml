# sofa_test2_061: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000063: agent_radius=0.200 box=0.704x0.318 doorway=0.440 wall=0.225 yaw=1.622 rooms=1.752+1.604x1.752
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.672 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.777 m) puts it wholly past the wall
name: sofa_test2_061_2dof
bounds: [-1.902, -1.026, 1.979, 1.026]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.365, 0.497]
object: {name: bar, shape: {box: [0.704, 0.318, 0.100]}, start: [-0.876, -0.007, 1.622], mass: 0.3}
goal: {center: [0.927, -0.414], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.781, 0.100, 0.300]}, pose: [0.039, -0.926]}
  - {shape: {box: [3.781, 0.100, 0.300]}, pose: [0.039, 0.926]}
  - {shape: {box: [0.100, 1.752, 0.300]}, pose: [-1.802, 0.000]}
  - {shape: {box: [0.100, 1.752, 0.300]}, pose: [1.879, 0.000]}
  - {shape: {box: [0.225, 0.242, 0.300]}, pose: [0.113, -0.755]}
  - {shape: {box: [0.225, 1.070, 0.300]}, pose: [0.113, 0.341]}
