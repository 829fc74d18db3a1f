# Terrain library of the PyBullet simulator. Each material has its AMCO terrain type (label),
# physics and a procedural look. A scenario patch names a material, may borrow another's look
# (`look:`) and may override any physics value (`physics:`), e.g. wet sand: sand's look, much softer.
#
# physics:
#   friction     lateral friction coefficient of the ground
#   stiffness    contact stiffness of Bullet's soft contact; null = rigid. Soft grounds are thick boxes.
#                Measured foot sinkage with the A1 trotting: 700/150 → 2 cm, 300/60 → 4 cm,
#                150/40 → 8 cm, 60/15 → 13 cm (sunk); damping matters as much as stiffness
#   damping      contact damping (N·s/m), with stiffness
#   drag         horizontal drag on each lower leg (N·s/m) while the foot is below drag_height
#   drag_height  height of vegetation / depth of mud that drags the legs (m)
#   bumps        amplitude (m) of static bumps (a heightfield) on rigid ground; 0 = flat. Soft ground
#                is always flat: Bullet's soft contacts let feet tunnel through heightfields
#   bump_scale   typical size (m) of a bump
#   jitter       relative per-seed jitter of friction, stiffness, damping and drag
# look: base colour (RGB), pattern, contrast and tile size (m) of the tiled texture

materials:
  concrete:
    label: stable
    physics: {friction: 0.9, stiffness: null, damping: null, drag: 0.0, drag_height: 0.0, bumps: 0.0, bump_scale: 0.2, jitter: 0.1}
    look: {color: [152, 150, 145], pattern: concrete, contrast: 0.10, tile_m: 1.0}
  asphalt:
    label: stable
    physics: {friction: 0.85, stiffness: null, damping: null, drag: 0.0, drag_height: 0.0, bumps: 0.0, bump_scale: 0.2, jitter: 0.1}
    look: {color: [72, 72, 75], pattern: speckle, contrast: 0.25, tile_m: 0.8}
  sand:
    label: granular
    physics: {friction: 0.55, stiffness: 700.0, damping: 150.0, drag: 2.0, drag_height: 0.03, bumps: 0.0, bump_scale: 0.2, jitter: 0.15}
    look: {color: [212, 190, 142], pattern: ripples, contrast: 0.12, tile_m: 1.2}
  dirt:
    label: granular
    physics: {friction: 0.7, stiffness: 1500.0, damping: 200.0, drag: 0.0, drag_height: 0.0, bumps: 0.0, bump_scale: 0.3, jitter: 0.15}
    look: {color: [118, 84, 56], pattern: mottled, contrast: 0.18, tile_m: 1.5}
  gravel:
    label: granular
    physics: {friction: 0.6, stiffness: null, damping: null, drag: 0.0, drag_height: 0.0, bumps: 0.015, bump_scale: 0.08, jitter: 0.15}
    look: {color: [140, 130, 118], pattern: pebbles, contrast: 0.35, tile_m: 0.6}
  mulch:
    label: granular
    physics: {friction: 0.65, stiffness: 1200.0, damping: 180.0, drag: 1.0, drag_height: 0.04, bumps: 0.0, bump_scale: 0.15, jitter: 0.15}
    look: {color: [104, 62, 36], pattern: chips, contrast: 0.35, tile_m: 0.8}
  mud:
    label: granular
    physics: {friction: 0.45, stiffness: 300.0, damping: 60.0, drag: 6.0, drag_height: 0.05, bumps: 0.0, bump_scale: 0.2, jitter: 0.15}
    look: {color: [84, 64, 44], pattern: wet, contrast: 0.15, tile_m: 1.5}
  rocks:
    label: poor_foothold
    physics: {friction: 0.8, stiffness: null, damping: null, drag: 0.0, drag_height: 0.0, bumps: 0.045, bump_scale: 0.15, jitter: 0.15}
    look: {color: [128, 124, 116], pattern: stones, contrast: 0.45, tile_m: 1.0}
  grass:
    label: high_resistance
    physics: {friction: 0.75, stiffness: 4000.0, damping: 200.0, drag: 6.0, drag_height: 0.12, bumps: 0.0, bump_scale: 0.2, jitter: 0.15}
    look: {color: [72, 132, 52], pattern: blades, contrast: 0.35, tile_m: 0.6}
  bush:
    label: high_resistance
    physics: {friction: 0.75, stiffness: 3000.0, damping: 200.0, drag: 14.0, drag_height: 0.25, bumps: 0.0, bump_scale: 0.2, jitter: 0.15}
    look: {color: [44, 92, 38], pattern: leaves, contrast: 0.5, tile_m: 0.8}
  water:
    label: water
    physics: {friction: 0.3, stiffness: 150.0, damping: 40.0, drag: 25.0, drag_height: 0.15, bumps: 0.0, bump_scale: 0.2, jitter: 0.1}
    look: {color: [62, 92, 128], pattern: water, contrast: 0.12, tile_m: 2.0}
