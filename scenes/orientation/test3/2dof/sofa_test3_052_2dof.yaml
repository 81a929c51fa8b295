# sofa_test3_052: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000053: agent_radius=0.170 box=0.480x0.180 doorway=0.380 wall=0.295 yaw=1.810 rooms=1.348+1.380x1.348
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.458 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.735 m) puts it wholly past the wall
name: sofa_test3_052_2dof
bounds: [-1.498, -0.824, 1.825, 0.824]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.229, -0.214]
object: {name: bar, shape: {box: [0.480, 0.180, 0.100]}, start: [-0.674, -0.029, 1.810], mass: 0.3}
goal: {center: [0.885, 0.222], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.223, 0.100, 0.300]}, pose: [0.163, -0.724]}
  - {shape: {box: [3.223, 0.100, 0.300]}, pose: [0.163, 0.724]}
  - {shape: {box: [0.100, 1.348, 0.300]}, pose: [-1.398, 0.000]}
  - {shape: {box: [0.100, 1.348, 0.300]}, pose: [1.725, 0.000]}
  - {shape: {box: [0.295, 0.706, 0.300]}, pose: [0.148, -0.321]}
  - {shape: {box: [0.295, 0.262, 0.300]}, pose: [0.148, 0.543]}
