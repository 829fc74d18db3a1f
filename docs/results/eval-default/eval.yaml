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
runs:
- started: '2026-12-15T20:50:38'
  executor: process
  workers: 2
  address: null
  to_run: 280
  skipped: 0
  finished: '2026-12-15T21:34:43'
  wall_s: 2645.13
  ran: 280
  errors: 0
  interrupted: false
