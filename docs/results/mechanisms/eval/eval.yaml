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
runs:
- started: '2026-12-15T21:36:22'
  executor: process
  workers: 2
  address: null
  to_run: 280
  skipped: 0
  finished: '2026-12-15T22:34:56'
  wall_s: 3513.95
  ran: 280
  errors: 0
  interrupted: false
