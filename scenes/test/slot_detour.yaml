# A stick (0.8 x 0.06 m) that the agent (radius 0.18 m) pushes into a slot through a thick wall, then
# walks round through two 0.38 m gaps in a cross wall (1 cm clearance each side) to pull it out
# on the far side: 1 regrasp. Passages narrower than a seed-grid cell for the agent centre and the
# carried stick (issue: generality).
name: slot_detour
bounds: [-2.0, -1.5, 2.0, 1.8]
robot: agent_r18.urdf
agent_start: [-1.5, -1.0]
object:
  shape: {box: [0.8, 0.06, 0.1]}
  start: [-1.3, 0.0]
goal: {center: [1.4, 0.0], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [0.4000, 1.4500, 0.4]}, pose: [0.0000, -0.7750]}
  - {shape: {box: [0.4000, 1.1000, 0.4]}, pose: [0.0000, 0.6000]}
  - {shape: {box: [1.3200, 0.1000, 0.4]}, pose: [-1.3400, 1.2000]}
  - {shape: {box: [0.6000, 0.1000, 0.4]}, pose: [0.0000, 1.2000]}
  - {shape: {box: [1.3200, 0.1000, 0.4]}, pose: [1.3400, 1.2000]}
