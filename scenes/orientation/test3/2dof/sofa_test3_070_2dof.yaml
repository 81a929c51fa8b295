# sofa_test3_070: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000071: agent_radius=0.120 box=0.951x0.339 doorway=0.380 wall=0.278 yaw=1.675 rooms=1.822+1.851x1.822
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.908 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.954 m) puts it wholly past the wall
name: sofa_test3_070_2dof
bounds: [-2.279, -1.061, 1.972, 1.061]
robot: robots/disc_agent_r120.urdf
agent_start: [0.517, -0.648]
object: {name: bar, shape: {box: [0.951, 0.339, 0.100]}, start: [0.911, 0.153, 1.675], mass: 0.3}
goal: {center: [-1.104, 0.257], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.151, 0.100, 0.300]}, pose: [-0.153, 0.961]}
  - {shape: {box: [4.151, 0.100, 0.300]}, pose: [-0.153, -0.961]}
  - {shape: {box: [0.100, 1.822, 0.300]}, pose: [1.872, -0.000]}
  - {shape: {box: [0.100, 1.822, 0.300]}, pose: [-2.179, -0.000]}
  - {shape: {box: [0.278, 0.464, 0.300]}, pose: [-0.139, 0.679]}
  - {shape: {box: [0.278, 0.978, 0.300]}, pose: [-0.139, -0.422]}
