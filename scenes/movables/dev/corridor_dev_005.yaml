# corridor_dev_005: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 5: agent_radius=0.200 boxes=5 corridor=0.568x3.104
# INFEASIBLE by construction: box3 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_dev_005
bounds: [-3.506, -2.908, 3.506, 2.908]
robot: robots/disc_agent_r200.urdf
agent_start: [2.811, 1.786]
object: {name: target, shape: {cylinder: [0.202, 0.200]}, start: [3.157, 0.903]}
goal: {center: [-2.396, -1.802], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.518, 2.624, 0.4]}, pose: [0.439, -1.596]}
  - {shape: {box: [1.518, 2.624, 0.4]}, pose: [0.439, 1.596]}
  - {shape: {box: [0.200, 2.574, 0.4]}, pose: [-0.420, -1.621]}
  - {shape: {box: [0.200, 2.574, 0.4]}, pose: [-0.420, 1.621]}
  - {shape: {box: [1.386, 2.624, 0.4]}, pose: [-1.213, -1.596]}
  - {shape: {box: [1.386, 2.624, 0.4]}, pose: [-1.213, 1.596]}
movables:
  - {name: box1, shape: {box: [0.508, 0.508, 0.200]}, start: [0.646, 0.000]}   # box
  - {name: box2, shape: {box: [0.508, 0.508, 0.200]}, start: [0.079, 0.000]}   # box
  - {name: box3, shape: {box: [0.196, 0.664, 0.200]}, start: [-0.420, 0.000]}   # box
  - {name: box4, shape: {box: [0.508, 0.508, 0.200]}, start: [-0.879, 0.000]}   # box
  - {name: box5, shape: {box: [0.508, 0.508, 0.200]}, start: [-1.465, 0.000]}   # box
