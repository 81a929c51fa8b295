# sofa_test3_064: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000065: agent_radius=0.170 box=0.480x0.151 doorway=0.380 wall=0.104 yaw=1.433 rooms=1.302+1.380x1.302
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.458 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.544 m) puts it wholly past the wall
name: sofa_test3_064_2dof
bounds: [-1.634, -0.801, 1.452, 0.801]
robot: robots/disc_agent_r170.urdf
agent_start: [0.579, 0.367]
object: {name: bar, shape: {box: [0.480, 0.151, 0.100]}, start: [0.651, -0.116, 1.433], mass: 0.3}
goal: {center: [-0.694, 0.127], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.986, 0.100, 0.300]}, pose: [-0.091, 0.701]}
  - {shape: {box: [2.986, 0.100, 0.300]}, pose: [-0.091, -0.701]}
  - {shape: {box: [0.100, 1.302, 0.300]}, pose: [1.352, -0.000]}
  - {shape: {box: [0.100, 1.302, 0.300]}, pose: [-1.534, -0.000]}
  - {shape: {box: [0.104, 0.334, 0.300]}, pose: [-0.052, 0.484]}
  - {shape: {box: [0.104, 0.588, 0.300]}, pose: [-0.052, -0.357]}
