# shutin_test2_016: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000025: agent_radius=0.160 kind=corner corner=0.551 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_016
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.224, 0.924]
object: {name: target, shape: {box: [0.224, 0.224, 0.200]}, start: [0.024, -0.727]}
goal: {center: [0.919, 0.483], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.641, 0.100, 0.200]}, start: [-1.169, 0.599]}   # bar
  - {name: side, shape: {box: [0.100, 0.536, 0.200]}, start: [-0.899, 0.922]}   # bar
