# Cage (after Simeon et al. 2004): a 0.9 m stick is trapped between two columns of bars (posts of
# radius 0.05 m, 0.2 m apart: the stick fits between them, the agent of radius 0.15 m does not). The agent
# can reach the stick only below the cage, above it, and through one window that crosses the cage, too
# short for the upright stick to leave through. Getting it out takes alternating short moves and
# regrasps: pull it up by its top end inside the window, push it on with a side grasp through the
# window until it shows above the cage, and pull it out at the top (two regrasps).
name: cage
bounds: [-1.2, -2.0, 1.4, 2.0]
robot: ../robots/disc_agent.urdf
agent_start: [0.9, -1.5]
object:
  shape: {box: [0.1, 0.9, 0.1]}
  start: [0.15, -1.20]
goal: {center: [-0.8, 1.1], size: [0.3, 0.3]}
obstacles:
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.00, -1.300]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.30, -1.300]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.00, -1.000]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.30, -1.000]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.00, 0.000]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.30, 0.000]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.00, 0.300]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.30, 0.300]}
