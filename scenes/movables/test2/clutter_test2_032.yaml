# clutter_test2_032: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000041: agent_radius=0.160 movables=5 room=4.103x2.828
# feasible by reference: reference: 1 blocker(s) parked; m1 to (-0.06, 0.28)
name: clutter_test2_032
bounds: [-2.052, -1.414, 2.052, 1.414]
robot: robots/disc_agent_r160.urdf
agent_start: [1.584, 0.328]
object: {name: target, shape: {cylinder: [0.104, 0.200]}, start: [1.208, -0.737]}
goal: {center: [-1.608, -0.640], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.351, 0.273, 0.200]}, start: [-0.058, -0.959]}   # box
  - {name: m2, shape: {box: [0.159, 0.391, 0.200]}, start: [-1.676, -0.105]}   # box
  - {name: m3, shape: {box: [0.533, 0.082, 0.200]}, start: [-1.214, 1.361]}   # bar
  - {name: m4, shape: {cylinder: [0.146, 0.200]}, start: [1.109, 0.378]}   # cylinder
  - {name: m5, shape: {box: [0.175, 0.345, 0.200]}, start: [0.240, 1.008]}   # box
