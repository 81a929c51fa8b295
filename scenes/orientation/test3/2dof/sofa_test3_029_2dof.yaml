# sofa_test3_029: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000030: agent_radius=0.200 box=0.564x0.192 doorway=0.440 wall=0.237 yaw=1.317 rooms=1.466+1.464x1.466
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.539 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.719 m) puts it wholly past the wall
name: sofa_test3_029_2dof
bounds: [-1.851, -0.883, 1.616, 0.883]
robot: robots/disc_agent_r200.urdf
agent_start: [0.422, 0.452]
object: {name: bar, shape: {box: [0.564, 0.192, 0.100]}, start: [0.733, -0.115, 1.317], mass: 0.3}
goal: {center: [-0.869, -0.236], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.367, 0.100, 0.300]}, pose: [-0.118, 0.783]}
  - {shape: {box: [3.367, 0.100, 0.300]}, pose: [-0.118, -0.783]}
  - {shape: {box: [0.100, 1.466, 0.300]}, pose: [1.516, -0.000]}
  - {shape: {box: [0.100, 1.466, 0.300]}, pose: [-1.751, -0.000]}
  - {shape: {box: [0.237, 0.749, 0.300]}, pose: [-0.119, 0.359]}
  - {shape: {box: [0.237, 0.277, 0.300]}, pose: [-0.119, -0.595]}
