# shutin_test2_038: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000056: agent_radius=0.240 kind=corner corner=0.651 room=3.560x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_038
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [1.454, 0.874]
object: {name: target, shape: {box: [0.181, 0.181, 0.200]}, start: [-0.381, -0.732]}
goal: {center: [-0.636, 0.315], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.741, 0.100, 0.200]}, start: [1.399, 0.499]}   # bar
  - {name: side, shape: {box: [0.100, 0.636, 0.200]}, start: [1.079, 0.872]}   # bar
