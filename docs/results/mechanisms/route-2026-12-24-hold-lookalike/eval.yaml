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
  - mech_lookalike
  seeds:
  - 0
  - 1
  - 2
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
    mech_lookalike: 75446046c40bce0a
runs:
- started: '2026-12-24T01:06:38'
  executor: process
  workers: 2
  address: null
  to_run: 21
  skipped: 0
  software:
    commit: fc346e573fa7
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-24T01:10:37'
  wall_s: 239.11
  ran: 21
  errors: 0
  interrupted: false
