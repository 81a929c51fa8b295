# serpentine_test2_027: generality test2 problem of `regrasp scenes --family serpentine --set test2`.
# serpentine seed 2000027: agent_radius=0.240 corridor=1.18 cell=0.566 shape=stick aspect=5 object=0.059x0.294 corners=6 run=4
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..#######
#   #........#
#   #######..#
#   ########.#
#   #######..#
#   #........#
#   #..#######
#   #.########
#   #..#######
#   #........#
#   #######..#
#   ########.#
#   #######..#
#   #........#
#   #..#######
#   ##########
name: serpentine_test2_027
bounds: [-2.830, -4.811, 2.830, 4.811]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.981, -3.962]
object:
  shape: {box: [0.059, 0.294, 0.200]}
  start: [-1.415, -3.396]
goal: {center: [-1.981, 3.396], size: [0.340, 0.340]}
obstacles:
  - {shape: {box: [5.660, 0.566, 0.4]}, pose: [0.000, -4.528]}
  - {shape: {box: [0.566, 1.132, 0.4]}, pose: [-2.547, -3.679]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [0.849, -3.962]}
  - {shape: {box: [0.566, 2.830, 0.4]}, pose: [2.547, -2.264]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [-0.849, -2.830]}
  - {shape: {box: [4.528, 0.566, 0.4]}, pose: [-0.566, -2.264]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [-0.849, -1.698]}
  - {shape: {box: [0.566, 2.830, 0.4]}, pose: [-2.547, 0.000]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [0.849, -0.566]}
  - {shape: {box: [4.528, 0.566, 0.4]}, pose: [0.566, 0.000]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [0.849, 0.566]}
  - {shape: {box: [0.566, 2.830, 0.4]}, pose: [2.547, 2.264]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [-0.849, 1.698]}
  - {shape: {box: [4.528, 0.566, 0.4]}, pose: [-0.566, 2.264]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [-0.849, 2.830]}
  - {shape: {box: [0.566, 1.132, 0.4]}, pose: [-2.547, 3.679]}
  - {shape: {box: [3.962, 0.566, 0.4]}, pose: [0.849, 3.962]}
  - {shape: {box: [5.660, 0.566, 0.4]}, pose: [0.000, 4.528]}
