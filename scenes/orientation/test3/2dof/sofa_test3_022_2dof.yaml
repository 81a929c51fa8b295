# sofa_test3_022: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000023: agent_radius=0.180 box=0.653x0.337 doorway=0.430 wall=0.196 yaw=1.548 rooms=1.722+1.553x1.722
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.624 m along y, more than the 0.430 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.722 m) puts it wholly past the wall
name: sofa_test3_022_2dof
bounds: [-1.899, -1.011, 1.872, 1.011]
robot: robots/disc_agent_r180.urdf
agent_start: [0.675, 0.455]
object: {name: bar, shape: {box: [0.653, 0.337, 0.100]}, start: [0.861, -0.203, 1.548], mass: 0.3}
goal: {center: [-0.872, 0.019], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.671, 0.100, 0.300]}, pose: [-0.013, 0.911]}
  - {shape: {box: [3.671, 0.100, 0.300]}, pose: [-0.013, -0.911]}
  - {shape: {box: [0.100, 1.722, 0.300]}, pose: [1.772, -0.000]}
  - {shape: {box: [0.100, 1.722, 0.300]}, pose: [-1.799, -0.000]}
  - {shape: {box: [0.196, 0.627, 0.300]}, pose: [-0.098, 0.548]}
  - {shape: {box: [0.196, 0.665, 0.300]}, pose: [-0.098, -0.529]}
