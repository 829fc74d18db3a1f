# Segmenter training ground: a grid of patches of every material of configs/terrains.yaml in normal
# light, on an asphalt base, with obstacles of every kind off the walked line (docs/segmenter.md).
name: segtrain
description: every material in a grid of patches, normal light, obstacles of every kind
bounds: [-3, 22, -6, 6]
base: asphalt
start: [0, 0, 0]
goal: [18, 0]
time_limit_s: 120
stuck_s: 10
patches:
  - {material: water, rect: [2, 4.5, 3, 6]}
  - {material: grass, rect: [4.5, 7, 3, 6]}
  - {material: dirt, rect: [7, 9.5, 3, 6]}
  - {material: water, rect: [9.5, 12, 3, 6]}
  - {material: bush, rect: [12, 14.5, 3, 6]}
  - {material: gravel, rect: [14.5, 17, 3, 6]}
  - {material: water, rect: [17, 22, 3, 6]}
  - {material: sand, rect: [2, 4.5, 1, 3]}
  - {material: rocks, rect: [4.5, 7, 1, 3]}
  - {material: concrete, rect: [7, 9.5, 1, 3]}
  - {material: mulch, rect: [9.5, 12, 1, 3]}
  - {material: grass, rect: [12, 14.5, 1, 3]}
  - {material: mud, rect: [14.5, 17, 1, 3]}
  - {material: concrete, rect: [17, 22, 1, 3]}
  - {material: concrete, rect: [2, 4.5, -1, 1]}
  - {material: gravel, rect: [4.5, 7, -1, 1]}
  - {material: mud, rect: [7, 9.5, -1, 1]}
  - {material: rocks, rect: [9.5, 12, -1, 1]}
  - {material: sand, rect: [12, 14.5, -1, 1]}
  - {material: dirt, rect: [14.5, 17, -1, 1]}
  - {material: bush, rect: [17, 22, -1, 1]}
  - {material: mulch, rect: [2, 4.5, -3, -1]}
  - {material: grass, rect: [4.5, 7, -3, -1]}
  - {material: bush, rect: [7, 9.5, -3, -1]}
  - {material: sand, rect: [9.5, 12, -3, -1]}
  - {material: concrete, rect: [12, 14.5, -3, -1]}
  - {material: rocks, rect: [14.5, 17, -3, -1]}
  - {material: gravel, rect: [17, 22, -3, -1]}
  - {material: dirt, rect: [2, 4.5, -6, -3]}
  - {material: water, rect: [4.5, 7, -6, -3]}
  - {material: mulch, rect: [7, 9.5, -6, -3]}
  - {material: water, rect: [12, 14.5, -6, -3]}
  - {material: grass, rect: [14.5, 17, -6, -3]}
  - {material: sand, rect: [17, 22, -6, -3]}
obstacles:
  - {kind: tree, at: [6.0, 4.5]}
  - {kind: pole, at: [3.5, -4.0]}
  - {kind: bush, at: [10.5, -4.5]}
  - {kind: boulder, at: [8.0, 4.2]}
  - {kind: tree, at: [13.0, -1.5]}
  - {kind: pole, at: [15.5, 1.0]}
  - {kind: boulder, at: [18.0, -2.0]}
  - {kind: bush, at: [16.0, 4.5]}
  - {kind: tree, at: [20.0, 2.5]}
