# sofa_test3_009: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000009: agent_radius=0.210 box=0.560x0.265 doorway=0.460 wall=0.298 yaw=1.564 rooms=1.602+1.460x1.602
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.778 m) puts it wholly past the wall
name: sofa_test3_009_2dof
bounds: [-1.908, -0.951, 1.752, 0.951]
robot: robots/disc_agent_r210.urdf
agent_start: [0.297, -0.413]
object: {name: bar, shape: {box: [0.560, 0.265, 0.100]}, start: [0.801, 0.098, 1.564], mass: 0.3}
goal: {center: [-0.928, -0.370], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.560, 0.100, 0.300]}, pose: [-0.078, 0.851]}
  - {shape: {box: [3.560, 0.100, 0.300]}, pose: [-0.078, -0.851]}
  - {shape: {box: [0.100, 1.602, 0.300]}, pose: [1.652, -0.000]}
  - {shape: {box: [0.100, 1.602, 0.300]}, pose: [-1.808, -0.000]}
  - {shape: {box: [0.298, 0.941, 0.300]}, pose: [-0.149, 0.331]}
  - {shape: {box: [0.298, 0.201, 0.300]}, pose: [-0.149, -0.701]}
