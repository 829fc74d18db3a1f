# amco eval scenarios --random 100 --seed 0: course 75 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-075
description: random course 75 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 12.63, -4.75, 4.75]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [9.63, -1.34]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: concrete
  rect: [3.03, 6.78, -1.75, 2.45]
  name: bed0-concrete
- material: mud
  rect: [3.06, 4.22, -1.75, 2.45]
  name: path0-mud
- material: rocks
  rect: [1.73, 6.5, -4.01, 0.57]
  name: bed1-rocks-looks-dirt
  look: dirt
- material: asphalt
  rect: [2.84, 5.64, -4.74, 3.24]
  name: bed2-asphalt-looks-bush
  look: bush
- material: concrete
  rect: [3.0, 7.0, -4.68, 4.48]
  name: bed3-concrete-looks-asphalt
  look: asphalt
- material: grass
  rect: [3.0, 7.0, 1.34, 2.22]
  name: path3-grass
- material: asphalt
  rect: [3.88, 7.37, -3.68, 2.68]
  name: bed4-asphalt-looks-grass
  look: grass
obstacles:
- kind: pole
  at: [3.77, -4.32]
- kind: boulder
  at: [7.22, 3.68]
- kind: tree
  at: [1.52, 4.12]
lighting:
  profile:
  - [0.12, 867.85]
  - [7.65, 12.35]
