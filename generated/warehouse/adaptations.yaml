schema: autocop/adaptations@1
provenance:
  autocop: 0.1.0
  command: learn
  inputs:
  - file: options.yaml
    sha256: a43d590097d15fa35f189750f4629e26de7626d9f0423ace4a86cddd565a4e4b
  - file: warehouse.qtable.json
    sha256: 94a22ccd19ec78c75a6e82943d3b72eaecb1945f16b6d68f6b449b5042d0d1ec
  parameters:
    sim: warehouse
    episodes: 600
    alpha: 0.1
    gamma: 0.6
    epsilon: 0.2
    intra_option: true
    match_options: true
    option_init: mean_return
    tolerance: 0.05
    select: best-value
    decision_cost: 1.0
    gate_rollouts: 30
    interrupt: true
  seed: 0
sim:
  sim: warehouse
  params:
    size: 5
    start: [0, 0]
    packages:
    - [2, 3]
    desk: [4, 1]
    walls: []
    max_ticks: 200
    reward_delivery: 20.0
    reward_pickup: 10.0
    reward_wrong: -10.0
    reward_step: -1.0
actions: [north, south, east, west, pickup, dropoff]
qtable: qtable.json
selection:
  select: best-value
  decision_cost: 1.0
  gate_rollouts: 30
