# sofa_test2_011: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000011: agent_radius=0.240 box=0.620x0.189 doorway=0.520 wall=0.211 yaw=1.537 rooms=1.558+1.520x1.558
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.721 m) puts it wholly past the wall
name: sofa_test2_011_2dof
bounds: [-1.881, -0.929, 1.708, 0.929]
robot: robots/disc_agent_r240.urdf
agent_start: [1.100, 0.393]
object: {name: bar, shape: {box: [0.620, 0.189, 0.100]}, start: [0.779, -0.170, 1.537], mass: 0.3}
goal: {center: [-0.871, 0.048], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.489, 0.100, 0.300]}, pose: [-0.087, 0.829]}
  - {shape: {box: [3.489, 0.100, 0.300]}, pose: [-0.087, -0.829]}
  - {shape: {box: [0.100, 1.558, 0.300]}, pose: [1.608, -0.000]}
  - {shape: {box: [0.100, 1.558, 0.300]}, pose: [-1.781, -0.000]}
  - {shape: {box: [0.211, 0.471, 0.300]}, pose: [-0.106, 0.544]}
  - {shape: {box: [0.211, 0.567, 0.300]}, pose: [-0.106, -0.496]}
