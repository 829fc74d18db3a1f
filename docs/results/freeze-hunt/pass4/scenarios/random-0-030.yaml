# amco eval scenarios --random 100 --seed 0: course 30 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-030
description: random course 30 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.06, -4.56, 4.56]
base: asphalt
start: [0.0, 0.0, 0.0]
goal: [9.06, -0.71]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: rocks
  rect: [2.12, 7.29, -1.47, 3.6]
  name: bed0-rocks
- material: mulch
  rect: [2.81, 8.03, -1.68, 4.33]
  name: bed1-mulch
- material: mud
  rect: [4.04, 8.54, -3.65, 3.92]
  name: bed2-mud
- material: asphalt
  rect: [7.04, 7.7, -3.65, 3.92]
  name: path2-asphalt
- material: bush
  rect: [5.77, 8.56, -1.53, 1.81]
  name: bed3-bush-looks-sand
  look: sand
- material: asphalt
  rect: [5.77, 8.56, 0.03, 0.9]
  name: path3-asphalt
- material: dirt
  rect: [6.18, 8.85, -0.91, 2.42]
  name: bed4-dirt
obstacles:
- kind: pole
  at: [5.62, -2.81]
- kind: bush
  at: [5.27, 2.63]
lighting: {lux: 10000.0}
