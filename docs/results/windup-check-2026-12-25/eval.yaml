plan:
  methods:
  - amco
  - pronav
  - rfc
  scenarios:
  - scenario1
  - scenario2
  - scenario3
  - scenario4
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  - 8
  - 9
  overrides: []
  config_files: []
  quick: false
  track_every: 5
  confidence: 0.95
inputs:
  methods:
    amco: {}
    pronav:
      method.name: pronav
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: pca
    rfc:
      method.name: rfc
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: rfc
  scenarios:
    scenario1: 7cf0c8edbca1d1c5
    scenario2: e271c91c6984618b
    scenario3: e49772d4f9cabd8f
    scenario4: 9006a1c751786e26
runs:
- started: '2026-12-25T12:12:27'
  executor: process
  workers: 2
  address: null
  to_run: 120
  skipped: 0
  software:
    commit: d7b748cc267e
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-25T12:26:51'
  wall_s: 863.32
  ran: 120
  errors: 0
  interrupted: false
