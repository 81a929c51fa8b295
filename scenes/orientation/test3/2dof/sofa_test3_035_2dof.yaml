# sofa_test3_035: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000036: agent_radius=0.240 box=0.620x0.203 doorway=0.520 wall=0.102 yaw=1.472 rooms=1.582+1.520x1.582
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.612 m) puts it wholly past the wall
name: sofa_test3_035_2dof
bounds: [-1.772, -0.941, 1.732, 0.941]
robot: robots/disc_agent_r240.urdf
agent_start: [0.391, -0.359]
object: {name: bar, shape: {box: [0.620, 0.203, 0.100]}, start: [0.791, 0.130, 1.472], mass: 0.3}
goal: {center: [-0.762, 0.083], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.404, 0.100, 0.300]}, pose: [-0.020, 0.841]}
  - {shape: {box: [3.404, 0.100, 0.300]}, pose: [-0.020, -0.841]}
  - {shape: {box: [0.100, 1.582, 0.300]}, pose: [1.632, -0.000]}
  - {shape: {box: [0.100, 1.582, 0.300]}, pose: [-1.672, -0.000]}
  - {shape: {box: [0.102, 0.448, 0.300]}, pose: [-0.051, 0.567]}
  - {shape: {box: [0.102, 0.614, 0.300]}, pose: [-0.051, -0.484]}
