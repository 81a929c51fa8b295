# sofa_test2_043: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000044: agent_radius=0.190 box=0.520x0.285 doorway=0.420 wall=0.160 yaw=1.599 rooms=1.584+1.420x1.584
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.497 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.620 m) puts it wholly past the wall
name: sofa_test2_043_2dof
bounds: [-1.730, -0.942, 1.734, 0.942]
robot: robots/disc_agent_r190.urdf
agent_start: [0.473, -0.517]
object: {name: bar, shape: {box: [0.520, 0.285, 0.100]}, start: [0.792, 0.268, -1.599], mass: 0.3}
goal: {center: [-0.770, -0.055], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.364, 0.100, 0.300]}, pose: [0.002, -0.842]}
  - {shape: {box: [3.364, 0.100, 0.300]}, pose: [0.002, 0.842]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [1.634, 0.000]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [-1.630, 0.000]}
  - {shape: {box: [0.160, 0.527, 0.300]}, pose: [-0.080, -0.529]}
  - {shape: {box: [0.160, 0.637, 0.300]}, pose: [-0.080, 0.474]}
