# sofa_test2_040: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000041: agent_radius=0.180 box=0.500x0.185 doorway=0.400 wall=0.124 yaw=1.787 rooms=1.384+1.400x1.384
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.477 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.574 m) puts it wholly past the wall
name: sofa_test2_040_2dof
bounds: [-1.674, -0.842, 1.534, 0.842]
robot: robots/disc_agent_r180.urdf
agent_start: [1.049, -0.299]
object: {name: bar, shape: {box: [0.500, 0.185, 0.100]}, start: [0.692, 0.212, -1.787], mass: 0.3}
goal: {center: [-0.724, -0.314], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.108, 0.100, 0.300]}, pose: [-0.070, -0.742]}
  - {shape: {box: [3.108, 0.100, 0.300]}, pose: [-0.070, 0.742]}
  - {shape: {box: [0.100, 1.384, 0.300]}, pose: [1.434, 0.000]}
  - {shape: {box: [0.100, 1.384, 0.300]}, pose: [-1.574, 0.000]}
  - {shape: {box: [0.124, 0.178, 0.300]}, pose: [-0.062, -0.603]}
  - {shape: {box: [0.124, 0.806, 0.300]}, pose: [-0.062, 0.289]}
