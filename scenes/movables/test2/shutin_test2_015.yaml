# shutin_test2_015: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000022: agent_radius=0.250 kind=corner corner=0.708 room=3.700x2.500
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_015
bounds: [-1.850, -1.250, 1.850, 1.250]
robot: robots/disc_agent_r250.urdf
agent_start: [1.496, 0.896]
object: {name: target, shape: {box: [0.250, 0.250, 0.200]}, start: [-1.504, -0.807]}
goal: {center: [0.226, 0.434], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.798, 0.100, 0.200]}, start: [1.441, 0.492]}   # bar
  - {name: side, shape: {box: [0.100, 0.693, 0.200]}, start: [1.092, 0.893]}   # bar
