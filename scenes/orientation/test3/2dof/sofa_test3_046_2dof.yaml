# sofa_test3_046: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000047: agent_radius=0.160 box=0.460x0.150 doorway=0.360 wall=0.219 yaw=1.436 rooms=1.272+1.360x1.272
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.439 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.649 m) puts it wholly past the wall
name: sofa_test3_046_2dof
bounds: [-1.422, -0.786, 1.729, 0.786]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.253, -0.143]
object: {name: bar, shape: {box: [0.460, 0.150, 0.100]}, start: [-0.636, 0.232, 1.436], mass: 0.3}
goal: {center: [0.799, 0.289], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.051, 0.100, 0.300]}, pose: [0.154, -0.686]}
  - {shape: {box: [3.051, 0.100, 0.300]}, pose: [0.154, 0.686]}
  - {shape: {box: [0.100, 1.272, 0.300]}, pose: [-1.322, 0.000]}
  - {shape: {box: [0.100, 1.272, 0.300]}, pose: [1.629, 0.000]}
  - {shape: {box: [0.219, 0.745, 0.300]}, pose: [0.110, -0.264]}
  - {shape: {box: [0.219, 0.167, 0.300]}, pose: [0.110, 0.553]}
