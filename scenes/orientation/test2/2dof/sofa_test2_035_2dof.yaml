# sofa_test2_035: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000036: agent_radius=0.110 box=0.360x0.161 doorway=0.260 wall=0.254 yaw=1.334 rooms=1.160+1.260x1.160
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.344 m along y, more than the 0.260 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.634 m) puts it wholly past the wall
name: sofa_test2_035_2dof
bounds: [-1.310, -0.730, 1.664, 0.730]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.985, 0.224]
object: {name: bar, shape: {box: [0.360, 0.161, 0.100]}, start: [-0.580, 0.100, 1.334], mass: 0.3}
goal: {center: [0.784, -0.065], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.874, 0.100, 0.300]}, pose: [0.177, -0.630]}
  - {shape: {box: [2.874, 0.100, 0.300]}, pose: [0.177, 0.630]}
  - {shape: {box: [0.100, 1.160, 0.300]}, pose: [-1.210, 0.000]}
  - {shape: {box: [0.100, 1.160, 0.300]}, pose: [1.564, 0.000]}
  - {shape: {box: [0.254, 0.385, 0.300]}, pose: [0.127, -0.387]}
  - {shape: {box: [0.254, 0.515, 0.300]}, pose: [0.127, 0.323]}
