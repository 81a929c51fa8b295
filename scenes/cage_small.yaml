# Cage-Small: a 0.9 m stick stands between two columns of posts. The columns are 0.2 m apart, too
# narrow for the agent (0.30 m), and the cage stands on the bottom edge, so the stick can only slide
# out upwards, pulled at its top end. No regrasp is needed, but the stick's motion and the grasps that
# work are limited.
name: cage_small
bounds: [-1.2, -1.3, 1.2, 1.3]
robot: ../robots/disc_agent.urdf
agent_start: [0.6, -0.8]
object:
  shape: {box: [0.1, 0.9, 0.1]}
  start: [-0.3, -0.75]
goal: {center: [0.7, 0.5], size: [0.3, 0.3]}
obstacles:
  - {shape: {cylinder: [0.05, 0.3]}, pose: [-0.45, -1.1]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [-0.45, -0.75]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [-0.45, -0.4]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [-0.15, -1.1]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [-0.15, -0.75]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [-0.15, -0.4]}
