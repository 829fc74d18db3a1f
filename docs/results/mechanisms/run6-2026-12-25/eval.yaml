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
  - mech_dusk
  - mech_dusk_control
  - mech_crossclass
  - mech_lookalike
  - mech_gait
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
    mech_dusk: bc4a34de512e5f51
    mech_dusk_control: ac6d4e6ad1c33db3
    mech_crossclass: 391bc1b3a8635680
    mech_lookalike: 75446046c40bce0a
    mech_gait: 43569e3756e6451a
runs:
- started: '2026-12-25T09:29:50'
  executor: process
  workers: 2
  address: null
  to_run: 350
  skipped: 0
  software:
    commit: 6f7f667235a2
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-25T10:18:36'
  wall_s: 2926.47
  ran: 350
  errors: 0
  interrupted: false
