schema: autocop/adaptations@1
provenance:
  autocop: 0.1.0
  command: learn
  inputs:
  - file: options.yaml
    sha256: a43d590097d15fa35f189750f4629e26de7626d9f0423ace4a86cddd565a4e4b
  - file: warehouse.qtable.json
    sha256: f9094436670288b8843ec587507a352169df8e3f5299d2fc1374bf214e13ae58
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
- context: Context_0_1_true
  state: [0, 1, true]
  actions: [south, east, south, east, pickup]
  q: -0.847652
  best_atomic_q: -0.847652
  count: 259
- context: Context_0_2_true
  state: [0, 2, true]
  actions: [south, south, east, pickup]
  q: 0.244922
  best_atomic_q: 0.253413
  count: 28
- context: Context_0_3_true
  state: [0, 3, true]
  actions: [south, south, pickup]
  q: 2.024351
  best_atomic_q: 0.841487
  count: 4
- context: Context_1_0_true
  state: [1, 0, true]
  actions: [east, east, south, east, pickup]
  q: -0.861577
  best_atomic_q: -0.847777
  count: 23
- context: Context_1_1_false
  state: [1, 1, false]
  actions: [south, south, south, dropoff]
  q: 2.36
  best_atomic_q: 0.8016
  count: 2
- context: Context_1_1_true
  state: [1, 1, true]
  actions: [east, south, east, pickup]
  q: 0.253914
  best_atomic_q: 0.253914
  count: 315
- context: Context_1_2_false
  state: [1, 2, false]
  actions: [south, west, south, south, dropoff]
  q: 0.416
  best_atomic_q: -0.447277
  count: 2
- context: Context_1_2_true
  state: [1, 2, true]
  actions: [south, east, pickup]
  q: 2.089856
  best_atomic_q: 2.089856
  count: 376
- context: Context_1_3_false
  state: [1, 3, false]
  actions: [south, south, west, west, south, dropoff]
  q: -0.7504
  best_atomic_q: -0.754093
  count: 14
- context: Context_1_3_true
  state: [1, 3, true]
  actions: [south, pickup]
  q: 5.148988
  best_atomic_q: 5.149743
  count: 35
- context: Context_1_4_false
  state: [1, 4, false]
  actions: [west, west, south, west, south, south, dropoff]
  q: -1.45024
  best_atomic_q: -1.100988
  count: 1
- context: Context_1_4_true
  state: [1, 4, true]
  actions: [west, south, pickup]
  q: 2.024351
  best_atomic_q: 0.63858
  count: 1
- context: Context_2_0_false
  state: [2, 0, false]
  actions: [east, south, south, dropoff]
  q: 2.36
  best_atomic_q: 0.885553
  count: 4
- context: Context_2_0_true
  state: [2, 0, true]
  actions: [east, east, east, pickup]
  q: 0.242813
  best_atomic_q: 0.170732
  count: 11
- context: Context_2_1_false
  state: [2, 1, false]
  actions: [south, south, dropoff]
  q: 5.6
  best_atomic_q: 5.6
  count: 44
- context: Context_2_1_true
  state: [2, 1, true]
  actions: [east, east, pickup]
  q: 2.08961
  best_atomic_q: 2.089855
  count: 47
- context: Context_2_2_false
  state: [2, 2, false]
  actions: [west, south, south, dropoff]
  q: 2.36
  best_atomic_q: 2.359999
  count: 24
- context: Context_2_2_true
  state: [2, 2, true]
  actions: [east, pickup]
  q: 5.14976
  best_atomic_q: 5.14976
  count: 496
- context: Context_2_3_false
  state: [2, 3, false]
  actions: [south, west, west, south, dropoff]
  q: 0.416
  best_atomic_q: 0.416
  count: 256
- context: Context_2_4_false
  state: [2, 4, false]
  actions: [west, south, west, west, south, dropoff]
  q: -0.7504
  best_atomic_q: -0.754148
  count: 11
- context: Context_2_4_true
  state: [2, 4, true]
  actions: [west, pickup]
  q: 5.144046
  best_atomic_q: 5.139535
  count: 18
- context: Context_3_0_false
  state: [3, 0, false]
  actions: [east, south, dropoff]
  q: 5.6
  best_atomic_q: 5.46339
  count: 20
- context: Context_3_0_true
  state: [3, 0, true]
  actions: [north, east, east, east, pickup]
  q: -0.873854
  best_atomic_q: -0.693688
  count: 1
- context: Context_3_1_false
  state: [3, 1, false]
  actions: [south, dropoff]
  q: 11.0
  best_atomic_q: 11.0
  count: 467
- context: Context_3_1_true
  state: [3, 1, true]
  actions: [north, east, east, pickup]
  q: 0.225262
  best_atomic_q: 0.070421
  count: 3
- context: Context_3_2_false
  state: [3, 2, false]
  actions: [west, south, dropoff]
  q: 5.6
  best_atomic_q: 5.6
  count: 350
- context: Context_3_2_true
  state: [3, 2, true]
  actions: [north, east, pickup]
  q: 2.073206
  best_atomic_q: 2.084213
  count: 16
- context: Context_3_3_false
  state: [3, 3, false]
  actions: [west, west, south, dropoff]
  q: 2.36
  best_atomic_q: 2.36
  count: 304
- context: Context_3_3_true
  state: [3, 3, true]
  actions: [north, pickup]
  q: 5.144046
  best_atomic_q: 5.144038
  count: 28
- context: Context_3_4_false
  state: [3, 4, false]
  actions: [west, west, west, south, dropoff]
  q: 0.416
  best_atomic_q: 0.377103
  count: 12
- context: Context_3_4_true
  state: [3, 4, true]
  actions: [west, north, pickup]
  q: 2.036797
  best_atomic_q: 1.407335
  count: 1
- context: Context_4_0_false
  state: [4, 0, false]
  actions: [east, dropoff]
  q: 11.0
  best_atomic_q: 10.637254
  count: 22
- context: Context_4_2_false
  state: [4, 2, false]
  actions: [west, dropoff]
  q: 11.0
  best_atomic_q: 11.0
  count: 71
- context: Context_4_2_true
  state: [4, 2, true]
  actions: [north, north, east, pickup]
  q: 0.210244
  best_atomic_q: -0.23234
  count: 1
- context: Context_4_3_false
  state: [4, 3, false]
  actions: [west, west, dropoff]
  q: 5.6
  best_atomic_q: 5.599999
  count: 27
- context: Context_4_4_false
  state: [4, 4, false]
  actions: [west, west, west, dropoff]
  q: 2.36
  best_atomic_q: 0.844973
  count: 5
