# sofa_test2_048: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000049: agent_radius=0.200 box=0.571x0.213 doorway=0.440 wall=0.102 yaw=1.361 rooms=1.504+1.471x1.504
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.545 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.587 m) puts it wholly past the wall
name: sofa_test2_048_2dof
bounds: [-1.654, -0.902, 1.723, 0.902]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.599, -0.422]
object: {name: bar, shape: {box: [0.571, 0.213, 0.100]}, start: [-0.752, 0.218, 1.361], mass: 0.3}
goal: {center: [0.737, 0.214], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.277, 0.100, 0.300]}, pose: [0.035, -0.802]}
  - {shape: {box: [3.277, 0.100, 0.300]}, pose: [0.035, 0.802]}
  - {shape: {box: [0.100, 1.504, 0.300]}, pose: [-1.554, 0.000]}
  - {shape: {box: [0.100, 1.504, 0.300]}, pose: [1.623, 0.000]}
  - {shape: {box: [0.102, 0.746, 0.300]}, pose: [0.051, -0.379]}
  - {shape: {box: [0.102, 0.318, 0.300]}, pose: [0.051, 0.593]}
