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
    select: best-value
    decision_cost: 1.0
    gate_rollouts: 30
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
  actions: [south, east, east, south, east, pickup]
  q: -2.555164
  best_atomic_q: -3.155135
  count: 13
- context: Context_0_1_true
  state: [0, 1, true]
  actions: [east, east, south, south, pickup]
  q: -1.925274
  best_atomic_q: -2.52516
  count: 3
- context: Context_0_2_true
  state: [0, 2, true]
  actions: [east, south, south, pickup]
  q: -0.875456
  best_atomic_q: -1.476355
  count: 3
- context: Context_0_3_true
  state: [0, 3, true]
  actions: [south, south, pickup]
  q: 0.874201
  best_atomic_q: 0.266961
  count: 4
- context: Context_1_0_true
  state: [1, 0, true]
  actions: [east, south, east, east, pickup]
  q: -1.925274
  best_atomic_q: -2.525411
  count: 5
- context: Context_1_1_false
  state: [1, 1, false]
  actions: [south, south, south, dropoff]
  q: 1.36
  best_atomic_q: -1.5274
  count: 2
- context: Context_1_1_true
  state: [1, 1, true]
  actions: [east, east, south, pickup]
  q: -0.875686
  best_atomic_q: -1.475685
  count: 15
- context: Context_1_2_false
  state: [1, 2, false]
  actions: [west, south, south, south, dropoff]
  q: -0.584
  best_atomic_q: -3.083649
  count: 1
- context: Context_1_2_true
  state: [1, 2, true]
  actions: [east, south, pickup]
  q: 0.873857
  best_atomic_q: 0.273856
  count: 16
- context: Context_1_3_false
  state: [1, 3, false]
  actions: [south, south, west, west, south, dropoff]
  q: -1.7504
  best_atomic_q: -2.787816
  count: 14
- context: Context_1_3_true
  state: [1, 3, true]
  actions: [south, pickup]
  q: 3.78976
  best_atomic_q: 3.18976
  count: 35
- context: Context_2_0_false
  state: [2, 0, false]
  actions: [east, south, south, dropoff]
  q: 1.36
  best_atomic_q: -1.789305
  count: 4
- context: Context_2_0_true
  state: [2, 0, true]
  actions: [east, east, east, pickup]
  q: -0.875587
  best_atomic_q: -1.477132
  count: 11
- context: Context_2_1_false
  state: [2, 1, false]
  actions: [south, south, dropoff]
  q: 4.6
  best_atomic_q: 3.999994
  count: 44
- context: Context_2_1_true
  state: [2, 1, true]
  actions: [east, east, pickup]
  q: 0.873856
  best_atomic_q: 0.273856
  count: 47
- context: Context_2_2_false
  state: [2, 2, false]
  actions: [west, south, south, dropoff]
  q: 1.36
  best_atomic_q: 0.759984
  count: 24
- context: Context_2_2_true
  state: [2, 2, true]
  actions: [east, pickup]
  q: 3.78976
  best_atomic_q: 3.18976
  count: 496
- context: Context_2_3_false
  state: [2, 3, false]
  actions: [south, west, west, south, dropoff]
  q: -0.584
  best_atomic_q: -1.184
  count: 256
- context: Context_2_4_false
  state: [2, 4, false]
  actions: [west, south, west, west, south, dropoff]
  q: -1.7504
  best_atomic_q: -2.669352
  count: 11
- context: Context_2_4_true
  state: [2, 4, true]
  actions: [west, pickup]
  q: 3.927698
  best_atomic_q: 2.535718
  count: 18
- context: Context_3_0_false
  state: [3, 0, false]
  actions: [east, south, dropoff]
  q: 4.6
  best_atomic_q: 3.369914
  count: 20
- context: Context_3_0_true
  state: [3, 0, true]
  actions: [north, east, east, east, pickup]
  q: -1.892307
  best_atomic_q: -2.982048
  count: 1
- context: Context_3_1_false
  state: [3, 1, false]
  actions: [south, dropoff]
  q: 10.0
  best_atomic_q: 9.4
  count: 467
- context: Context_3_2_false
  state: [3, 2, false]
  actions: [west, south, dropoff]
  q: 4.6
  best_atomic_q: 4.0
  count: 350
- context: Context_3_2_true
  state: [3, 2, true]
  actions: [north, east, pickup]
  q: 0.956619
  best_atomic_q: -0.308025
  count: 16
- context: Context_3_3_false
  state: [3, 3, false]
  actions: [west, west, south, dropoff]
  q: 1.36
  best_atomic_q: 0.76
  count: 304
- context: Context_3_3_true
  state: [3, 3, true]
  actions: [north, pickup]
  q: 3.863066
  best_atomic_q: 2.903076
  count: 28
- context: Context_3_4_false
  state: [3, 4, false]
  actions: [west, west, west, south, dropoff]
  q: -0.584
  best_atomic_q: -1.728169
  count: 12
- context: Context_4_0_false
  state: [4, 0, false]
  actions: [east, dropoff]
  q: 10.0
  best_atomic_q: 8.518614
  count: 22
- context: Context_4_2_false
  state: [4, 2, false]
  actions: [west, dropoff]
  q: 10.0
  best_atomic_q: 9.4
  count: 71
- context: Context_4_3_false
  state: [4, 3, false]
  actions: [west, west, dropoff]
  q: 4.6
  best_atomic_q: 3.999994
  count: 27
- context: Context_4_4_false
  state: [4, 4, false]
  actions: [west, west, west, dropoff]
  q: 1.36
  best_atomic_q: -1.454804
  count: 5
rejected: []
unchecked: []
