# sofa_test3_014: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000015: agent_radius=0.200 box=0.774x0.277 doorway=0.440 wall=0.125 yaw=1.536 rooms=1.728+1.674x1.728
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.739 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.712 m) puts it wholly past the wall
name: sofa_test3_014_2dof
bounds: [-1.949, -1.014, 1.878, 1.014]
robot: robots/disc_agent_r200.urdf
agent_start: [1.443, -0.610]
object: {name: bar, shape: {box: [0.774, 0.277, 0.100]}, start: [0.864, -0.045, 1.536], mass: 0.3}
goal: {center: [-0.862, -0.112], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.727, 0.100, 0.300]}, pose: [-0.035, 0.914]}
  - {shape: {box: [3.727, 0.100, 0.300]}, pose: [-0.035, -0.914]}
  - {shape: {box: [0.100, 1.728, 0.300]}, pose: [1.778, -0.000]}
  - {shape: {box: [0.100, 1.728, 0.300]}, pose: [-1.849, -0.000]}
  - {shape: {box: [0.125, 0.756, 0.300]}, pose: [-0.063, 0.486]}
  - {shape: {box: [0.125, 0.532, 0.300]}, pose: [-0.063, -0.598]}
