# sofa_dev_007: orientation dev problem of `regrasp scenes --family sofa --set dev`. The 2-DoF twin.
# sofa seed 8: agent_radius=0.170 box=0.695x0.333 doorway=0.430 wall=0.185 yaw=1.337 rooms=1.722+1.595x1.722
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.664 m along y, more than the 0.430 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.732 m) puts it wholly past the wall
name: sofa_dev_007_2dof
bounds: [-1.930, -1.011, 1.872, 1.011]
robot: robots/disc_agent_r170.urdf
agent_start: [0.377, -0.376]
object: {name: bar, shape: {box: [0.695, 0.333, 0.100]}, start: [0.861, 0.211, 1.337], mass: 0.3}
goal: {center: [-0.883, 0.182], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.702, 0.100, 0.300]}, pose: [-0.029, 0.911]}
  - {shape: {box: [3.702, 0.100, 0.300]}, pose: [-0.029, -0.911]}
  - {shape: {box: [0.100, 1.722, 0.300]}, pose: [1.772, -0.000]}
  - {shape: {box: [0.100, 1.722, 0.300]}, pose: [-1.830, -0.000]}
  - {shape: {box: [0.185, 0.464, 0.300]}, pose: [-0.093, 0.629]}
  - {shape: {box: [0.185, 0.828, 0.300]}, pose: [-0.093, -0.447]}
