# sofa_test2_054: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000055: agent_radius=0.170 box=0.480x0.224 doorway=0.380 wall=0.277 yaw=1.672 rooms=1.422+1.380x1.422
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.458 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.717 m) puts it wholly past the wall
name: sofa_test2_054_2dof
bounds: [-1.807, -0.861, 1.572, 0.861]
robot: robots/disc_agent_r170.urdf
agent_start: [0.539, -0.058]
object: {name: bar, shape: {box: [0.480, 0.224, 0.100]}, start: [0.711, 0.409, 1.672], mass: 0.3}
goal: {center: [-0.867, 0.150], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.279, 0.100, 0.300]}, pose: [-0.118, 0.761]}
  - {shape: {box: [3.279, 0.100, 0.300]}, pose: [-0.118, -0.761]}
  - {shape: {box: [0.100, 1.422, 0.300]}, pose: [1.472, -0.000]}
  - {shape: {box: [0.100, 1.422, 0.300]}, pose: [-1.707, -0.000]}
  - {shape: {box: [0.277, 0.371, 0.300]}, pose: [-0.139, 0.526]}
  - {shape: {box: [0.277, 0.671, 0.300]}, pose: [-0.139, -0.376]}
