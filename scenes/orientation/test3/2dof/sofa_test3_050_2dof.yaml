# sofa_test3_050: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000051: agent_radius=0.110 box=0.360x0.178 doorway=0.260 wall=0.135 yaw=1.601 rooms=1.180+1.260x1.180
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.344 m along y, more than the 0.260 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.515 m) puts it wholly past the wall
name: sofa_test3_050_2dof
bounds: [-1.545, -0.740, 1.330, 0.740]
robot: robots/disc_agent_r110.urdf
agent_start: [0.505, -0.189]
object: {name: bar, shape: {box: [0.360, 0.178, 0.100]}, start: [0.590, 0.205, -1.601], mass: 0.3}
goal: {center: [-0.665, -0.019], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.775, 0.100, 0.300]}, pose: [-0.108, -0.640]}
  - {shape: {box: [2.775, 0.100, 0.300]}, pose: [-0.108, 0.640]}
  - {shape: {box: [0.100, 1.180, 0.300]}, pose: [1.230, 0.000]}
  - {shape: {box: [0.100, 1.180, 0.300]}, pose: [-1.445, 0.000]}
  - {shape: {box: [0.135, 0.441, 0.300]}, pose: [-0.068, -0.370]}
  - {shape: {box: [0.135, 0.479, 0.300]}, pose: [-0.068, 0.351]}
