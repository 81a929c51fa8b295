# sofa_dev_005: orientation dev problem of `regrasp scenes --family sofa --set dev`. The 2-DoF twin.
# sofa seed 6: agent_radius=0.140 box=0.422x0.275 doorway=0.322 wall=0.280 yaw=1.652 rooms=1.432+1.322x1.432
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.403 m along y, more than the 0.322 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.691 m) puts it wholly past the wall
name: sofa_dev_005_2dof
bounds: [-1.752, -0.866, 1.582, 0.866]
robot: robots/disc_agent_r140.urdf
agent_start: [1.112, 0.434]
object: {name: bar, shape: {box: [0.422, 0.275, 0.100]}, start: [0.716, 0.206, 1.652], mass: 0.3}
goal: {center: [-0.841, -0.364], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.234, 0.100, 0.300]}, pose: [-0.085, 0.766]}
  - {shape: {box: [3.234, 0.100, 0.300]}, pose: [-0.085, -0.766]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [1.482, -0.000]}
  - {shape: {box: [0.100, 1.432, 0.300]}, pose: [-1.652, -0.000]}
  - {shape: {box: [0.280, 0.919, 0.300]}, pose: [-0.140, 0.257]}
  - {shape: {box: [0.280, 0.191, 0.300]}, pose: [-0.140, -0.621]}
