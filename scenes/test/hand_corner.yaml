# A two-finger hand that turns (robots/hand_yaw.urdf: a palm and two fingers 0.14 m apart) and a bar
# 0.6 x 0.1 m in an L-shaped corridor 0.45 m wide (along the bottom, then up the right side): the bar,
# held between the fingers, must turn round the corner. `regrasp info`, `render`, `view` and `replay`
# take it; `regrasp plan` does not plan for a several-shape agent yet (exit 2).
name: hand_corner
bounds: [-1.5, -1.5, 1.5, 1.5]
robot: ../../robots/hand_yaw.urdf
agent_start: [-1.2, -1.275]
object:
  shape: {box: [0.6, 0.1, 0.1]}
  start: [-0.55, -1.275]
  mass: 0.3
goal: {center: [1.275, 0.9], size: [0.3, 0.4]}
obstacles:
  - {shape: {box: [2.55, 2.55, 0.3]}, pose: [-0.225, 0.225]}
