# amco eval scenarios --random 100 --seed 0: course 22 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-022
description: random course 22 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 14.08, -3.2, 3.2]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [11.08, -0.66]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: mulch
  rect: [1.77, 4.41, -2.65, 2.18]
  name: bed0-mulch-looks-asphalt
  look: asphalt
- material: gravel
  rect: [2.65, 5.55, -1.89, 2.65]
  name: bed1-gravel-looks-mud
  look: mud
- material: dirt
  rect: [2.65, 5.55, -0.99, -0.18]
  name: path1-dirt
obstacles:
- kind: bush
  at: [8.2, -1.3]
- kind: tree
  at: [8.47, 0.81]
- kind: boulder
  at: [8.75, -0.04]
lighting: {lux: 10000.0}
