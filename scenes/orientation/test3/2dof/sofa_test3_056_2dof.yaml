# sofa_test3_056: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000057: agent_radius=0.120 box=0.749x0.252 doorway=0.338 wall=0.113 yaw=1.441 rooms=1.556+1.649x1.556
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.715 m along y, more than the 0.338 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.688 m) puts it wholly past the wall
name: sofa_test3_056_2dof
bounds: [-1.912, -0.928, 1.706, 0.928]
robot: robots/disc_agent_r120.urdf
agent_start: [0.243, -0.119]
object: {name: bar, shape: {box: [0.749, 0.252, 0.100]}, start: [0.778, 0.171, -1.441], mass: 0.3}
goal: {center: [-0.837, 0.196], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.518, 0.100, 0.300]}, pose: [-0.103, -0.828]}
  - {shape: {box: [3.518, 0.100, 0.300]}, pose: [-0.103, 0.828]}
  - {shape: {box: [0.100, 1.556, 0.300]}, pose: [1.606, 0.000]}
  - {shape: {box: [0.100, 1.556, 0.300]}, pose: [-1.812, 0.000]}
  - {shape: {box: [0.113, 0.805, 0.300]}, pose: [-0.057, -0.376]}
  - {shape: {box: [0.113, 0.413, 0.300]}, pose: [-0.057, 0.572]}
