# sofa_test2_027: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000028: agent_radius=0.130 box=0.601x0.226 doorway=0.300 wall=0.269 yaw=1.374 rooms=1.432+1.501x1.432
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.574 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.770 m) puts it wholly past the wall
name: sofa_test2_027_2dof
bounds: [-1.582, -0.866, 1.920, 0.866]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.296, 0.424]
object: {name: bar, shape: {box: [0.601, 0.226, 0.100]}, start: [-0.716, -0.009, 1.374], mass: 0.3}
goal: {center: [0.920, -0.037], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.402, 0.100, 0.300]}, pose: [0.169, -0.766]}
  - {shape: {box: [3.402, 0.100, 0.300]}, pose: [0.169, 0.766]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [-1.482, 0.000]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [1.820, 0.000]}
  - {shape: {box: [0.269, 0.529, 0.300]}, pose: [0.135, -0.452]}
  - {shape: {box: [0.269, 0.603, 0.300]}, pose: [0.135, 0.415]}
