# amco eval scenarios --random 100 --seed 0: course 42 of seed 0; rerun it with amco navigate --scenario <this file>
name: random-0-042
description: random course 42 of seed 0 (backends/amco_pybullet/random_courses.py)
bounds: [-3.0, 18.41, -3.14, 3.14]
base: concrete
start: [0.0, 0.0, 0.0]
goal: [15.41, 1.19]
time_limit_s: 60.0
stuck_s: 10.0
patches:
- material: bush
  rect: [7.75, 10.32, -2.73, 2.96]
  name: bed0-bush
- material: bush
  rect: [6.0, 8.75, -2.79, 3.05]
  name: bed1-bush-looks-concrete
  look: concrete
obstacles:
- kind: tree
  at: [4.07, 0.06]
- kind: pole
  at: [13.54, -0.81]
- kind: pole
  at: [1.15, 1.4]
- kind: boulder
  at: [13.82, 2.69]
lighting:
  profile:
  - [2.18, 600.73]
  - [10.8, 56.15]
