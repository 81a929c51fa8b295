# sofa_dev_001: orientation dev problem of `regrasp scenes --family sofa --set dev`. The 2-DoF twin.
# sofa seed 2: agent_radius=0.220 box=0.580x0.196 doorway=0.480 wall=0.231 yaw=1.587 rooms=1.514+1.480x1.514
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.721 m) puts it wholly past the wall
name: sofa_dev_001_2dof
bounds: [-1.861, -0.907, 1.664, 0.907]
robot: robots/disc_agent_r220.urdf
agent_start: [1.205, -0.406]
object: {name: bar, shape: {box: [0.580, 0.196, 0.100]}, start: [0.757, 0.008, -1.587], mass: 0.3}
goal: {center: [-0.871, 0.242], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.425, 0.100, 0.300]}, pose: [-0.099, -0.807]}
  - {shape: {box: [3.425, 0.100, 0.300]}, pose: [-0.099, 0.807]}
  - {shape: {box: [0.100, 1.514, 0.300]}, pose: [1.564, 0.000]}
  - {shape: {box: [0.100, 1.514, 0.300]}, pose: [-1.761, 0.000]}
  - {shape: {box: [0.231, 0.759, 0.300]}, pose: [-0.116, -0.378]}
  - {shape: {box: [0.231, 0.275, 0.300]}, pose: [-0.116, 0.619]}