adaptations:
- context: Context_0_0_true
  state: [0, 0, true]
  actions: [east, south, east, south, east, pickup]
  q: -2.555233
  best_atomic_q: -3.155228
  count: 228
  path:
  - [0, 0, true]
  - [0, 1, true]
  - [1, 1, true]
  - [1, 2, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_0_1_true
  state: [0, 1, true]
  actions: [south, east, east, south, pickup]
  q: -1.925389
  best_atomic_q: -2.501337
  count: 12
  path:
  - [0, 1, true]
  - [1, 1, true]
  - [1, 2, true]
  - [1, 3, true]
  - [2, 3, true]
- context: Context_0_2_true
  state: [0, 2, true]
  actions: [east, south, south, pickup]
  q: -0.835464
  best_atomic_q: -1.475926
  count: 3
  path:
  - [0, 2, true]
  - [0, 3, true]
  - [1, 3, true]
  - [2, 3, true]
- context: Context_0_3_true
  state: [0, 3, true]
  actions: [south, south, pickup]
  q: 0.940894
  best_atomic_q: -1.090578
  count: 4
  path:
  - [0, 3, true]
  - [1, 3, true]
  - [2, 3, true]
- context: Context_1_0_true
  state: [1, 0, true]
  actions: [south, east, east, east, pickup]
  q: -1.925389
  best_atomic_q: -2.525412
  count: 4
  path:
  - [1, 0, true]
  - [2, 0, true]
  - [2, 1, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_1_1_true
  state: [1, 1, true]
  actions: [east, east, south, pickup]
  q: -0.875686
  best_atomic_q: -1.475686
  count: 15
  path:
  - [1, 1, true]
  - [1, 2, true]
  - [1, 3, true]
  - [2, 3, true]
- context: Context_1_2_true
  state: [1, 2, true]
  actions: [east, south, pickup]
  q: 0.873856
  best_atomic_q: 0.273856
  count: 16
  path:
  - [1, 2, true]
  - [1, 3, true]
  - [2, 3, true]
- context: Context_1_3_false
  state: [1, 3, false]
  actions: [south, south, west, west, south, dropoff]
  q: -1.7504
  best_atomic_q: -3.173475
  count: 14
  path:
  - [1, 3, false]
  - [2, 3, false]
  - [3, 3, false]
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_1_3_true
  state: [1, 3, true]
  actions: [south, pickup]
  q: 3.78976
  best_atomic_q: 3.18976
  count: 35
  path:
  - [1, 3, true]
  - [2, 3, true]
- context: Context_2_0_false
  state: [2, 0, false]
  actions: [east, south, south, dropoff]
  q: 1.36
  best_atomic_q: -2.072561
  count: 4
  path:
  - [2, 0, false]
  - [2, 1, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_2_0_true
  state: [2, 0, true]
  actions: [east, east, east, pickup]
  q: -0.875648
  best_atomic_q: -1.476309
  count: 11
  path:
  - [2, 0, true]
  - [2, 1, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_2_1_false
  state: [2, 1, false]
  actions: [south, south, dropoff]
  q: 4.6
  best_atomic_q: 4.0
  count: 44
  path:
  - [2, 1, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_2_1_true
  state: [2, 1, true]
  actions: [east, east, pickup]
  q: 0.873856
  best_atomic_q: 0.273856
  count: 47
  path:
  - [2, 1, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_2_2_false
  state: [2, 2, false]
  actions: [west, south, south, dropoff]
  q: 1.36
  best_atomic_q: 0.76
  count: 24
  path:
  - [2, 2, false]
  - [2, 1, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_2_2_true
  state: [2, 2, true]
  actions: [east, pickup]
  q: 3.78976
  best_atomic_q: 3.18976
  count: 496
  path:
  - [2, 2, true]
  - [2, 3, true]
- context: Context_2_3_false
  state: [2, 3, false]
  actions: [south, west, west, south, dropoff]
  q: -0.584
  best_atomic_q: -1.184
  count: 256
  path:
  - [2, 3, false]
  - [3, 3, false]
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_2_4_false
  state: [2, 4, false]
  actions: [west, south, west, west, south, dropoff]
  q: -1.7504
  best_atomic_q: -2.890548
  count: 11
  path:
  - [2, 4, false]
  - [2, 3, false]
  - [3, 3, false]
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_0_false
  state: [3, 0, false]
  actions: [east, south, dropoff]
  q: 4.6
  best_atomic_q: 3.039649
  count: 20
  path:
  - [3, 0, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_1_false
  state: [3, 1, false]
  actions: [south, dropoff]
  q: 10.0
  best_atomic_q: 9.4
  count: 467
  path:
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_2_false
  state: [3, 2, false]
  actions: [west, south, dropoff]
  q: 4.6
  best_atomic_q: 4.0
  count: 350
  path:
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_2_true
  state: [3, 2, true]
  actions: [east, north, pickup]
  q: 0.987386
  best_atomic_q: -2.447451
  count: 1
  path:
  - [3, 2, true]
  - [3, 3, true]
  - [2, 3, true]
- context: Context_3_3_false
  state: [3, 3, false]
  actions: [west, west, south, dropoff]
  q: 1.36
  best_atomic_q: 0.76
  count: 304
  path:
  - [3, 3, false]
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_3_true
  state: [3, 3, true]
  actions: [north, pickup]
  q: 3.960054
  best_atomic_q: 2.519844
  count: 28
  path:
  - [3, 3, true]
  - [2, 3, true]
- context: Context_3_4_false
  state: [3, 4, false]
  actions: [west, south, west, west, dropoff]
  q: -0.584
  best_atomic_q: -2.105555
  count: 1
  path:
  - [3, 4, false]
  - [3, 3, false]
  - [4, 3, false]
  - [4, 2, false]
  - [4, 1, false]
- context: Context_4_0_false
  state: [4, 0, false]
  actions: [east, dropoff]
  q: 10.0
  best_atomic_q: 7.907429
  count: 22
  path:
  - [4, 0, false]
  - [4, 1, false]
- context: Context_4_2_false
  state: [4, 2, false]
  actions: [west, dropoff]
  q: 10.0
  best_atomic_q: 9.377827
  count: 71
  path:
  - [4, 2, false]
  - [4, 1, false]
- context: Context_4_3_false
  state: [4, 3, false]
  actions: [west, west, dropoff]
  q: 4.6
  best_atomic_q: 3.940933
  count: 27
  path:
  - [4, 3, false]
  - [4, 2, false]
  - [4, 1, false]
rejected: []
unchecked: []
