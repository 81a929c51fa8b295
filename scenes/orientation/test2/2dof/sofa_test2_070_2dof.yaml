# sofa_test2_070: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000072: agent_radius=0.200 box=0.855x0.315 doorway=0.440 wall=0.230 yaw=1.387 rooms=1.838+1.755x1.838
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.817 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.857 m) puts it wholly past the wall
name: sofa_test2_070_2dof
bounds: [-2.135, -1.069, 1.988, 1.069]
robot: robots/disc_agent_r200.urdf
agent_start: [1.500, 0.359]
object: {name: bar, shape: {box: [0.855, 0.315, 0.100]}, start: [0.919, -0.055, -1.387], mass: 0.3}
goal: {center: [-1.007, -0.325], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.023, 0.100, 0.300]}, pose: [-0.073, -0.969]}
  - {shape: {box: [4.023, 0.100, 0.300]}, pose: [-0.073, 0.969]}
  - {shape: {box: [0.100, 1.838, 0.300]}, pose: [1.888, 0.000]}
  - {shape: {box: [0.100, 1.838, 0.300]}, pose: [-2.035, 0.000]}
  - {shape: {box: [0.230, 0.374, 0.300]}, pose: [-0.115, -0.732]}
  - {shape: {box: [0.230, 1.024, 0.300]}, pose: [-0.115, 0.407]}
