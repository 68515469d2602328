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
    select: tolerance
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
  select: tolerance
  tolerance: 0.05
  margin: 1.0
adaptations:
- context: Context_0_0_true
  state: [0, 0, true]
  actions: [east, south, east, south, east, pickup]
  q: -1.508591
  best_atomic_q: -1.508591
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
  actions: [south, east, south, east, pickup]
  q: -0.847652
  best_atomic_q: -0.847652
  count: 259
  path:
  - [0, 1, true]
  - [1, 1, true]
  - [1, 2, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_0_2_true
  state: [0, 2, true]
  actions: [south, south, east, pickup]
  q: 0.248604
  best_atomic_q: 0.252621
  count: 28
  path:
  - [0, 2, true]
  - [1, 2, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_1_0_true
  state: [1, 0, true]
  actions: [east, east, south, east, pickup]
  q: -0.854312
  best_atomic_q: -0.848012
  count: 23
  path:
  - [1, 0, true]
  - [1, 1, true]
  - [1, 2, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_1_1_true
  state: [1, 1, true]
  actions: [east, south, east, pickup]
  q: 0.253914
  best_atomic_q: 0.253914
  count: 315
  path:
  - [1, 1, true]
  - [1, 2, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_1_2_false
  state: [1, 2, false]
  actions: [south, west, south, south, dropoff]
  q: 0.416
  best_atomic_q: -0.649775
  count: 2
  path:
  - [1, 2, false]
  - [2, 2, false]
  - [2, 1, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_1_2_true
  state: [1, 2, true]
  actions: [south, east, pickup]
  q: 2.089856
  best_atomic_q: 2.089856
  count: 376
  path:
  - [1, 2, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_1_3_false
  state: [1, 3, false]
  actions: [south, south, west, west, south, dropoff]
  q: -0.7504
  best_atomic_q: -0.756654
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
  q: 5.149065
  best_atomic_q: 5.149638
  count: 35
  path:
  - [1, 3, true]
  - [2, 3, true]
- context: Context_1_4_true
  state: [1, 4, true]
  actions: [west, south, pickup]
  q: 2.008986
  best_atomic_q: 0.297397
  count: 1
  path:
  - [1, 4, true]
  - [1, 3, true]
  - [2, 3, true]
- context: Context_2_0_true
  state: [2, 0, true]
  actions: [east, east, east, pickup]
  q: 0.228127
  best_atomic_q: 0.039617
  count: 11
  path:
  - [2, 0, true]
  - [2, 1, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_2_1_false
  state: [2, 1, false]
  actions: [south, south, dropoff]
  q: 5.6
  best_atomic_q: 5.6
  count: 44
  path:
  - [2, 1, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_2_1_true
  state: [2, 1, true]
  actions: [east, east, pickup]
  q: 2.08878
  best_atomic_q: 2.08984
  count: 47
  path:
  - [2, 1, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_2_2_false
  state: [2, 2, false]
  actions: [west, south, south, dropoff]
  q: 2.36
  best_atomic_q: 2.36
  count: 24
  path:
  - [2, 2, false]
  - [2, 1, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_2_2_true
  state: [2, 2, true]
  actions: [east, pickup]
  q: 5.14976
  best_atomic_q: 5.14976
  count: 496
  path:
  - [2, 2, true]
  - [2, 3, true]
- context: Context_2_3_false
  state: [2, 3, false]
  actions: [south, west, west, south, dropoff]
  q: 0.416
  best_atomic_q: 0.416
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
  q: -0.7504
  best_atomic_q: -0.759107
  count: 11
  path:
  - [2, 4, false]
  - [2, 3, false]
  - [3, 3, false]
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_2_4_true
  state: [2, 4, true]
  actions: [west, pickup]
  q: 5.127282
  best_atomic_q: 5.088449
  count: 18
  path:
  - [2, 4, true]
  - [2, 3, true]
- context: Context_3_0_false
  state: [3, 0, false]
  actions: [east, south, dropoff]
  q: 5.6
  best_atomic_q: 5.342944
  count: 20
  path:
  - [3, 0, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_0_true
  state: [3, 0, true]
  actions: [north, east, east, east, pickup]
  q: -0.871234
  best_atomic_q: -0.712604
  count: 1
  path:
  - [3, 0, true]
  - [2, 0, true]
  - [2, 1, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_3_1_false
  state: [3, 1, false]
  actions: [south, dropoff]
  q: 11.0
  best_atomic_q: 11.0
  count: 467
  path:
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_1_true
  state: [3, 1, true]
  actions: [north, east, east, pickup]
  q: 0.205391
  best_atomic_q: -0.172068
  count: 3
  path:
  - [3, 1, true]
  - [2, 1, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_3_2_false
  state: [3, 2, false]
  actions: [west, south, dropoff]
  q: 5.6
  best_atomic_q: 5.6
  count: 350
  path:
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_2_true
  state: [3, 2, true]
  actions: [north, east, pickup]
  q: 2.061658
  best_atomic_q: 2.038286
  count: 16
  path:
  - [3, 2, true]
  - [2, 2, true]
  - [2, 3, true]
- context: Context_3_3_false
  state: [3, 3, false]
  actions: [west, west, south, dropoff]
  q: 2.36
  best_atomic_q: 2.36
  count: 304
  path:
  - [3, 3, false]
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_3_true
  state: [3, 3, true]
  actions: [north, pickup]
  q: 5.139009
  best_atomic_q: 5.13335
  count: 28
  path:
  - [3, 3, true]
  - [2, 3, true]
- context: Context_3_4_false
  state: [3, 4, false]
  actions: [west, west, west, south, dropoff]
  q: 0.416
  best_atomic_q: 0.325641
  count: 12
  path:
  - [3, 4, false]
  - [3, 3, false]
  - [3, 2, false]
  - [3, 1, false]
  - [4, 1, false]
- context: Context_3_4_true
  state: [3, 4, true]
  actions: [west, north, pickup]
  q: 2.008986
  best_atomic_q: 0.363153
  count: 1
  path:
  - [3, 4, true]
  - [3, 3, true]
  - [2, 3, true]
- context: Context_4_2_false
  state: [4, 2, false]
  actions: [west, dropoff]
  q: 11.0
  best_atomic_q: 11.0
  count: 71
  path:
  - [4, 2, false]
  - [4, 1, false]
- context: Context_4_3_false
  state: [4, 3, false]
  actions: [west, west, dropoff]
  q: 5.6
  best_atomic_q: 5.599999
  count: 27
  path:
  - [4, 3, false]
  - [4, 2, false]
  - [4, 1, false]
- context: Context_4_4_false
  state: [4, 4, false]
  actions: [west, west, west, dropoff]
  q: 2.36
  best_atomic_q: -0.205711
  count: 5
  path:
  - [4, 4, false]
  - [4, 3, false]
  - [4, 2, false]
  - [4, 1, false]
