plan:
  methods:
  - amco
  - amco-no-reliability
  - amco-no-history
  - ganav
  - pronav
  - rfc
  - inbuilt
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
    amco-no-reliability:
      method.name: amco-no-reliability
      method.use_reliability: false
    amco-no-history:
      method.name: amco-no-history
      method.maps:
      - general
      - proprio
    ganav:
      method.name: ganav
      method.use_reliability: false
      method.maps:
      - general
      method.gait: trot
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
    inbuilt:
      method.name: inbuilt
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: trot
      method.obstacles: stereo
  scenarios:
    scenario1: 7cf0c8edbca1d1c5
    scenario2: e271c91c6984618b
    scenario3: e49772d4f9cabd8f
    scenario4: 9006a1c751786e26
runs:
- started: '2026-12-25T08:23:28'
  executor: process
  workers: 2
  address: null
  to_run: 28
  skipped: 0
  software:
    commit: 0a27dc42d92d
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-25T08:26:46'
  wall_s: 198.07
  ran: 28
  errors: 0
  interrupted: false
- started: '2026-12-25T08:28:41'
  executor: process
  workers: 2
  address: null
  to_run: 252
  skipped: 28
  software:
    commit: 0a27dc42d92d
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-25T08:59:47'
  wall_s: 1866.64
  ran: 252
  errors: 0
  interrupted: false
