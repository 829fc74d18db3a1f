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
  - mech_dusk
  - mech_dusk_control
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
runs:
- started: '2026-12-21T19:41:46'
  executor: process
  workers: 2
  address: null
  to_run: 210
  skipped: 0
  software:
    commit: 23cbcb9b89d3
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T19:59:46'
  wall_s: 1079.68
  ran: 29
  errors: 0
  interrupted: true
- started: '2026-12-21T20:18:49'
  executor: process
  workers: 2
  address: null
  to_run: 181
  skipped: 29
  software:
    commit: 5056d1d87749
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-21T21:49:58'
  wall_s: 5469.19
  ran: 181
  errors: 0
  interrupted: false
