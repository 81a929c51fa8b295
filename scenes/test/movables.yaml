# Test scene with movables (issue 15): an L-shaped target of two boxes (a compound) and two blockers,
# one a compound of a box and a cylinder. Agent radius 0.15 m. With the blockers fixed the target still
# reaches the goal through the 0.4 m gap between the wall and the bar.
name: movables
bounds: [-1.0, -1.0, 1.0, 1.0]
robot: ../../robots/disc_agent.urdf
agent_start: [-0.6, -0.6]
object:
  name: ell
  shape: {compound: [{box: [0.3, 0.1, 0.1], pose: [0.0, 0.0]}, {box: [0.1, 0.3, 0.1], pose: [0.1, 0.1]}]}
  start: [0.2, -0.5]
goal: {center: [0.5, 0.6], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [1.2, 0.1, 0.3]}, pose: [-0.4, 0.0]}
movables:
  - {name: bar, shape: {box: [0.3, 0.1, 0.1]}, start: [0.75, 0.0]}
  - name: knob
    shape: {compound: [{box: [0.2, 0.2, 0.1], pose: [0.0, 0.0]}, {cylinder: [0.08, 0.1], pose: [0.0, 0.15]}]}
    start: [-0.6, 0.5]
    mass: 0.2
