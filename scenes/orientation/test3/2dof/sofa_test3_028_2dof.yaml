# sofa_test3_028: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000029: agent_radius=0.110 box=0.893x0.308 doorway=0.395 wall=0.188 yaw=1.633 rooms=1.724+1.793x1.724
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.853 m along y, more than the 0.395 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.835 m) puts it wholly past the wall
name: sofa_test3_028_2dof
bounds: [-1.874, -1.012, 2.131, 1.012]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.796, 0.566]
object: {name: bar, shape: {box: [0.893, 0.308, 0.100]}, start: [-0.862, -0.100, -1.633], mass: 0.3}
goal: {center: [0.985, 0.426], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.905, 0.100, 0.300]}, pose: [0.128, 0.912]}
  - {shape: {box: [3.905, 0.100, 0.300]}, pose: [0.128, -0.912]}
  - {shape: {box: [0.100, 1.724, 0.300]}, pose: [-1.774, -0.000]}
  - {shape: {box: [0.100, 1.724, 0.300]}, pose: [2.031, -0.000]}
  - {shape: {box: [0.188, 0.239, 0.300]}, pose: [0.094, 0.743]}
  - {shape: {box: [0.188, 1.091, 0.300]}, pose: [0.094, -0.317]}
