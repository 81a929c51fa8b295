# sofa_test2_025: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000026: agent_radius=0.100 box=0.518x0.275 doorway=0.357 wall=0.291 yaw=1.822 rooms=1.412+1.418x1.412
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.495 m along y, more than the 0.357 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.750 m) puts it wholly past the wall
name: sofa_test2_025_2dof
bounds: [-1.562, -0.856, 1.859, 0.856]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.635, -0.464]
object: {name: bar, shape: {box: [0.518, 0.275, 0.100]}, start: [-0.706, 0.258, 1.822], mass: 0.3}
goal: {center: [0.900, 0.348], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.321, 0.100, 0.300]}, pose: [0.148, -0.756]}
  - {shape: {box: [3.321, 0.100, 0.300]}, pose: [0.148, 0.756]}
  - {shape: {box: [0.100, 1.412, 0.300]}, pose: [-1.462, 0.000]}
  - {shape: {box: [0.100, 1.412, 0.300]}, pose: [1.759, 0.000]}
  - {shape: {box: [0.291, 0.876, 0.300]}, pose: [0.146, -0.268]}
  - {shape: {box: [0.291, 0.180, 0.300]}, pose: [0.146, 0.616]}
