# doorways_test2_003: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000003: agent_radius=0.150 doors=6 doorway=0.444 room=1.600x2.044
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_003
bounds: [-5.900, -1.022, 5.900, 1.022]
robot: robots/disc_agent_r150.urdf
agent_start: [-5.417, 0.490]
object: {name: target, shape: {box: [0.225, 0.225, 0.200]}, start: [-5.442, 0.023]}
goal: {center: [5.230, -0.447], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.373, 0.4]}, pose: [-4.250, 0.835]}
  - {shape: {box: [0.100, 1.227, 0.4]}, pose: [-4.250, -0.408]}
  - {shape: {box: [0.100, 0.531, 0.4]}, pose: [-2.550, 0.757]}
  - {shape: {box: [0.100, 1.069, 0.4]}, pose: [-2.550, -0.488]}
  - {shape: {box: [0.100, 0.879, 0.4]}, pose: [-0.850, 0.583]}
  - {shape: {box: [0.100, 0.721, 0.4]}, pose: [-0.850, -0.662]}
  - {shape: {box: [0.100, 0.545, 0.4]}, pose: [0.850, 0.750]}
  - {shape: {box: [0.100, 1.055, 0.4]}, pose: [0.850, -0.494]}
  - {shape: {box: [0.100, 0.984, 0.4]}, pose: [2.550, 0.530]}
  - {shape: {box: [0.100, 0.616, 0.4]}, pose: [2.550, -0.714]}
  - {shape: {box: [0.100, 1.089, 0.4]}, pose: [4.250, 0.478]}
  - {shape: {box: [0.100, 0.511, 0.4]}, pose: [4.250, -0.767]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.384, 0.200]}, start: [-4.250, 0.427]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.384, 0.200]}, start: [-2.550, 0.269]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.644, 0.200]}, start: [-0.980, -0.079]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.384, 0.200]}, start: [0.850, 0.255]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.644, 0.200]}, start: [2.680, -0.184]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.644, 0.200]}, start: [4.380, -0.289]}   # bar
