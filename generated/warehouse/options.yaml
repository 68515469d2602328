schema: autocop/options@1
provenance:
  autocop: 0.1.0
  command: mine
  inputs:
  - file: warehouse.jsonl
    sha256: 62b4788cf89279faf7e80abe2624f270993c1fa9e284e206d54f50b791523bf2
  parameters:
    mining:
      max_len: 10
      min_len: 2
      min_count: 1
      gamma: 0.6
    hyperparams:
      alpha: 0.1
      gamma: 0.6
      epsilon: 0.2
      epsilon_exploit: 0.001
  seed: null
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
goal_states: []
mining:
  max_len: 10
  min_len: 2
  min_count: 1
  gamma: 0.6
states:
- state: [0, 0, false]
  options:
  - actions: [east, south, south, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, south, west, north, south, east, south, south, dropoff]
    count: 1
    mean_return: -2.122086
- state: [0, 0, true]
  options:
  - actions: [east, south, east, south, east, pickup]
    count: 228
    mean_return: -1.528
  - actions: [south, east, east, south, east, pickup]
    count: 13
    mean_return: -1.528
  - actions: [east, east, south, south, east, pickup]
    count: 12
    mean_return: -1.528
  - actions: [east, south, south, east, east, pickup]
    count: 11
    mean_return: -1.528
  - actions: [north, east, south, east, south, east, pickup]
    count: 11
    mean_return: -1.9168
  - actions: [pickup, east, south, east, south, east, pickup]
    count: 11
    mean_return: -10.9168
  - actions: [east, south, east, east, south, pickup]
    count: 10
    mean_return: -1.528
  - actions: [east, south, east, pickup, south, east, pickup]
    count: 10
    mean_return: -3.8608
  - actions: [east, south, east, south, east, south, north, pickup]
    count: 10
    mean_return: -2.15008
  - actions: [east, south, pickup, east, south, east, pickup]
    count: 9
    mean_return: -5.1568
  - actions: [east, north, south, east, south, east, pickup]
    count: 8
    mean_return: -1.9168
  - actions: [east, south, east, south, dropoff, east, pickup]
    count: 8
    mean_return: -3.0832
  - actions: [east, south, east, south, south, north, east, pickup]
    count: 7
    mean_return: -2.15008
  - actions: [east, south, east, south, west, east, east, pickup]
    count: 7
    mean_return: -2.15008
  - actions: [east, south, north, south, east, south, east, pickup]
    count: 7
    mean_return: -2.15008
  - actions: [dropoff, east, south, east, south, east, pickup]
    count: 6
    mean_return: -10.9168
  - actions: [east, dropoff, south, east, south, east, pickup]
    count: 6
    mean_return: -7.3168
  - actions: [east, south, east, south, east, dropoff, pickup]
    count: 6
    mean_return: -2.61664
  - actions: [east, south, east, south, east, west, east, pickup]
    count: 6
    mean_return: -2.15008
  - actions: [east, south, east, south, pickup, east, pickup]
    count: 6
    mean_return: -3.0832
  - actions: [east, south, east, west, east, south, east, pickup]
    count: 6
    mean_return: -2.15008
  - actions: [east, south, west, east, east, south, east, pickup]
    count: 6
    mean_return: -2.15008
  - actions: [east, pickup, south, east, south, east, pickup]
    count: 5
    mean_return: -7.3168
  - actions: [east, south, east, dropoff, south, east, pickup]
    count: 5
    mean_return: -3.8608
  - actions: [east, west, east, south, east, south, east, pickup]
    count: 5
    mean_return: -2.15008
  - actions: [east, south, dropoff, east, south, east, pickup]
    count: 4
    mean_return: -5.1568
  - actions: [east, south, east, south, east, north, south, pickup]
    count: 4
    mean_return: -2.15008
  - actions: [west, east, south, east, south, east, pickup]
    count: 4
    mean_return: -1.9168
  - actions: [east, south, east, south, east, east, west, pickup]
    count: 3
    mean_return: -2.15008
  - actions: [pickup, east, south, east, south, east, south, north, pickup]
    count: 3
    mean_return: -11.290048
  - actions: [dropoff, east, south, east, south, south, north, east, pickup]
    count: 2
    mean_return: -11.290048
  - actions: [east, east, dropoff, south, south, east, pickup]
    count: 2
    mean_return: -5.1568
  - actions: [east, east, east, south, south, pickup]
    count: 2
    mean_return: -1.528
  - actions: [east, east, south, south, east, east, west, pickup]
    count: 2
    mean_return: -2.15008
  - actions: [east, east, south, south, east, south, north, pickup]
    count: 2
    mean_return: -2.15008
  - actions: [east, east, south, south, south, north, east, pickup]
    count: 2
    mean_return: -2.15008
  - actions: [east, south, east, dropoff, south, pickup, east, pickup]
    count: 2
    mean_return: -4.79392
  - actions: [east, south, east, north, pickup, south, south, east, pickup]
    count: 2
    mean_return: -3.456448
  - actions: [east, south, east, north, south, south, east, pickup]
    count: 2
    mean_return: -2.15008
  - actions: [east, south, east, south, east, north, pickup, south, pickup]
    count: 2
    mean_return: -2.709952
  - actions: [east, south, east, south, north, south, east, pickup]
    count: 2
    mean_return: -2.15008
  - actions: [east, south, north, south, east, south, north, south, east, pickup]
    count: 2
    mean_return: -2.374029
  - actions: [pickup, east, east, south, south, east, pickup]
    count: 2
    mean_return: -10.9168
  - actions: [south, east, east, south, dropoff, east, pickup]
    count: 2
    mean_return: -3.0832
  - actions: [south, east, south, east, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [south, west, south, east, east, east, pickup]
    count: 2
    mean_return: -1.9168
  - actions: [west, east, south, east, south, east, west, east, pickup]
    count: 2
    mean_return: -2.290048
  - actions: [dropoff, east, east, south, south, east, east, west, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [dropoff, east, pickup, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -14.614029
  - actions: [dropoff, east, south, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -12.31648
  - actions: [dropoff, east, south, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -11.569984
  - actions: [dropoff, east, south, east, south, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -11.525194
  - actions: [dropoff, east, south, east, west, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -11.625971
  - actions: [dropoff, east, south, west, east, east, south, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [dropoff, north, east, south, east, south, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, north, pickup, east, east, south, south, east, pickup]
    count: 1
    mean_return: -14.530048
  - actions: [east, dropoff, east, east, south, south, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [east, dropoff, east, south, dropoff, south, east, south, north, pickup]
    count: 1
    mean_return: -8.940429
  - actions: [east, dropoff, south, east, east, south, east, west, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, dropoff, south, east, pickup, south, east, dropoff, pickup]
    count: 1
    mean_return: -9.10839
  - actions: [east, dropoff, south, east, pickup, south, east, pickup]
    count: 1
    mean_return: -8.71648
  - actions: [east, dropoff, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, dropoff, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, dropoff, south, north, pickup, south, east, south, east, pickup]
    count: 1
    mean_return: -8.940429
  - actions: [east, dropoff, south, south, east, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [east, dropoff, south, south, west, east, east, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, east, south, south, east, north, south, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, east, south, south, west, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, east, west, east, dropoff, south, south, east, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, east, west, south, dropoff, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -3.792371
  - actions: [east, north, east, east, south, east, south, west, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, north, east, north, south, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, north, east, south, south, east, west, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, north, pickup, east, north, south, south, east, pickup]
    count: 1
    mean_return: -5.530048
  - actions: [east, north, south, east, east, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, north, south, east, north, south, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, north, south, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [east, north, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, north, south, east, west, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.525194
  - actions: [east, north, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, north, south, west, west, east, south, east, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, pickup, east, south, south, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [east, pickup, north, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [east, pickup, south, dropoff, east, south, east, pickup]
    count: 1
    mean_return: -9.49408
  - actions: [east, pickup, south, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -8.71648
  - actions: [east, pickup, south, east, east, south, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [east, pickup, south, east, south, east, west, east, dropoff, pickup]
    count: 1
    mean_return: -7.925194
  - actions: [east, pickup, south, east, south, west, east, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, pickup, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, pickup, south, west, east, pickup, east, south, east, pickup]
    count: 1
    mean_return: -8.473869
  - actions: [east, south, dropoff, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -6.08992
  - actions: [east, south, dropoff, east, south, pickup, east, pickup]
    count: 1
    mean_return: -6.08992
  - actions: [east, south, dropoff, east, south, pickup, west, east, east, pickup]
    count: 1
    mean_return: -6.313869
  - actions: [east, south, dropoff, pickup, east, south, east, pickup]
    count: 1
    mean_return: -7.33408
  - actions: [east, south, east, dropoff, north, south, south, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [east, south, east, dropoff, pickup, south, north, south, east, pickup]
    count: 1
    mean_return: -5.484429
  - actions: [east, south, east, dropoff, south, east, west, dropoff, east, pickup]
    count: 1
    mean_return: -4.569971
  - actions: [east, south, east, dropoff, south, east, west, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [east, south, east, east, dropoff, east, west, south, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, south, east, east, dropoff, south, south, north, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, south, east, east, south, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, east, north, south, dropoff, south, east, dropoff, pickup]
    count: 1
    mean_return: -3.225034
  - actions: [east, south, east, north, south, south, east, east, west, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, north, west, south, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, pickup, south, east, dropoff, pickup]
    count: 1
    mean_return: -4.513984
  - actions: [east, south, east, south, dropoff, dropoff, east, pickup]
    count: 1
    mean_return: -4.01632
  - actions: [east, south, east, south, dropoff, east, dropoff, pickup]
    count: 1
    mean_return: -3.736384
  - actions: [east, south, east, south, dropoff, north, south, east, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, south, east, south, east, east, west, east, west, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, east, east, west, west, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, east, north, south, dropoff, pickup]
    count: 1
    mean_return: -2.54199
  - actions: [east, south, east, south, east, south, west, north, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, north, east, north, south, south, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, north, north, south, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.54199
  - actions: [east, south, east, south, north, south, east, west, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, north, south, pickup, pickup, east, pickup]
    count: 1
    mean_return: -3.045875
  - actions: [east, south, east, south, pickup, dropoff, east, pickup]
    count: 1
    mean_return: -4.01632
  - actions: [east, south, east, south, pickup, east, east, west, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, south, east, south, south, north, north, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, south, north, pickup, east, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [east, south, east, south, west, north, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, west, pickup, east, east, pickup]
    count: 1
    mean_return: -2.989888
  - actions: [east, south, east, west, east, pickup, pickup, south, east, pickup]
    count: 1
    mean_return: -3.493773
  - actions: [east, south, east, west, east, pickup, south, east, pickup]
    count: 1
    mean_return: -2.989888
  - actions: [east, south, east, west, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [east, south, east, west, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, north, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [east, south, north, south, dropoff, east, south, east, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, south, north, south, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.54199
  - actions: [east, south, north, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, pickup, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -5.809984
  - actions: [east, south, pickup, south, east, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [east, south, pickup, west, east, east, south, east, pickup]
    count: 1
    mean_return: -5.530048
  - actions: [east, south, south, dropoff, east, east, pickup]
    count: 1
    mean_return: -3.8608
  - actions: [east, south, south, east, east, north, south, east, west, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, south, east, east, north, south, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, south, east, east, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, south, east, north, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, south, east, south, north, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, south, east, south, west, north, east, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, south, south, east, north, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, west, east, east, east, south, south, north, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, west, east, east, north, south, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, west, east, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [east, south, west, east, east, west, east, east, south, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, west, south, east, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, west, east, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [east, west, east, pickup, south, east, south, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [east, west, east, south, pickup, east, south, east, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, west, north, east, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -3.540429
  - actions: [east, west, pickup, east, south, east, south, east, pickup]
    count: 1
    mean_return: -5.530048
  - actions: [east, west, south, east, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, west, south, east, south, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, west, south, west, east, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, west, west, east, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [north, east, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [north, east, east, south, south, south, north, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, east, north, east, south, south, east, west, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [north, east, south, east, east, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, east, south, east, pickup, south, east, pickup]
    count: 1
    mean_return: -3.31648
  - actions: [north, east, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, east, south, east, south, pickup, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [north, east, south, north, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -3.540429
  - actions: [north, east, south, west, east, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, east, west, east, south, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, north, east, south, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, north, east, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [north, north, south, east, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, pickup, east, east, south, south, east, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [north, pickup, east, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [north, south, east, east, pickup, south, pickup, east, pickup]
    count: 1
    mean_return: -3.876352
  - actions: [north, south, east, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, south, south, east, east, east, south, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, west, east, pickup, east, south, south, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [north, west, south, north, east, east, south, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [north, west, south, south, west, east, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [pickup, dropoff, east, south, east, south, east, pickup]
    count: 1
    mean_return: -16.55008
  - actions: [pickup, east, dropoff, south, south, east, east, pickup]
    count: 1
    mean_return: -14.39008
  - actions: [pickup, east, south, dropoff, pickup, east, south, east, pickup]
    count: 1
    mean_return: -14.400448
  - actions: [pickup, east, south, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -12.31648
  - actions: [pickup, east, south, east, east, south, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [pickup, east, south, east, south, east, east, west, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, east, south, east, south, west, east, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, east, south, pickup, east, south, east, pickup]
    count: 1
    mean_return: -13.09408
  - actions: [pickup, pickup, east, south, east, south, east, pickup]
    count: 1
    mean_return: -16.55008
  - actions: [pickup, pickup, pickup, east, south, east, south, east, pickup]
    count: 1
    mean_return: -19.930048
  - actions: [pickup, pickup, south, south, south, north, east, east, east, pickup]
    count: 1
    mean_return: -16.774029
  - actions: [pickup, south, east, east, south, east, east, west, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, south, east, east, south, east, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [pickup, south, south, south, north, east, east, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, west, east, south, east, south, east, west, east, pickup]
    count: 1
    mean_return: -11.374029
  - actions: [south, dropoff, east, east, south, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [south, east, east, east, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, east, east, north, south, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, east, east, pickup, south, east, west, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [south, east, east, pickup, south, pickup, east, pickup]
    count: 1
    mean_return: -4.79392
  - actions: [south, east, east, south, east, east, dropoff, west, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [south, east, east, south, east, east, west, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, east, east, south, north, south, pickup, east, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [south, east, east, south, pickup, east, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [south, east, east, south, pickup, north, dropoff, south, east, pickup]
    count: 1
    mean_return: -3.960333
  - actions: [south, east, east, west, south, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, east, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, east, pickup, east, south, north, south, east, pickup]
    count: 1
    mean_return: -5.530048
  - actions: [south, east, pickup, pickup, east, south, east, pickup]
    count: 1
    mean_return: -7.33408
  - actions: [south, east, south, east, dropoff, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -3.691594
  - actions: [south, east, south, east, south, north, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, north, east, east, south, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, north, east, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, north, east, south, east, pickup, south, east, pickup]
    count: 1
    mean_return: -2.989888
  - actions: [south, north, east, south, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, north, east, west, south, east, south, east, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [south, north, south, east, south, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, south, east, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, south, east, east, east, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, south, south, north, east, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, south, west, east, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, east, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -3.31648
  - actions: [south, west, east, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, dropoff, east, south, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -8.389888
  - actions: [west, dropoff, east, south, east, south, south, north, east, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [west, east, east, east, south, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, east, east, south, south, east, north, south, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, east, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, pickup, east, south, south, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [west, east, south, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [west, east, south, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [west, east, south, east, south, east, north, south, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, east, south, east, south, pickup, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [west, east, south, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, east, west, south, west, east, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [west, pickup, dropoff, east, south, east, south, east, pickup]
    count: 1
    mean_return: -10.930048
  - actions: [west, south, east, pickup, east, south, north, south, east, pickup]
    count: 1
    mean_return: -4.318029
  - actions: [west, south, east, pickup, pickup, east, south, east, pickup]
    count: 1
    mean_return: -5.400448
  - actions: [west, south, north, east, east, south, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, south, south, west, east, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, south, west, east, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -2.989888
- state: [0, 1, false]
  options:
  - actions: [north, south, south, dropoff, south, south, north, south, dropoff]
    count: 1
    mean_return: -4.066086
  - actions: [south, south, dropoff, south, south, north, south, dropoff]
    count: 1
    mean_return: -5.110144
  - actions: [south, south, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, south, south, west, north, south, east, south, south, dropoff]
    count: 1
    mean_return: -2.273252
- state: [0, 1, true]
  options:
  - actions: [south, east, south, east, pickup]
    count: 259
    mean_return: -0.88
  - actions: [east, south, south, east, pickup]
    count: 13
    mean_return: -0.88
  - actions: [south, east, south, east, south, north, pickup]
    count: 13
    mean_return: -1.9168
  - actions: [south, east, east, south, pickup]
    count: 12
    mean_return: -0.88
  - actions: [south, south, east, east, pickup]
    count: 12
    mean_return: -0.88
  - actions: [south, east, pickup, south, east, pickup]
    count: 11
    mean_return: -4.768
  - actions: [south, east, west, east, south, east, pickup]
    count: 10
    mean_return: -1.9168
  - actions: [south, east, south, west, east, east, pickup]
    count: 9
    mean_return: -1.9168
  - actions: [south, pickup, east, south, east, pickup]
    count: 9
    mean_return: -6.928
  - actions: [north, south, east, south, east, pickup]
    count: 8
    mean_return: -1.528
  - actions: [south, east, south, dropoff, east, pickup]
    count: 8
    mean_return: -3.472
  - actions: [south, east, south, east, dropoff, pickup]
    count: 8
    mean_return: -2.6944
  - actions: [dropoff, south, east, south, east, pickup]
    count: 7
    mean_return: -10.528
  - actions: [south, east, south, south, north, east, pickup]
    count: 7
    mean_return: -1.9168
  - actions: [south, north, south, east, south, east, pickup]
    count: 7
    mean_return: -1.9168
  - actions: [pickup, south, east, south, east, pickup]
    count: 6
    mean_return: -10.528
  - actions: [south, dropoff, east, south, east, pickup]
    count: 6
    mean_return: -6.928
  - actions: [south, east, dropoff, south, east, pickup]
    count: 6
    mean_return: -4.768
  - actions: [south, east, south, east, west, east, pickup]
    count: 6
    mean_return: -1.9168
  - actions: [south, east, south, pickup, east, pickup]
    count: 6
    mean_return: -3.472
  - actions: [south, west, east, east, south, east, pickup]
    count: 6
    mean_return: -1.9168
  - actions: [west, east, south, east, south, east, pickup]
    count: 5
    mean_return: -1.9168
  - actions: [south, east, south, east, north, south, pickup]
    count: 4
    mean_return: -1.9168
  - actions: [south, east, south, north, south, east, pickup]
    count: 4
    mean_return: -1.9168
  - actions: [east, dropoff, south, south, east, pickup]
    count: 3
    mean_return: -6.928
  - actions: [east, east, south, south, pickup]
    count: 3
    mean_return: -0.88
  - actions: [south, east, north, south, south, east, pickup]
    count: 3
    mean_return: -1.9168
  - actions: [south, east, south, east, east, west, pickup]
    count: 3
    mean_return: -1.9168
  - actions: [east, north, south, south, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [east, south, south, east, east, west, pickup]
    count: 2
    mean_return: -1.9168
  - actions: [east, south, south, east, south, north, pickup]
    count: 2
    mean_return: -1.9168
  - actions: [east, south, south, south, north, east, pickup]
    count: 2
    mean_return: -1.9168
  - actions: [north, south, east, west, east, south, east, pickup]
    count: 2
    mean_return: -2.15008
  - actions: [south, dropoff, east, south, dropoff, east, pickup]
    count: 2
    mean_return: -8.4832
  - actions: [south, east, dropoff, south, pickup, east, pickup]
    count: 2
    mean_return: -6.3232
  - actions: [south, east, north, pickup, south, south, east, pickup]
    count: 2
    mean_return: -4.09408
  - actions: [south, east, pickup, south, east, dropoff, pickup]
    count: 2
    mean_return: -5.85664
  - actions: [south, east, south, east, north, pickup, south, pickup]
    count: 2
    mean_return: -2.84992
  - actions: [south, north, south, east, south, north, south, east, pickup]
    count: 2
    mean_return: -2.290048
  - actions: [dropoff, east, east, south, south, pickup]
    count: 1
    mean_return: -10.528
  - actions: [dropoff, east, south, dropoff, south, east, south, north, pickup]
    count: 1
    mean_return: -13.234048
  - actions: [dropoff, south, east, east, south, east, west, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, south, east, pickup, south, east, dropoff, pickup]
    count: 1
    mean_return: -13.513984
  - actions: [dropoff, south, east, pickup, south, east, pickup]
    count: 1
    mean_return: -12.8608
  - actions: [dropoff, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, south, north, pickup, south, east, south, east, pickup]
    count: 1
    mean_return: -13.234048
  - actions: [dropoff, south, south, east, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [dropoff, south, south, west, east, east, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, west, south, east, south, east, south, north, east, pickup]
    count: 1
    mean_return: -11.374029
  - actions: [east, east, south, east, south, west, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, north, south, south, east, south, pickup, north, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [east, north, west, south, dropoff, east, east, south, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, south, dropoff, south, east, south, north, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [east, south, south, east, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, south, south, east, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, south, south, west, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, west, east, dropoff, south, south, east, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [east, west, south, dropoff, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -4.653952
  - actions: [north, east, east, south, east, south, west, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, east, north, south, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, east, north, west, south, dropoff, east, east, south, pickup]
    count: 1
    mean_return: -3.073869
  - actions: [north, east, south, south, east, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, pickup, east, north, south, south, east, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [north, south, east, east, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, south, east, north, south, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, south, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [north, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, south, east, south, north, south, north, east, south, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [north, south, east, west, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.54199
  - actions: [north, south, west, west, east, south, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [pickup, east, north, south, south, east, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [pickup, east, south, south, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [pickup, north, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, south, dropoff, east, south, east, pickup]
    count: 1
    mean_return: -14.1568
  - actions: [pickup, south, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -12.8608
  - actions: [pickup, south, east, east, south, pickup]
    count: 1
    mean_return: -10.528
  - actions: [pickup, south, east, south, east, west, east, dropoff, pickup]
    count: 1
    mean_return: -11.54199
  - actions: [pickup, south, east, south, west, east, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [pickup, south, east, west, east, south, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [pickup, south, south, east, north, south, dropoff, pickup, east, pickup]
    count: 1
    mean_return: -12.045875
  - actions: [pickup, south, west, east, east, south, pickup, east, dropoff, pickup]
    count: 1
    mean_return: -11.945098
  - actions: [pickup, south, west, east, pickup, east, south, east, pickup]
    count: 1
    mean_return: -12.456448
  - actions: [south, dropoff, east, east, south, pickup]
    count: 1
    mean_return: -6.928
  - actions: [south, dropoff, east, south, pickup, east, pickup]
    count: 1
    mean_return: -8.4832
  - actions: [south, dropoff, east, south, pickup, west, east, east, pickup]
    count: 1
    mean_return: -8.856448
  - actions: [south, dropoff, east, south, south, north, east, west, east, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [south, dropoff, pickup, east, south, east, pickup]
    count: 1
    mean_return: -10.5568
  - actions: [south, dropoff, west, west, east, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -7.925194
  - actions: [south, east, dropoff, north, south, south, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [south, east, dropoff, pickup, south, north, south, east, pickup]
    count: 1
    mean_return: -7.474048
  - actions: [south, east, dropoff, south, east, north, south, west, east, pickup]
    count: 1
    mean_return: -5.614029
  - actions: [south, east, dropoff, south, east, west, dropoff, east, pickup]
    count: 1
    mean_return: -5.949952
  - actions: [south, east, dropoff, south, east, west, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [south, east, dropoff, south, north, south, east, north, south, pickup]
    count: 1
    mean_return: -5.614029
  - actions: [south, east, dropoff, south, west, east, east, north, south, pickup]
    count: 1
    mean_return: -5.614029
  - actions: [south, east, east, dropoff, east, west, south, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, east, east, dropoff, south, south, north, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, east, east, east, west, dropoff, south, east, west, pickup]
    count: 1
    mean_return: -3.073869
  - actions: [south, east, east, south, east, west, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, east, east, south, south, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, east, east, west, south, north, pickup, south, east, pickup]
    count: 1
    mean_return: -2.793933
  - actions: [south, east, north, south, dropoff, south, east, dropoff, pickup]
    count: 1
    mean_return: -3.70839
  - actions: [south, east, north, south, south, east, east, west, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, north, west, south, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, pickup, north, south, south, east, north, south, pickup]
    count: 1
    mean_return: -5.614029
  - actions: [south, east, pickup, south, east, west, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [south, east, south, dropoff, dropoff, east, pickup]
    count: 1
    mean_return: -5.0272
  - actions: [south, east, south, dropoff, east, dropoff, pickup]
    count: 1
    mean_return: -4.56064
  - actions: [south, east, south, dropoff, east, north, west, south, east, pickup]
    count: 1
    mean_return: -4.318029
  - actions: [south, east, south, dropoff, north, south, east, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, east, south, east, east, west, dropoff, east, west, pickup]
    count: 1
    mean_return: -2.793933
  - actions: [south, east, south, east, east, west, east, west, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, east, east, west, west, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, east, north, south, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [south, east, south, east, south, west, north, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, east, west, east, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [south, east, south, north, east, north, south, south, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, north, north, south, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [south, east, south, north, south, east, west, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, north, south, north, east, south, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, north, south, pickup, pickup, east, pickup]
    count: 1
    mean_return: -3.409792
  - actions: [south, east, south, north, south, south, north, dropoff, east, pickup]
    count: 1
    mean_return: -2.625971
  - actions: [south, east, south, pickup, dropoff, east, pickup]
    count: 1
    mean_return: -5.0272
  - actions: [south, east, south, pickup, east, east, west, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, east, south, south, north, north, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, south, north, pickup, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [south, east, south, west, north, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, west, pickup, east, east, pickup]
    count: 1
    mean_return: -3.31648
  - actions: [south, east, west, east, pickup, pickup, south, east, pickup]
    count: 1
    mean_return: -4.156288
  - actions: [south, east, west, east, pickup, south, east, pickup]
    count: 1
    mean_return: -3.31648
  - actions: [south, east, west, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [south, east, west, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [south, east, west, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, north, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [south, north, pickup, south, east, south, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [south, north, south, dropoff, east, south, east, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, north, south, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [south, north, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, pickup, east, north, south, south, east, south, north, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [south, pickup, east, north, south, south, east, west, east, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [south, pickup, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -8.01664
  - actions: [south, pickup, east, south, west, south, north, east, east, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [south, pickup, south, east, east, pickup]
    count: 1
    mean_return: -6.928
  - actions: [south, pickup, west, east, east, south, east, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [south, south, dropoff, east, east, pickup]
    count: 1
    mean_return: -4.768
  - actions: [south, south, east, east, dropoff, north, south, west, east, pickup]
    count: 1
    mean_return: -3.540429
  - actions: [south, south, east, east, north, south, east, west, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, south, east, east, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, south, east, east, south, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, south, east, north, south, dropoff, pickup, east, pickup]
    count: 1
    mean_return: -3.409792
  - actions: [south, south, east, north, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, south, east, south, north, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, south, east, south, west, north, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, south, south, east, north, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, south, west, east, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, east, east, east, south, south, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, west, east, east, north, south, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, west, east, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [south, west, east, east, south, east, east, pickup, west, pickup]
    count: 1
    mean_return: -2.625971
  - actions: [south, west, east, east, south, pickup, east, dropoff, pickup]
    count: 1
    mean_return: -3.24183
  - actions: [south, west, east, east, west, east, east, south, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, west, east, pickup, east, south, east, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, west, east, south, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, pickup, west, dropoff, east, east, south, east, pickup]
    count: 1
    mean_return: -6.780429
  - actions: [south, west, south, east, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, west, east, south, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [west, east, pickup, south, east, south, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [west, east, south, pickup, east, south, east, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [west, north, east, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [west, pickup, east, south, east, south, east, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [west, south, east, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, south, east, south, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, south, east, south, east, south, north, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, south, north, south, east, south, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, south, west, east, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, west, dropoff, east, south, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -6.033933
  - actions: [west, west, east, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
- state: [0, 2, false]
  options:
  - actions: [south, north, west, west, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, north, south, south, dropoff, south, south, north, south, dropoff]
    count: 1
    mean_return: -3.439652
  - actions: [west, west, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -1.870144
- state: [0, 2, true]
  options:
  - actions: [south, south, east, pickup]
    count: 28
    mean_return: 0.2
  - actions: [dropoff, south, south, east, pickup]
    count: 3
    mean_return: -9.88
  - actions: [east, south, south, pickup]
    count: 3
    mean_return: 0.2
  - actions: [south, south, east, east, west, pickup]
    count: 3
    mean_return: -1.528
  - actions: [south, south, east, south, north, pickup]
    count: 3
    mean_return: -1.528
  - actions: [north, south, south, east, pickup]
    count: 2
    mean_return: -0.88
  - actions: [pickup, south, south, east, pickup]
    count: 2
    mean_return: -9.88
  - actions: [south, south, east, north, south, pickup]
    count: 2
    mean_return: -1.528
  - actions: [south, south, east, west, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [south, south, south, north, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [east, north, south, west, south, east, west, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, south, east, south, west, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, east, north, south, west, south, east, west, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [north, south, south, east, south, pickup, north, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [north, west, south, dropoff, east, east, south, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, dropoff, south, east, dropoff, pickup]
    count: 1
    mean_return: -8.0944
  - actions: [south, dropoff, south, east, south, north, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [south, south, east, east, west, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, south, east, south, pickup, north, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [south, south, west, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, east, dropoff, south, south, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [west, south, dropoff, east, east, south, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [west, south, dropoff, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -6.08992
  - actions: [west, south, east, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, west, south, north, south, east, south, east, east, pickup]
    count: 1
    mean_return: -2.374029
- state: [0, 3, false]
  options:
  - actions: [north, south, south, north, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [north, south, south, west, south, south, south, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, east, south, east, south, south, west, west, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [south, south, north, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, south, west, south, south, south, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, dropoff, south, east, south, south, west, west, dropoff]
    count: 1
    mean_return: -5.513252
- state: [0, 3, true]
  options:
  - actions: [south, south, pickup]
    count: 4
    mean_return: 2.0
  - actions: [east, north, east, west, pickup, north, south, south, dropoff, pickup]
    count: 1
    mean_return: -3.691594
  - actions: [east, south, west, south, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, south, south, dropoff, pickup]
    count: 1
    mean_return: -2.824
  - actions: [north, south, west, south, east, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [pickup, north, south, south, dropoff, pickup]
    count: 1
    mean_return: -11.6944
  - actions: [south, east, south, west, pickup]
    count: 1
    mean_return: -0.88
  - actions: [south, pickup, north, east, south, west, south, north, south, pickup]
    count: 1
    mean_return: -7.774029
  - actions: [south, south, dropoff, pickup]
    count: 1
    mean_return: -3.04
  - actions: [south, west, south, east, west, east, pickup]
    count: 1
    mean_return: -1.9168
- state: [0, 4, false]
  options:
  - actions: [east, south, east, west, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [east, south, south, east, south, west, west, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [south, east, west, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, south, east, south, west, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
- state: [0, 4, true]
  options:
  - actions: [east, west, pickup, north, south, south, dropoff, pickup]
    count: 1
    mean_return: -5.809984
  - actions: [north, east, west, pickup, north, south, south, dropoff, pickup]
    count: 1
    mean_return: -4.48599
  - actions: [south, west, south, north, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, pickup, north, south, south, dropoff, pickup]
    count: 1
    mean_return: -8.01664
- state: [1, 0, false]
  options:
  - actions: [east, south, south, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [pickup, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [south, east, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [south, west, north, south, east, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, pickup, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -7.270144
- state: [1, 0, true]
  options:
  - actions: [east, east, south, east, pickup]
    count: 23
    mean_return: -0.88
  - actions: [east, south, east, east, pickup]
    count: 5
    mean_return: -0.88
  - actions: [south, east, east, east, pickup]
    count: 4
    mean_return: -0.88
  - actions: [east, east, south, dropoff, east, pickup]
    count: 3
    mean_return: -3.472
  - actions: [dropoff, east, east, south, east, pickup]
    count: 2
    mean_return: -10.528
  - actions: [east, east, north, south, south, east, pickup]
    count: 2
    mean_return: -1.9168
  - actions: [west, south, east, east, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [east, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -4.768
  - actions: [east, east, dropoff, south, west, south, north, east, east, pickup]
    count: 1
    mean_return: -5.614029
  - actions: [east, east, east, south, pickup]
    count: 1
    mean_return: -0.88
  - actions: [east, east, east, south, south, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, east, pickup, south, east, west, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [east, east, pickup, south, pickup, east, pickup]
    count: 1
    mean_return: -6.3232
  - actions: [east, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.6944
  - actions: [east, east, south, east, east, dropoff, west, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [east, east, south, east, east, pickup, west, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [east, east, south, east, east, west, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, east, south, east, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, east, south, north, south, pickup, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [east, east, south, pickup, east, dropoff, pickup]
    count: 1
    mean_return: -4.56064
  - actions: [east, east, south, pickup, east, pickup]
    count: 1
    mean_return: -3.472
  - actions: [east, east, south, pickup, north, dropoff, south, east, pickup]
    count: 1
    mean_return: -4.933888
  - actions: [east, east, west, east, east, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, east, west, south, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, north, south, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, pickup, east, south, east, pickup]
    count: 1
    mean_return: -6.928
  - actions: [east, pickup, east, south, north, south, east, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [east, pickup, pickup, east, south, east, pickup]
    count: 1
    mean_return: -10.5568
  - actions: [east, pickup, south, east, east, pickup]
    count: 1
    mean_return: -6.928
  - actions: [east, south, east, dropoff, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -4.48599
  - actions: [east, south, east, south, north, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, south, east, west, east, north, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, west, east, east, south, east, west, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, east, east, south, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, east, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, east, south, east, pickup, south, east, pickup]
    count: 1
    mean_return: -3.31648
  - actions: [north, east, south, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, east, west, south, east, south, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, south, east, east, west, south, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, south, east, south, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [pickup, north, south, east, east, west, south, east, east, pickup]
    count: 1
    mean_return: -11.374029
  - actions: [pickup, west, dropoff, east, east, south, east, pickup]
    count: 1
    mean_return: -14.39008
  - actions: [south, east, east, east, south, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, east, east, south, south, south, north, north, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [south, east, north, east, east, south, west, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, south, north, east, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, east, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, west, north, west, east, pickup, south, east, east, pickup]
    count: 1
    mean_return: -3.073869
  - actions: [south, west, pickup, east, east, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [west, dropoff, east, east, south, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [west, east, east, dropoff, south, east, pickup]
    count: 1
    mean_return: -3.8608
  - actions: [west, east, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [west, east, east, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, east, pickup, south, east, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [west, east, south, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, south, east, north, east, east, south, west, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [west, south, west, pickup, east, east, east, pickup]
    count: 1
    mean_return: -4.09408
- state: [1, 1, false]
  options:
  - actions: [south, south, south, dropoff]
    count: 2
    mean_return: 2.36
  - actions: [east, south, south, west, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [pickup, south, south, pickup, south, dropoff]
    count: 1
    mean_return: -11.6944
  - actions: [south, dropoff, south, south, north, south, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [south, south, north, south, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [south, south, south, pickup, dropoff]
    count: 1
    mean_return: -1.528
  - actions: [south, south, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [south, south, west, north, south, west, east, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, south, east, south, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, south, south, west, east, dropoff]
    count: 1
    mean_return: -1.45024
- state: [1, 1, true]
  options:
  - actions: [east, south, east, pickup]
    count: 315
    mean_return: 0.2
  - actions: [south, east, east, pickup]
    count: 20
    mean_return: 0.2
  - actions: [east, east, south, pickup]
    count: 15
    mean_return: 0.2
  - actions: [east, south, dropoff, east, pickup]
    count: 14
    mean_return: -4.12
  - actions: [east, south, east, south, north, pickup]
    count: 13
    mean_return: -1.528
  - actions: [east, pickup, south, east, pickup]
    count: 12
    mean_return: -6.28
  - actions: [pickup, east, south, east, pickup]
    count: 12
    mean_return: -9.88
  - actions: [east, south, east, dropoff, pickup]
    count: 11
    mean_return: -2.824
  - actions: [east, west, east, south, east, pickup]
    count: 10
    mean_return: -1.528
  - actions: [east, south, west, east, east, pickup]
    count: 9
    mean_return: -1.528
  - actions: [north, south, east, south, east, pickup]
    count: 9
    mean_return: -1.528
  - actions: [east, south, east, west, east, pickup]
    count: 8
    mean_return: -1.528
  - actions: [east, south, pickup, east, pickup]
    count: 8
    mean_return: -4.12
  - actions: [east, dropoff, south, east, pickup]
    count: 7
    mean_return: -6.28
  - actions: [east, south, south, north, east, pickup]
    count: 7
    mean_return: -1.528
  - actions: [west, east, east, south, east, pickup]
    count: 7
    mean_return: -1.528
  - actions: [dropoff, east, south, east, pickup]
    count: 6
    mean_return: -9.88
  - actions: [east, north, south, south, east, pickup]
    count: 6
    mean_return: -1.528
  - actions: [east, south, north, south, east, pickup]
    count: 5
    mean_return: -1.528
  - actions: [east, south, east, east, west, pickup]
    count: 4
    mean_return: -1.528
  - actions: [east, south, east, north, south, pickup]
    count: 4
    mean_return: -1.528
  - actions: [dropoff, east, south, dropoff, east, pickup]
    count: 2
    mean_return: -12.472
  - actions: [east, dropoff, south, pickup, east, pickup]
    count: 2
    mean_return: -8.872
  - actions: [east, east, south, south, north, pickup]
    count: 2
    mean_return: -1.528
  - actions: [east, north, pickup, south, south, east, pickup]
    count: 2
    mean_return: -5.1568
  - actions: [east, pickup, south, east, dropoff, pickup]
    count: 2
    mean_return: -8.0944
  - actions: [east, pickup, south, east, west, east, pickup]
    count: 2
    mean_return: -7.3168
  - actions: [east, south, east, north, pickup, south, pickup]
    count: 2
    mean_return: -3.0832
  - actions: [north, south, east, south, north, south, east, pickup]
    count: 2
    mean_return: -2.15008
  - actions: [pickup, south, east, east, pickup]
    count: 2
    mean_return: -9.88
  - actions: [south, east, south, north, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [dropoff, east, east, south, pickup]
    count: 1
    mean_return: -9.88
  - actions: [dropoff, east, south, pickup, east, pickup]
    count: 1
    mean_return: -12.472
  - actions: [dropoff, east, south, pickup, west, east, east, pickup]
    count: 1
    mean_return: -13.09408
  - actions: [dropoff, east, south, south, north, east, west, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [dropoff, east, south, south, north, east, west, pickup, east, pickup]
    count: 1
    mean_return: -11.625971
  - actions: [dropoff, pickup, east, south, east, pickup]
    count: 1
    mean_return: -15.928
  - actions: [dropoff, west, west, east, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -11.54199
  - actions: [east, dropoff, north, south, south, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [east, dropoff, pickup, south, north, south, east, pickup]
    count: 1
    mean_return: -10.79008
  - actions: [east, dropoff, south, east, north, south, west, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, dropoff, south, east, west, dropoff, east, pickup]
    count: 1
    mean_return: -8.24992
  - actions: [east, dropoff, south, east, west, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [east, dropoff, south, north, south, east, north, south, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, dropoff, south, west, east, east, north, south, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, dropoff, south, west, south, north, east, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, east, dropoff, east, west, south, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [east, east, dropoff, south, south, north, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [east, east, east, west, dropoff, south, east, west, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [east, east, south, east, west, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, east, south, west, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, east, west, south, north, pickup, south, east, pickup]
    count: 1
    mean_return: -2.989888
  - actions: [east, north, south, dropoff, south, east, dropoff, pickup]
    count: 1
    mean_return: -4.513984
  - actions: [east, north, south, south, east, east, west, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, north, south, south, east, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, north, south, south, east, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, north, west, south, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, pickup, north, south, south, east, north, south, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, pickup, pickup, south, east, pickup]
    count: 1
    mean_return: -10.168
  - actions: [east, pickup, pickup, south, north, south, south, north, east, pickup]
    count: 1
    mean_return: -11.014029
  - actions: [east, pickup, south, pickup, east, pickup]
    count: 1
    mean_return: -8.872
  - actions: [east, pickup, west, east, north, south, south, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, pickup, west, east, south, east, west, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [east, south, dropoff, dropoff, east, pickup]
    count: 1
    mean_return: -6.712
  - actions: [east, south, dropoff, east, dropoff, pickup]
    count: 1
    mean_return: -5.9344
  - actions: [east, south, dropoff, east, north, west, south, east, pickup]
    count: 1
    mean_return: -5.530048
  - actions: [east, south, dropoff, north, south, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [east, south, east, east, dropoff, west, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [east, south, east, east, pickup, west, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [east, south, east, east, south, pickup, west, north, dropoff, pickup]
    count: 1
    mean_return: -3.225034
  - actions: [east, south, east, east, west, dropoff, east, west, pickup]
    count: 1
    mean_return: -2.989888
  - actions: [east, south, east, east, west, east, west, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, east, east, west, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, east, north, south, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [east, south, east, south, south, north, north, south, north, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, east, south, west, north, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, east, west, east, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [east, south, east, west, east, south, east, west, north, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, north, east, north, south, south, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, north, north, south, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [east, south, north, south, east, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, north, south, north, east, south, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, north, south, pickup, east, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [east, south, north, south, pickup, pickup, east, pickup]
    count: 1
    mean_return: -4.01632
  - actions: [east, south, north, south, south, north, dropoff, east, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [east, south, pickup, dropoff, east, pickup]
    count: 1
    mean_return: -6.712
  - actions: [east, south, pickup, east, dropoff, pickup]
    count: 1
    mean_return: -5.9344
  - actions: [east, south, pickup, east, east, west, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [east, south, pickup, north, dropoff, south, east, pickup]
    count: 1
    mean_return: -6.55648
  - actions: [east, south, pickup, south, north, west, east, east, dropoff, pickup]
    count: 1
    mean_return: -5.765194
  - actions: [east, south, pickup, west, east, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [east, south, south, north, east, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, south, north, east, west, pickup, east, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [east, south, south, north, north, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, south, north, pickup, east, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [east, south, south, west, north, west, east, east, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, west, east, north, west, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, south, west, north, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, west, pickup, east, east, pickup]
    count: 1
    mean_return: -3.8608
  - actions: [east, south, west, south, north, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, west, west, east, east, east, north, south, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, west, east, east, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, west, east, pickup, pickup, south, east, pickup]
    count: 1
    mean_return: -5.26048
  - actions: [east, west, east, pickup, south, east, pickup]
    count: 1
    mean_return: -3.8608
  - actions: [east, west, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [east, west, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [east, west, north, south, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, west, north, south, east, south, west, east, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, west, south, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, dropoff, south, east, south, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [north, east, north, south, south, east, south, pickup, north, pickup]
    count: 1
    mean_return: -2.625971
  - actions: [north, pickup, south, east, south, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [north, south, dropoff, east, south, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [north, south, east, pickup, south, east, west, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [north, south, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [north, south, east, south, east, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, south, east, south, west, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, south, west, east, south, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [pickup, east, north, south, south, east, south, north, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, east, north, south, south, east, west, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, east, pickup, west, east, south, east, west, east, pickup]
    count: 1
    mean_return: -14.614029
  - actions: [pickup, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -11.6944
  - actions: [pickup, east, south, north, south, east, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [pickup, east, south, west, south, north, east, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, north, south, east, pickup, south, east, west, east, pickup]
    count: 1
    mean_return: -12.540429
  - actions: [pickup, pickup, east, south, east, pickup]
    count: 1
    mean_return: -15.928
  - actions: [pickup, west, east, east, south, east, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [south, dropoff, east, east, pickup]
    count: 1
    mean_return: -6.28
  - actions: [south, east, dropoff, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -5.809984
  - actions: [south, east, east, dropoff, north, south, west, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [south, east, east, north, south, east, west, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, east, east, north, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, east, east, south, north, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, east, north, south, dropoff, pickup, east, pickup]
    count: 1
    mean_return: -4.01632
  - actions: [south, east, north, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, east, south, west, north, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, east, west, east, north, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, south, east, north, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, west, east, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, west, east, east, south, north, east, east, west, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [south, west, south, south, north, east, east, east, north, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [west, east, east, east, south, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, east, north, south, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [west, east, east, south, east, east, pickup, west, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [west, east, east, south, east, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, east, south, pickup, east, dropoff, pickup]
    count: 1
    mean_return: -3.736384
  - actions: [west, east, east, west, east, east, south, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, pickup, east, south, east, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [west, east, south, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, east, south, east, west, east, north, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [west, east, west, east, east, south, east, west, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [west, pickup, west, dropoff, east, east, south, east, pickup]
    count: 1
    mean_return: -9.634048
  - actions: [west, south, east, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, west, east, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.569984
  - actions: [west, west, east, south, east, east, pickup]
    count: 1
    mean_return: -1.9168
- state: [1, 2, false]
  options:
  - actions: [south, west, south, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [dropoff, south, east, south, south, west, west, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [east, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, west, west, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, east, south, south, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, south, west, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [west, south, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, south, south, west, north, south, west, east, south, dropoff]
    count: 1
    mean_return: -2.273252
- state: [1, 2, true]
  options:
  - actions: [south, east, pickup]
    count: 376
    mean_return: 2.0
  - actions: [south, east, south, north, pickup]
    count: 17
    mean_return: -0.88
  - actions: [east, south, pickup]
    count: 16
    mean_return: 2.0
  - actions: [south, east, dropoff, pickup]
    count: 16
    mean_return: -3.04
  - actions: [south, east, west, east, pickup]
    count: 15
    mean_return: -0.88
  - actions: [pickup, south, east, pickup]
    count: 14
    mean_return: -8.8
  - actions: [south, dropoff, east, pickup]
    count: 14
    mean_return: -5.2
  - actions: [south, pickup, east, pickup]
    count: 12
    mean_return: -5.2
  - actions: [west, east, south, east, pickup]
    count: 11
    mean_return: -0.88
  - actions: [south, south, north, east, pickup]
    count: 10
    mean_return: -0.88
  - actions: [south, west, east, east, pickup]
    count: 10
    mean_return: -0.88
  - actions: [dropoff, south, east, pickup]
    count: 8
    mean_return: -8.8
  - actions: [north, south, south, east, pickup]
    count: 8
    mean_return: -0.88
  - actions: [south, east, east, west, pickup]
    count: 7
    mean_return: -0.88
  - actions: [south, east, north, south, pickup]
    count: 7
    mean_return: -0.88
  - actions: [south, north, south, east, pickup]
    count: 6
    mean_return: -0.88
  - actions: [dropoff, south, pickup, east, pickup]
    count: 2
    mean_return: -13.12
  - actions: [east, south, south, north, pickup]
    count: 2
    mean_return: -0.88
  - actions: [north, pickup, south, south, east, pickup]
    count: 2
    mean_return: -6.928
  - actions: [pickup, south, east, dropoff, pickup]
    count: 2
    mean_return: -11.824
  - actions: [pickup, south, east, west, east, pickup]
    count: 2
    mean_return: -10.528
  - actions: [south, east, east, west, west, east, pickup]
    count: 2
    mean_return: -1.9168
  - actions: [south, east, north, pickup, south, pickup]
    count: 2
    mean_return: -3.472
  - actions: [south, west, south, north, east, east, pickup]
    count: 2
    mean_return: -1.9168
  - actions: [dropoff, north, south, south, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [dropoff, pickup, south, north, south, east, pickup]
    count: 1
    mean_return: -16.3168
  - actions: [dropoff, south, east, dropoff, pickup]
    count: 1
    mean_return: -11.824
  - actions: [dropoff, south, east, north, south, west, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, south, east, south, north, pickup]
    count: 1
    mean_return: -10.528
  - actions: [dropoff, south, east, west, dropoff, east, pickup]
    count: 1
    mean_return: -12.0832
  - actions: [dropoff, south, east, west, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [dropoff, south, north, south, east, north, south, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, south, west, east, east, north, south, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [dropoff, south, west, south, north, east, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [east, dropoff, east, west, south, pickup]
    count: 1
    mean_return: -6.928
  - actions: [east, dropoff, south, south, north, pickup]
    count: 1
    mean_return: -6.928
  - actions: [east, east, west, dropoff, south, east, west, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [east, north, south, south, pickup]
    count: 1
    mean_return: -0.88
  - actions: [east, south, east, west, pickup]
    count: 1
    mean_return: -0.88
  - actions: [east, south, west, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [east, west, south, north, pickup, south, east, pickup]
    count: 1
    mean_return: -3.31648
  - actions: [north, south, dropoff, south, east, dropoff, pickup]
    count: 1
    mean_return: -5.85664
  - actions: [north, south, south, east, east, west, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, south, south, east, east, west, west, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, south, south, east, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, south, south, east, south, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, south, south, east, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, west, south, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [pickup, north, south, south, east, east, west, west, east, pickup]
    count: 1
    mean_return: -11.374029
  - actions: [pickup, north, south, south, east, north, south, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [pickup, pickup, south, east, pickup]
    count: 1
    mean_return: -15.28
  - actions: [pickup, pickup, south, north, south, south, north, east, pickup]
    count: 1
    mean_return: -16.690048
  - actions: [pickup, south, north, south, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [pickup, south, north, south, south, north, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [pickup, south, pickup, east, pickup]
    count: 1
    mean_return: -13.12
  - actions: [pickup, west, east, north, south, south, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [pickup, west, east, south, east, west, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [south, dropoff, dropoff, east, pickup]
    count: 1
    mean_return: -9.52
  - actions: [south, dropoff, east, dropoff, pickup]
    count: 1
    mean_return: -8.224
  - actions: [south, dropoff, east, north, west, south, east, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [south, dropoff, north, south, east, pickup]
    count: 1
    mean_return: -6.928
  - actions: [south, dropoff, pickup, east, pickup]
    count: 1
    mean_return: -9.52
  - actions: [south, east, east, dropoff, west, pickup]
    count: 1
    mean_return: -3.472
  - actions: [south, east, east, pickup, west, pickup]
    count: 1
    mean_return: -3.472
  - actions: [south, east, east, south, pickup, west, north, dropoff, pickup]
    count: 1
    mean_return: -3.70839
  - actions: [south, east, east, west, dropoff, east, west, pickup]
    count: 1
    mean_return: -3.31648
  - actions: [south, east, east, west, east, west, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, east, north, south, dropoff, pickup]
    count: 1
    mean_return: -2.6944
  - actions: [south, east, north, south, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, east, south, pickup, north, pickup]
    count: 1
    mean_return: -3.472
  - actions: [south, east, south, south, north, north, south, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, east, south, west, north, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, east, west, dropoff, east, pickup]
    count: 1
    mean_return: -3.472
  - actions: [south, east, west, east, dropoff, pickup]
    count: 1
    mean_return: -2.6944
  - actions: [south, east, west, east, south, east, west, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, north, east, north, south, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, north, east, south, pickup]
    count: 1
    mean_return: -0.88
  - actions: [south, north, north, south, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, north, pickup, south, east, pickup]
    count: 1
    mean_return: -4.768
  - actions: [south, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.6944
  - actions: [south, north, south, east, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, north, south, east, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, north, south, north, east, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, north, south, pickup, east, pickup]
    count: 1
    mean_return: -3.472
  - actions: [south, north, south, pickup, pickup, east, pickup]
    count: 1
    mean_return: -5.0272
  - actions: [south, north, south, south, north, dropoff, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [south, north, south, south, north, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, pickup, dropoff, east, pickup]
    count: 1
    mean_return: -9.52
  - actions: [south, pickup, east, dropoff, pickup]
    count: 1
    mean_return: -8.224
  - actions: [south, pickup, east, east, west, pickup]
    count: 1
    mean_return: -6.928
  - actions: [south, pickup, north, dropoff, south, east, pickup]
    count: 1
    mean_return: -9.2608
  - actions: [south, pickup, pickup, east, pickup]
    count: 1
    mean_return: -9.52
  - actions: [south, pickup, south, north, west, east, east, dropoff, pickup]
    count: 1
    mean_return: -7.94199
  - actions: [south, pickup, west, east, east, pickup]
    count: 1
    mean_return: -6.928
  - actions: [south, south, north, dropoff, east, pickup]
    count: 1
    mean_return: -3.472
  - actions: [south, south, north, east, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, south, north, east, west, pickup, east, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [south, south, north, north, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, south, north, pickup, east, pickup]
    count: 1
    mean_return: -3.472
  - actions: [south, south, north, west, pickup, west, east, east, east, pickup]
    count: 1
    mean_return: -3.540429
  - actions: [south, south, west, north, west, east, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, west, east, east, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, east, north, west, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [south, west, north, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, pickup, east, east, pickup]
    count: 1
    mean_return: -4.768
  - actions: [south, west, west, east, east, east, north, south, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, east, east, south, pickup]
    count: 1
    mean_return: -0.88
  - actions: [west, east, north, south, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, east, pickup, pickup, south, east, pickup]
    count: 1
    mean_return: -7.1008
  - actions: [west, east, pickup, south, east, pickup]
    count: 1
    mean_return: -4.768
  - actions: [west, east, pickup, west, east, north, south, south, east, pickup]
    count: 1
    mean_return: -5.614029
  - actions: [west, east, south, dropoff, east, pickup]
    count: 1
    mean_return: -3.472
  - actions: [west, east, south, east, dropoff, pickup]
    count: 1
    mean_return: -2.6944
  - actions: [west, east, south, east, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, north, south, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, north, south, east, south, west, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, north, south, west, east, south, east, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, south, east, east, pickup]
    count: 1
    mean_return: -0.88
- state: [1, 3, false]
  options:
  - actions: [south, south, west, west, south, dropoff]
    count: 14
    mean_return: -0.7504
  - actions: [south, north, south, south, west, west, south, dropoff]
    count: 2
    mean_return: -1.870144
  - actions: [west, south, west, south, south, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [dropoff, south, east, west, west, pickup, west, south, south, dropoff]
    count: 1
    mean_return: -11.973092
  - actions: [dropoff, south, north, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -11.122086
  - actions: [east, south, east, south, south, west, west, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, west, south, west, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [north, north, south, south, west, south, south, south, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [pickup, south, south, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -11.122086
  - actions: [south, east, west, west, pickup, west, south, south, dropoff]
    count: 1
    mean_return: -3.288486
  - actions: [south, south, south, dropoff, west, west, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [south, south, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, south, west, south, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, south, west, west, dropoff, dropoff, south, dropoff]
    count: 1
    mean_return: -3.736384
  - actions: [south, south, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.61664
  - actions: [south, south, west, west, east, north, west, south, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [south, south, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, south, south, south, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, west, west, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, dropoff, south, east, south, south, west, west, dropoff]
    count: 1
    mean_return: -7.522086
  - actions: [west, east, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
- state: [1, 3, true]
  options:
  - actions: [south, pickup]
    count: 35
    mean_return: 5.0
  - actions: [south, east, west, pickup]
    count: 3
    mean_return: 0.2
  - actions: [south, south, north, pickup]
    count: 3
    mean_return: 0.2
  - actions: [south, west, east, pickup]
    count: 3
    mean_return: 0.2
  - actions: [pickup, south, pickup]
    count: 2
    mean_return: -7.0
  - actions: [south, dropoff, pickup]
    count: 2
    mean_return: -3.4
  - actions: [south, north, south, pickup]
    count: 2
    mean_return: 0.2
  - actions: [dropoff, east, west, south, pickup]
    count: 1
    mean_return: -9.88
  - actions: [dropoff, south, east, west, pickup]
    count: 1
    mean_return: -9.88
  - actions: [dropoff, south, south, north, east, west, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [dropoff, south, south, north, pickup]
    count: 1
    mean_return: -9.88
  - actions: [east, dropoff, west, dropoff, south, south, north, east, west, pickup]
    count: 1
    mean_return: -9.718029
  - actions: [east, south, west, pickup]
    count: 1
    mean_return: 0.2
  - actions: [east, west, dropoff, south, east, west, pickup]
    count: 1
    mean_return: -5.1568
  - actions: [east, west, south, pickup]
    count: 1
    mean_return: 0.2
  - actions: [north, east, south, west, south, north, south, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, south, south, pickup]
    count: 1
    mean_return: 0.2
  - actions: [pickup, north, east, south, west, south, north, south, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [south, south, north, east, west, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, south, east, pickup]
    count: 1
    mean_return: 0.2
  - actions: [west, south, east, west, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, south, north, pickup, south, east, pickup]
    count: 1
    mean_return: -3.8608
- state: [1, 4, false]
  options:
  - actions: [east, west, south, south, west, west, south, dropoff]
    count: 2
    mean_return: -1.870144
  - actions: [west, south, south, west, west, south, dropoff]
    count: 2
    mean_return: -1.45024
  - actions: [east, south, dropoff, west, dropoff, west, west, south, south, dropoff]
    count: 1
    mean_return: -6.679652
  - actions: [south, dropoff, west, dropoff, west, west, south, south, dropoff]
    count: 1
    mean_return: -9.466086
  - actions: [south, east, south, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, east, south, west, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, west, west, south, south, east, dropoff, west, dropoff]
    count: 1
    mean_return: -2.525194
  - actions: [west, west, south, west, south, south, dropoff]
    count: 1
    mean_return: -1.45024
- state: [1, 4, true]
  options:
  - actions: [dropoff, west, dropoff, south, south, north, east, west, pickup]
    count: 1
    mean_return: -14.530048
  - actions: [south, east, west, west, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, west, pickup]
    count: 1
    mean_return: 2.0
  - actions: [west, dropoff, south, east, west, pickup]
    count: 1
    mean_return: -6.928
  - actions: [west, dropoff, south, south, north, east, west, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [west, south, north, south, pickup]
    count: 1
    mean_return: -0.88
  - actions: [west, south, pickup]
    count: 1
    mean_return: 2.0
- state: [2, 0, false]
  options:
  - actions: [east, south, south, dropoff]
    count: 4
    mean_return: 2.36
  - actions: [north, south, east, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [north, west, pickup, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -5.362086
  - actions: [south, east, south, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, pickup, east, east, west, south, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [south, south, west, east, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [south, west, east, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, north, south, east, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, north, west, pickup, east, south, south, south, south, dropoff]
    count: 1
    mean_return: -4.217252
  - actions: [west, south, pickup, east, east, west, south, dropoff]
    count: 1
    mean_return: -5.110144
- state: [2, 0, true]
  options:
  - actions: [east, east, east, pickup]
    count: 11
    mean_return: 0.2
  - actions: [dropoff, east, east, east, pickup]
    count: 1
    mean_return: -9.88
  - actions: [east, east, east, north, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, east, east, south, north, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, east, south, north, east, east, west, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, east, south, south, south, north, north, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, east, south, west, north, north, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [east, north, east, east, south, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, east, south, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, west, east, pickup, south, east, east, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [north, west, south, west, pickup, east, east, east, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [pickup, east, east, east, pickup]
    count: 1
    mean_return: -9.88
  - actions: [south, dropoff, east, dropoff, north, north, east, south, east, pickup]
    count: 1
    mean_return: -9.718029
  - actions: [south, north, east, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, south, north, east, east, east, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, east, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [west, north, west, east, pickup, south, east, east, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [west, north, west, south, west, pickup, east, east, east, pickup]
    count: 1
    mean_return: -3.073869
  - actions: [west, pickup, east, east, east, pickup]
    count: 1
    mean_return: -6.928
- state: [2, 1, false]
  options:
  - actions: [south, south, dropoff]
    count: 44
    mean_return: 5.6
  - actions: [south, south, south, dropoff]
    count: 5
    mean_return: 2.36
  - actions: [pickup, south, south, dropoff]
    count: 4
    mean_return: -6.64
  - actions: [dropoff, south, south, dropoff]
    count: 3
    mean_return: -6.64
  - actions: [east, west, south, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [south, east, west, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [south, pickup, south, dropoff]
    count: 2
    mean_return: -3.04
  - actions: [south, south, east, west, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [west, east, south, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [dropoff, east, west, south, south, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [dropoff, south, south, north, south, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [dropoff, south, south, south, dropoff]
    count: 1
    mean_return: -8.584
  - actions: [east, south, west, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [east, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [east, west, north, south, west, south, south, west, east, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [north, pickup, south, south, pickup, south, dropoff]
    count: 1
    mean_return: -8.01664
  - actions: [north, south, south, north, south, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [north, south, south, south, pickup, dropoff]
    count: 1
    mean_return: -1.9168
  - actions: [north, south, west, south, east, south, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [north, south, west, south, south, west, east, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [pickup, dropoff, east, west, south, south, dropoff]
    count: 1
    mean_return: -15.85024
  - actions: [south, east, west, south, west, east, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, north, south, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, pickup, west, east, south, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [south, south, east, dropoff, west, dropoff]
    count: 1
    mean_return: -2.6944
  - actions: [south, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, south, north, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [south, south, north, south, north, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, south, pickup, dropoff]
    count: 1
    mean_return: -0.88
  - actions: [south, south, pickup, east, west, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [south, south, south, east, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, south, south, pickup, west, east, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [south, south, west, east, north, north, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, north, south, west, east, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, east, south, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, south, south, west, east, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, west, south, pickup, east, east, west, south, dropoff]
    count: 1
    mean_return: -4.066086
- state: [2, 1, true]
  options:
  - actions: [east, east, pickup]
    count: 47
    mean_return: 2.0
  - actions: [north, east, south, east, pickup]
    count: 4
    mean_return: -0.88
  - actions: [east, east, north, south, pickup]
    count: 3
    mean_return: -0.88
  - actions: [west, east, east, east, pickup]
    count: 3
    mean_return: -0.88
  - actions: [east, east, south, north, pickup]
    count: 2
    mean_return: -0.88
  - actions: [east, north, south, east, pickup]
    count: 2
    mean_return: -0.88
  - actions: [east, south, north, east, pickup]
    count: 2
    mean_return: -0.88
  - actions: [south, north, east, east, pickup]
    count: 2
    mean_return: -0.88
  - actions: [dropoff, east, east, pickup]
    count: 1
    mean_return: -8.8
  - actions: [east, dropoff, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -8.01664
  - actions: [east, east, dropoff, north, south, west, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [east, east, dropoff, pickup]
    count: 1
    mean_return: -3.04
  - actions: [east, east, north, south, east, west, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, north, south, dropoff, pickup, east, pickup]
    count: 1
    mean_return: -5.0272
  - actions: [east, north, west, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, south, north, east, east, west, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, south, south, south, north, north, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, west, north, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, south, west, north, north, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, west, east, north, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [north, east, east, south, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [pickup, east, east, pickup]
    count: 1
    mean_return: -8.8
  - actions: [pickup, west, east, east, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [pickup, west, north, east, south, east, east, pickup]
    count: 1
    mean_return: -11.15008
  - actions: [south, east, north, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [west, east, east, east, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, east, east, south, north, east, east, west, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, north, east, south, east, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, south, south, north, east, east, east, north, pickup]
    count: 1
    mean_return: -2.290048
- state: [2, 2, false]
  options:
  - actions: [west, south, south, dropoff]
    count: 24
    mean_return: 2.36
  - actions: [south, west, south, dropoff]
    count: 4
    mean_return: 2.36
  - actions: [east, south, west, west, south, dropoff]
    count: 3
    mean_return: -0.7504
  - actions: [west, pickup, south, south, dropoff]
    count: 3
    mean_return: -4.984
  - actions: [west, dropoff, south, south, dropoff]
    count: 2
    mean_return: -4.984
  - actions: [west, south, south, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [dropoff, north, west, south, south, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [dropoff, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -12.9904
  - actions: [east, south, south, east, north, south, west, west, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [east, south, south, west, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [east, south, west, north, west, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [east, south, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [north, south, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [north, west, south, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [pickup, west, south, south, dropoff]
    count: 1
    mean_return: -8.584
  - actions: [south, south, south, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [south, west, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, east, south, west, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, east, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [west, east, west, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, north, south, south, north, south, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, north, south, south, south, pickup, dropoff]
    count: 1
    mean_return: -2.15008
  - actions: [west, north, south, west, south, east, south, south, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, north, south, west, south, south, west, east, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, pickup, dropoff, east, west, south, south, dropoff]
    count: 1
    mean_return: -10.510144
  - actions: [west, south, east, west, south, west, east, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [west, south, pickup, west, east, south, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [west, south, south, east, dropoff, west, dropoff]
    count: 1
    mean_return: -2.61664
  - actions: [west, south, south, east, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, south, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, south, north, south, north, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, south, pickup, east, west, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [west, south, south, south, east, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, west, south, pickup, east, east, west, south, dropoff]
    count: 1
    mean_return: -3.439652
- state: [2, 2, true]
  options:
  - actions: [east, pickup]
    count: 496
    mean_return: 5.0
  - actions: [east, dropoff, pickup]
    count: 20
    mean_return: -3.4
  - actions: [east, south, north, pickup]
    count: 19
    mean_return: 0.2
  - actions: [dropoff, east, pickup]
    count: 18
    mean_return: -7.0
  - actions: [east, west, east, pickup]
    count: 16
    mean_return: 0.2
  - actions: [pickup, east, pickup]
    count: 16
    mean_return: -7.0
  - actions: [south, north, east, pickup]
    count: 12
    mean_return: 0.2
  - actions: [west, east, east, pickup]
    count: 11
    mean_return: 0.2
  - actions: [east, north, south, pickup]
    count: 10
    mean_return: 0.2
  - actions: [north, south, east, pickup]
    count: 10
    mean_return: 0.2
  - actions: [east, east, west, pickup]
    count: 9
    mean_return: 0.2
  - actions: [east, east, west, west, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [east, north, pickup, south, pickup]
    count: 2
    mean_return: -4.12
  - actions: [north, south, east, dropoff, pickup]
    count: 2
    mean_return: -2.824
  - actions: [west, south, north, east, east, pickup]
    count: 2
    mean_return: -1.528
  - actions: [dropoff, dropoff, east, pickup]
    count: 1
    mean_return: -14.2
  - actions: [dropoff, east, dropoff, pickup]
    count: 1
    mean_return: -12.04
  - actions: [dropoff, east, north, west, south, east, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [dropoff, north, south, east, dropoff, pickup]
    count: 1
    mean_return: -11.6944
  - actions: [dropoff, north, south, east, pickup]
    count: 1
    mean_return: -9.88
  - actions: [dropoff, pickup, east, pickup]
    count: 1
    mean_return: -14.2
  - actions: [east, dropoff, north, south, west, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [east, east, dropoff, west, pickup]
    count: 1
    mean_return: -4.12
  - actions: [east, east, pickup, west, pickup]
    count: 1
    mean_return: -4.12
  - actions: [east, east, south, pickup, west, north, dropoff, pickup]
    count: 1
    mean_return: -4.513984
  - actions: [east, east, west, dropoff, east, west, pickup]
    count: 1
    mean_return: -3.8608
  - actions: [east, east, west, east, west, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, north, south, dropoff, pickup]
    count: 1
    mean_return: -2.824
  - actions: [east, north, south, east, west, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, north, south, north, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, north, south, west, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, north, west, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, south, east, west, north, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, south, pickup, north, pickup]
    count: 1
    mean_return: -4.12
  - actions: [east, south, south, north, north, south, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, south, west, north, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [east, west, dropoff, east, pickup]
    count: 1
    mean_return: -4.12
  - actions: [east, west, east, dropoff, pickup]
    count: 1
    mean_return: -2.824
  - actions: [east, west, east, north, south, north, south, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, west, east, south, east, west, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, west, pickup, east, pickup]
    count: 1
    mean_return: -4.12
  - actions: [north, dropoff, south, east, pickup]
    count: 1
    mean_return: -6.28
  - actions: [north, east, north, south, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, east, south, pickup]
    count: 1
    mean_return: 0.2
  - actions: [north, north, south, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, pickup, south, east, pickup]
    count: 1
    mean_return: -6.28
  - actions: [north, south, dropoff, pickup, east, pickup]
    count: 1
    mean_return: -6.712
  - actions: [north, south, east, north, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, south, east, west, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, south, north, east, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, south, pickup, east, pickup]
    count: 1
    mean_return: -4.12
  - actions: [north, south, pickup, pickup, east, pickup]
    count: 1
    mean_return: -6.712
  - actions: [north, south, south, north, dropoff, east, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [north, south, south, north, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, west, east, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, west, north, south, west, east, south, east, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [pickup, dropoff, east, pickup]
    count: 1
    mean_return: -14.2
  - actions: [pickup, east, dropoff, pickup]
    count: 1
    mean_return: -12.04
  - actions: [pickup, east, east, west, pickup]
    count: 1
    mean_return: -9.88
  - actions: [pickup, north, dropoff, south, east, pickup]
    count: 1
    mean_return: -13.768
  - actions: [pickup, pickup, east, pickup]
    count: 1
    mean_return: -14.2
  - actions: [pickup, south, north, west, east, east, dropoff, pickup]
    count: 1
    mean_return: -11.569984
  - actions: [pickup, west, east, east, pickup]
    count: 1
    mean_return: -9.88
  - actions: [south, north, dropoff, east, pickup]
    count: 1
    mean_return: -4.12
  - actions: [south, north, east, east, west, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, north, east, west, east, north, south, north, south, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [south, north, east, west, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, north, east, west, pickup, east, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [south, north, north, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, north, pickup, east, pickup]
    count: 1
    mean_return: -4.12
  - actions: [south, north, west, east, east, dropoff, pickup]
    count: 1
    mean_return: -2.61664
  - actions: [south, north, west, pickup, west, east, east, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [south, south, south, north, north, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, north, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, west, north, north, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [south, west, north, west, east, east, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, east, east, dropoff, pickup]
    count: 1
    mean_return: -2.824
  - actions: [west, east, east, north, south, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, east, north, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, east, north, west, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, north, east, south, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, pickup, east, east, pickup]
    count: 1
    mean_return: -6.28
  - actions: [west, pickup, west, east, east, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [west, west, east, east, east, north, south, pickup]
    count: 1
    mean_return: -2.15008
- state: [2, 3, false]
  options:
  - actions: [south, west, west, south, dropoff]
    count: 256
    mean_return: 0.416
  - actions: [south, west, west, dropoff, south, dropoff]
    count: 14
    mean_return: -2.6944
  - actions: [south, west, south, west, dropoff]
    count: 13
    mean_return: 0.416
  - actions: [south, south, west, west, dropoff]
    count: 12
    mean_return: 0.416
  - actions: [south, west, east, west, west, south, dropoff]
    count: 12
    mean_return: -1.45024
  - actions: [south, west, west, south, south, dropoff]
    count: 12
    mean_return: -0.7504
  - actions: [west, west, south, south, dropoff]
    count: 12
    mean_return: 0.416
  - actions: [dropoff, south, west, west, south, dropoff]
    count: 11
    mean_return: -9.7504
  - actions: [east, west, south, west, west, south, dropoff]
    count: 11
    mean_return: -1.45024
  - actions: [north, south, south, west, west, south, dropoff]
    count: 11
    mean_return: -1.45024
  - actions: [south, dropoff, west, west, south, dropoff]
    count: 11
    mean_return: -6.1504
  - actions: [south, west, dropoff, west, south, dropoff]
    count: 11
    mean_return: -3.9904
  - actions: [south, west, west, west, east, south, dropoff]
    count: 11
    mean_return: -1.45024
  - actions: [south, west, west, east, west, south, dropoff]
    count: 10
    mean_return: -1.45024
  - actions: [south, west, west, south, west, east, dropoff]
    count: 10
    mean_return: -1.45024
  - actions: [south, pickup, west, west, south, dropoff]
    count: 9
    mean_return: -6.1504
  - actions: [south, east, west, west, west, south, dropoff]
    count: 8
    mean_return: -1.45024
  - actions: [south, west, pickup, west, south, dropoff]
    count: 8
    mean_return: -3.9904
  - actions: [south, west, west, pickup, south, dropoff]
    count: 8
    mean_return: -2.6944
  - actions: [south, west, west, south, north, south, dropoff]
    count: 8
    mean_return: -1.45024
  - actions: [south, north, south, west, west, south, dropoff]
    count: 7
    mean_return: -1.45024
  - actions: [south, west, west, south, east, west, dropoff]
    count: 7
    mean_return: -1.45024
  - actions: [south, west, west, south, pickup, dropoff]
    count: 7
    mean_return: -1.9168
  - actions: [south, west, north, west, south, south, dropoff]
    count: 6
    mean_return: -1.45024
  - actions: [pickup, south, west, west, south, dropoff]
    count: 4
    mean_return: -9.7504
  - actions: [south, west, west, north, south, south, dropoff]
    count: 3
    mean_return: -1.45024
  - actions: [west, east, south, west, west, south, dropoff]
    count: 3
    mean_return: -1.45024
  - actions: [dropoff, south, west, north, west, south, south, dropoff]
    count: 2
    mean_return: -10.870144
  - actions: [dropoff, west, west, south, south, dropoff]
    count: 2
    mean_return: -9.7504
  - actions: [east, west, south, west, west, dropoff, south, dropoff]
    count: 2
    mean_return: -2.569984
  - actions: [pickup, south, east, west, west, west, south, dropoff]
    count: 2
    mean_return: -10.870144
  - actions: [south, dropoff, south, south, west, west, dropoff]
    count: 2
    mean_return: -6.85024
  - actions: [south, dropoff, west, west, east, west, south, dropoff]
    count: 2
    mean_return: -7.270144
  - actions: [south, east, pickup, west, west, west, south, dropoff]
    count: 2
    mean_return: -5.110144
  - actions: [south, north, dropoff, south, west, west, south, dropoff]
    count: 2
    mean_return: -5.110144
  - actions: [south, pickup, south, west, west, dropoff]
    count: 2
    mean_return: -6.1504
  - actions: [south, west, east, west, west, south, west, east, dropoff]
    count: 2
    mean_return: -2.122086
  - actions: [south, west, pickup, west, north, south, south, dropoff]
    count: 2
    mean_return: -5.110144
  - actions: [south, west, west, dropoff, pickup, south, dropoff]
    count: 2
    mean_return: -4.56064
  - actions: [south, west, west, east, west, dropoff, south, dropoff]
    count: 2
    mean_return: -2.569984
  - actions: [south, west, west, north, west, east, south, south, dropoff]
    count: 2
    mean_return: -2.122086
  - actions: [south, west, west, west, dropoff, east, south, dropoff]
    count: 2
    mean_return: -3.036544
  - actions: [west, south, west, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [dropoff, dropoff, south, west, west, south, dropoff]
    count: 1
    mean_return: -15.85024
  - actions: [dropoff, east, west, south, west, west, south, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [dropoff, pickup, south, west, south, south, west, dropoff]
    count: 1
    mean_return: -16.270144
  - actions: [dropoff, south, dropoff, west, west, south, dropoff]
    count: 1
    mean_return: -13.69024
  - actions: [dropoff, south, east, pickup, west, west, west, south, dropoff]
    count: 1
    mean_return: -13.066086
  - actions: [dropoff, south, north, south, west, west, south, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [dropoff, south, south, east, pickup, west, west, west, dropoff]
    count: 1
    mean_return: -12.288486
  - actions: [dropoff, south, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -12.39424
  - actions: [dropoff, south, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [east, east, south, west, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [east, south, north, west, south, dropoff, west, west, south, dropoff]
    count: 1
    mean_return: -2.973092
  - actions: [east, west, north, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, pickup, south, west, west, south, dropoff]
    count: 1
    mean_return: -5.110144
  - actions: [east, west, pickup, west, east, south, west, west, south, dropoff]
    count: 1
    mean_return: -5.513252
  - actions: [east, west, south, east, west, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, south, south, west, south, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [east, west, south, south, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [east, west, south, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [east, west, south, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, south, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, south, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, west, pickup, west, south, south, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [north, dropoff, south, north, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -7.673252
  - actions: [north, east, west, west, south, west, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [north, pickup, south, south, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -7.673252
  - actions: [north, south, south, south, dropoff, west, west, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [north, south, south, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [north, south, south, west, south, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, south, south, west, west, dropoff, dropoff, south, dropoff]
    count: 1
    mean_return: -3.24183
  - actions: [north, south, south, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.569984
  - actions: [north, south, west, west, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, west, east, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [north, west, south, west, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [pickup, dropoff, south, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -16.522086
  - actions: [pickup, east, west, south, west, west, south, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [pickup, south, dropoff, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -14.362086
  - actions: [pickup, south, dropoff, west, west, south, dropoff]
    count: 1
    mean_return: -13.69024
  - actions: [pickup, south, dropoff, west, west, south, south, dropoff]
    count: 1
    mean_return: -14.110144
  - actions: [pickup, south, north, dropoff, south, west, west, south, dropoff]
    count: 1
    mean_return: -13.066086
  - actions: [pickup, south, west, dropoff, south, west, dropoff]
    count: 1
    mean_return: -12.39424
  - actions: [pickup, south, west, south, south, west, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [pickup, south, west, west, pickup, south, dropoff]
    count: 1
    mean_return: -11.61664
  - actions: [pickup, south, west, west, south, north, south, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [pickup, south, west, west, south, pickup, dropoff]
    count: 1
    mean_return: -11.15008
  - actions: [pickup, west, east, south, west, west, south, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [pickup, west, west, south, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -11.273252
  - actions: [south, dropoff, east, west, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -7.673252
  - actions: [south, dropoff, pickup, west, west, south, dropoff]
    count: 1
    mean_return: -10.09024
  - actions: [south, dropoff, west, pickup, west, south, dropoff]
    count: 1
    mean_return: -8.79424
  - actions: [south, dropoff, west, west, north, dropoff, south, south, dropoff]
    count: 1
    mean_return: -8.221926
  - actions: [south, dropoff, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -7.270144
  - actions: [south, dropoff, west, west, south, south, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [south, east, dropoff, west, south, west, west, dropoff]
    count: 1
    mean_return: -5.110144
  - actions: [south, east, east, south, west, west, east, west, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [south, east, east, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, east, south, pickup, west, pickup, west, west, dropoff]
    count: 1
    mean_return: -4.765926
  - actions: [south, east, south, south, west, west, pickup, pickup, west, dropoff]
    count: 1
    mean_return: -2.945098
  - actions: [south, east, west, east, west, south, west, south, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [south, east, west, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.569984
  - actions: [south, north, north, south, west, west, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, north, south, dropoff, west, pickup, west, south, dropoff]
    count: 1
    mean_return: -4.765926
  - actions: [south, north, south, dropoff, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -4.217252
  - actions: [south, north, south, south, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, north, south, west, dropoff, pickup, dropoff, west, south, dropoff]
    count: 1
    mean_return: -4.559396
  - actions: [south, north, south, west, dropoff, west, south, pickup, dropoff]
    count: 1
    mean_return: -3.540429
  - actions: [south, north, south, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, north, south, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.569984
  - actions: [south, pickup, dropoff, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -10.762086
  - actions: [south, pickup, pickup, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -10.762086
  - actions: [south, pickup, south, north, west, west, south, dropoff]
    count: 1
    mean_return: -7.270144
  - actions: [south, pickup, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -8.79424
  - actions: [south, pickup, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -8.01664
  - actions: [south, pickup, west, west, south, north, south, dropoff]
    count: 1
    mean_return: -7.270144
  - actions: [south, pickup, west, west, south, pickup, north, south, dropoff]
    count: 1
    mean_return: -8.221926
  - actions: [south, pickup, west, west, west, east, south, dropoff]
    count: 1
    mean_return: -7.270144
  - actions: [south, south, dropoff, west, west, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [south, south, dropoff, west, west, west, east, dropoff]
    count: 1
    mean_return: -5.110144
  - actions: [south, south, east, north, south, west, west, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, south, east, pickup, west, west, west, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [south, south, south, west, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, south, west, dropoff, west, dropoff]
    count: 1
    mean_return: -2.6944
  - actions: [south, south, west, south, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, south, west, west, east, pickup, west, dropoff]
    count: 1
    mean_return: -2.569984
  - actions: [south, south, west, west, east, west, pickup, dropoff]
    count: 1
    mean_return: -2.290048
  - actions: [south, south, west, west, pickup, dropoff]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, dropoff, east, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -5.513252
  - actions: [south, west, dropoff, east, west, west, south, dropoff]
    count: 1
    mean_return: -5.110144
  - actions: [south, west, dropoff, pickup, dropoff, west, south, dropoff]
    count: 1
    mean_return: -8.220544
  - actions: [south, west, dropoff, south, west, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [south, west, dropoff, west, pickup, south, dropoff]
    count: 1
    mean_return: -5.85664
  - actions: [south, west, dropoff, west, south, pickup, dropoff]
    count: 1
    mean_return: -5.39008
  - actions: [south, west, dropoff, west, south, south, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [south, west, east, pickup, west, south, west, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [south, west, north, dropoff, north, west, south, south, south, dropoff]
    count: 1
    mean_return: -4.217252
  - actions: [south, west, north, dropoff, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -4.765926
  - actions: [south, west, north, south, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, west, north, west, south, south, east, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, north, west, south, south, pickup, east, west, dropoff]
    count: 1
    mean_return: -2.693156
  - actions: [south, west, north, west, south, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, pickup, east, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -6.061926
  - actions: [south, west, pickup, pickup, west, south, dropoff]
    count: 1
    mean_return: -6.63424
  - actions: [south, west, pickup, west, south, east, west, dropoff]
    count: 1
    mean_return: -5.110144
  - actions: [south, west, pickup, west, west, east, south, dropoff]
    count: 1
    mean_return: -5.110144
  - actions: [south, west, pickup, west, west, east, south, east, west, dropoff]
    count: 1
    mean_return: -5.513252
  - actions: [south, west, south, south, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, west, west, dropoff, dropoff, south, dropoff]
    count: 1
    mean_return: -4.56064
  - actions: [south, west, west, dropoff, pickup, south, pickup, dropoff]
    count: 1
    mean_return: -5.400448
  - actions: [south, west, west, dropoff, west, east, pickup, south, dropoff]
    count: 1
    mean_return: -4.48599
  - actions: [south, west, west, east, dropoff, south, west, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [south, west, west, east, north, west, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, west, east, west, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, west, north, dropoff, south, south, south, dropoff]
    count: 1
    mean_return: -3.288486
  - actions: [south, west, west, north, south, south, east, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, west, pickup, dropoff, south, dropoff]
    count: 1
    mean_return: -4.56064
  - actions: [south, west, west, pickup, pickup, south, dropoff]
    count: 1
    mean_return: -4.56064
  - actions: [south, west, west, pickup, south, east, west, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [south, west, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [south, west, west, pickup, west, east, south, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [south, west, west, south, east, south, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, west, south, east, west, east, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, west, south, east, west, east, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [south, west, west, south, north, north, pickup, south, south, dropoff]
    count: 1
    mean_return: -2.693156
  - actions: [south, west, west, south, pickup, pickup, dropoff]
    count: 1
    mean_return: -3.31648
  - actions: [south, west, west, south, west, pickup, east, dropoff]
    count: 1
    mean_return: -2.569984
  - actions: [south, west, west, west, east, east, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, west, west, east, south, north, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, west, west, west, east, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.54199
  - actions: [south, west, west, west, east, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, east, south, west, north, west, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, east, south, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, north, south, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [west, pickup, west, south, south, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [west, south, south, south, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, west, east, south, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, east, west, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, north, south, south, south, pickup, dropoff]
    count: 1
    mean_return: -2.290048
  - actions: [west, west, pickup, dropoff, east, west, south, south, dropoff]
    count: 1
    mean_return: -7.306086
  - actions: [west, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [west, west, south, east, west, south, west, east, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, west, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.6944
  - actions: [west, west, south, pickup, west, east, south, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [west, west, south, south, east, dropoff, west, dropoff]
    count: 1
    mean_return: -2.569984
  - actions: [west, west, south, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, west, south, south, north, south, north, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, west, south, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, west, south, south, south, east, west, dropoff]
    count: 1
    mean_return: -1.870144
- state: [2, 3, true]
  options:
  - actions: [dropoff, pickup]
    count: 23
    mean_return: -4.0
  - actions: [south, north, pickup]
    count: 23
    mean_return: 2.0
  - actions: [west, east, pickup]
    count: 23
    mean_return: 2.0
  - actions: [east, west, pickup]
    count: 15
    mean_return: 2.0
  - actions: [north, south, pickup]
    count: 12
    mean_return: 2.0
  - actions: [east, west, west, east, pickup]
    count: 2
    mean_return: -0.88
  - actions: [north, pickup, south, pickup]
    count: 2
    mean_return: -5.2
  - actions: [north, south, west, east, pickup]
    count: 2
    mean_return: -0.88
  - actions: [dropoff, east, west, pickup]
    count: 1
    mean_return: -8.8
  - actions: [dropoff, north, south, west, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [east, dropoff, west, pickup]
    count: 1
    mean_return: -5.2
  - actions: [east, pickup, west, pickup]
    count: 1
    mean_return: -5.2
  - actions: [east, south, pickup, west, north, dropoff, pickup]
    count: 1
    mean_return: -5.85664
  - actions: [east, west, dropoff, east, west, pickup]
    count: 1
    mean_return: -4.768
  - actions: [east, west, east, west, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, south, dropoff, pickup]
    count: 1
    mean_return: -3.04
  - actions: [north, south, east, west, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, south, north, south, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, west, south, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [south, east, west, north, pickup]
    count: 1
    mean_return: -0.88
  - actions: [south, north, east, west, pickup]
    count: 1
    mean_return: -0.88
  - actions: [south, pickup, north, pickup]
    count: 1
    mean_return: -5.2
  - actions: [south, south, north, north, south, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, west, north, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [west, dropoff, east, pickup]
    count: 1
    mean_return: -5.2
  - actions: [west, east, dropoff, pickup]
    count: 1
    mean_return: -3.04
  - actions: [west, east, north, south, north, south, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, east, south, east, west, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, pickup, east, pickup]
    count: 1
    mean_return: -5.2
- state: [2, 4, false]
  options:
  - actions: [west, south, west, west, south, dropoff]
    count: 11
    mean_return: -0.7504
  - actions: [east, south, west, west, west, south, dropoff]
    count: 2
    mean_return: -1.45024
  - actions: [south, west, west, west, south, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [west, south, west, west, dropoff, south, dropoff]
    count: 2
    mean_return: -2.61664
  - actions: [dropoff, west, dropoff, west, west, south, south, dropoff]
    count: 1
    mean_return: -14.110144
  - actions: [east, south, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, east, west, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [pickup, west, south, west, west, east, west, dropoff, south, dropoff]
    count: 1
    mean_return: -11.525194
  - actions: [south, north, west, south, dropoff, west, west, south, dropoff]
    count: 1
    mean_return: -3.288486
  - actions: [south, south, west, west, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, dropoff, west, west, south, south, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [west, north, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, pickup, south, west, west, south, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [west, pickup, west, east, south, west, west, south, dropoff]
    count: 1
    mean_return: -7.522086
  - actions: [west, south, dropoff, west, west, south, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [west, south, east, west, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, south, west, south, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, south, south, west, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, south, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [west, south, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, west, west, east, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.54199
  - actions: [west, south, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, west, north, south, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -2.821926
  - actions: [west, west, pickup, west, south, south, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [west, west, west, south, south, east, dropoff, west, dropoff]
    count: 1
    mean_return: -2.54199
- state: [2, 4, true]
  options:
  - actions: [west, pickup]
    count: 18
    mean_return: 5.0
  - actions: [west, west, east, pickup]
    count: 3
    mean_return: 0.2
  - actions: [dropoff, pickup, east, north, south, east, west, west, east, pickup]
    count: 1
    mean_return: -16.774029
  - actions: [dropoff, west, pickup]
    count: 1
    mean_return: -7.0
  - actions: [east, north, south, east, west, west, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [east, west, west, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, south, east, west, west, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [pickup, east, north, south, east, west, west, east, pickup]
    count: 1
    mean_return: -11.290048
  - actions: [pickup, west, pickup]
    count: 1
    mean_return: -7.0
  - actions: [south, pickup, west, north, dropoff, pickup]
    count: 1
    mean_return: -8.0944
  - actions: [west, dropoff, east, west, pickup]
    count: 1
    mean_return: -6.28
  - actions: [west, east, west, pickup]
    count: 1
    mean_return: 0.2
- state: [3, 0, false]
  options:
  - actions: [east, south, dropoff]
    count: 20
    mean_return: 5.6
  - actions: [dropoff, east, south, dropoff]
    count: 2
    mean_return: -6.64
  - actions: [east, east, west, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [east, east, west, south, north, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [east, pickup, south, dropoff]
    count: 1
    mean_return: -3.04
  - actions: [east, south, east, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [east, south, north, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [east, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [east, south, south, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [east, south, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [east, west, east, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [north, east, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [north, south, west, east, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [pickup, east, east, west, south, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [pickup, east, south, dropoff]
    count: 1
    mean_return: -6.64
  - actions: [south, west, east, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [south, west, north, north, east, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, east, east, west, south, north, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, east, south, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [west, east, west, east, south, dropoff]
    count: 1
    mean_return: -0.7504
- state: [3, 0, true]
  options:
  - actions: [dropoff, east, dropoff, north, north, east, south, east, pickup]
    count: 1
    mean_return: -14.530048
  - actions: [east, dropoff, north, north, east, south, east, pickup]
    count: 1
    mean_return: -7.55008
  - actions: [east, east, east, north, pickup]
    count: 1
    mean_return: -0.88
  - actions: [east, north, north, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [east, north, pickup, west, north, east, south, east, east, pickup]
    count: 1
    mean_return: -5.614029
  - actions: [north, dropoff, east, east, east, pickup]
    count: 1
    mean_return: -6.928
  - actions: [north, east, east, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [south, north, east, east, east, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, north, dropoff, east, east, east, pickup]
    count: 1
    mean_return: -5.1568
- state: [3, 1, false]
  options:
  - actions: [south, dropoff]
    count: 467
    mean_return: 11.0
  - actions: [south, south, dropoff]
    count: 23
    mean_return: 5.6
  - actions: [dropoff, south, dropoff]
    count: 20
    mean_return: -3.4
  - actions: [east, west, south, dropoff]
    count: 17
    mean_return: 2.36
  - actions: [south, west, east, dropoff]
    count: 17
    mean_return: 2.36
  - actions: [west, east, south, dropoff]
    count: 16
    mean_return: 2.36
  - actions: [pickup, south, dropoff]
    count: 15
    mean_return: -3.4
  - actions: [south, east, west, dropoff]
    count: 14
    mean_return: 2.36
  - actions: [south, north, south, dropoff]
    count: 13
    mean_return: 2.36
  - actions: [south, pickup, dropoff]
    count: 10
    mean_return: 0.2
  - actions: [north, south, south, dropoff]
    count: 7
    mean_return: 2.36
  - actions: [dropoff, pickup, south, dropoff]
    count: 2
    mean_return: -12.04
  - actions: [east, west, dropoff, south, dropoff]
    count: 2
    mean_return: -2.824
  - actions: [east, west, south, west, east, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [north, south, east, west, south, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [north, west, east, south, south, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [pickup, south, south, dropoff]
    count: 2
    mean_return: -6.64
  - actions: [pickup, west, east, south, dropoff]
    count: 2
    mean_return: -8.584
  - actions: [south, east, west, north, south, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [west, dropoff, east, south, dropoff]
    count: 2
    mean_return: -4.984
  - actions: [dropoff, dropoff, south, dropoff]
    count: 1
    mean_return: -12.04
  - actions: [dropoff, north, north, pickup, south, south, pickup, south, dropoff]
    count: 1
    mean_return: -13.48599
  - actions: [dropoff, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [dropoff, pickup, south, pickup, dropoff]
    count: 1
    mean_return: -15.928
  - actions: [dropoff, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [dropoff, south, west, east, dropoff]
    count: 1
    mean_return: -8.584
  - actions: [dropoff, west, east, pickup, south, dropoff]
    count: 1
    mean_return: -11.6944
  - actions: [east, dropoff, south, west, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [east, east, west, pickup, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -4.765926
  - actions: [east, north, west, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [east, west, south, north, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [east, west, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [east, west, west, west, east, west, east, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [north, dropoff, south, south, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [north, dropoff, south, south, south, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [north, north, pickup, south, south, pickup, south, dropoff]
    count: 1
    mean_return: -5.809984
  - actions: [north, pickup, south, south, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [north, south, south, east, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [north, south, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [north, south, south, south, pickup, west, east, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [north, south, south, west, east, north, north, south, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [pickup, dropoff, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -16.270144
  - actions: [pickup, dropoff, south, dropoff]
    count: 1
    mean_return: -12.04
  - actions: [pickup, north, south, south, south, pickup, west, east, dropoff]
    count: 1
    mean_return: -11.821926
  - actions: [pickup, pickup, south, dropoff]
    count: 1
    mean_return: -12.04
  - actions: [pickup, south, east, west, dropoff]
    count: 1
    mean_return: -8.584
  - actions: [pickup, south, pickup, dropoff]
    count: 1
    mean_return: -9.88
  - actions: [south, east, dropoff, west, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [south, east, south, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [south, east, west, east, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, east, west, east, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [south, east, west, pickup, east, west, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [south, east, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, north, north, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [south, north, south, east, west, pickup, east, west, dropoff]
    count: 1
    mean_return: -2.821926
  - actions: [south, north, south, north, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, pickup, east, west, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [south, pickup, north, south, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [south, pickup, pickup, dropoff]
    count: 1
    mean_return: -6.28
  - actions: [south, pickup, south, dropoff]
    count: 1
    mean_return: -3.04
  - actions: [south, south, east, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [south, south, pickup, west, east, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [south, south, south, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [south, west, east, north, north, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, pickup, east, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [west, east, east, west, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, east, pickup, south, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [west, east, south, east, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, east, south, north, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, east, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.6944
  - actions: [west, east, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, north, south, west, east, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, pickup, east, south, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [west, south, west, north, north, east, south, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, west, east, east, west, south, north, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, west, east, west, east, south, dropoff]
    count: 1
    mean_return: -1.45024
- state: [3, 1, true]
  options:
  - actions: [north, east, east, pickup]
    count: 3
    mean_return: 0.2
  - actions: [north, north, east, south, east, pickup]
    count: 3
    mean_return: -1.528
  - actions: [dropoff, north, north, east, south, east, pickup]
    count: 1
    mean_return: -10.9168
  - actions: [east, east, north, pickup]
    count: 1
    mean_return: 0.2
  - actions: [east, north, east, pickup]
    count: 1
    mean_return: 0.2
  - actions: [north, pickup, west, north, east, south, east, east, pickup]
    count: 1
    mean_return: -7.690048
  - actions: [north, west, east, east, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [south, north, west, east, north, north, east, south, east, pickup]
    count: 1
    mean_return: -2.374029
  - actions: [west, east, north, north, east, south, east, pickup]
    count: 1
    mean_return: -2.15008
- state: [3, 2, false]
  options:
  - actions: [west, south, dropoff]
    count: 350
    mean_return: 5.6
  - actions: [west, dropoff, south, dropoff]
    count: 18
    mean_return: -3.04
  - actions: [south, west, dropoff]
    count: 17
    mean_return: 5.6
  - actions: [west, south, west, east, dropoff]
    count: 16
    mean_return: 0.416
  - actions: [west, south, south, dropoff]
    count: 15
    mean_return: 2.36
  - actions: [dropoff, west, south, dropoff]
    count: 14
    mean_return: -6.64
  - actions: [east, west, west, south, dropoff]
    count: 14
    mean_return: 0.416
  - actions: [west, east, west, south, dropoff]
    count: 13
    mean_return: 0.416
  - actions: [west, west, east, south, dropoff]
    count: 13
    mean_return: 0.416
  - actions: [pickup, west, south, dropoff]
    count: 10
    mean_return: -6.64
  - actions: [west, south, east, west, dropoff]
    count: 10
    mean_return: 0.416
  - actions: [west, south, north, south, dropoff]
    count: 10
    mean_return: 0.416
  - actions: [west, pickup, south, dropoff]
    count: 9
    mean_return: -3.04
  - actions: [west, south, pickup, dropoff]
    count: 8
    mean_return: -0.88
  - actions: [north, west, south, south, dropoff]
    count: 7
    mean_return: 0.416
  - actions: [west, north, south, south, dropoff]
    count: 6
    mean_return: 0.416
  - actions: [dropoff, south, west, dropoff]
    count: 2
    mean_return: -6.64
  - actions: [east, west, west, south, west, east, dropoff]
    count: 2
    mean_return: -1.45024
  - actions: [pickup, west, north, south, south, dropoff]
    count: 2
    mean_return: -9.7504
  - actions: [south, south, west, dropoff]
    count: 2
    mean_return: 2.36
  - actions: [west, dropoff, pickup, south, dropoff]
    count: 2
    mean_return: -8.224
  - actions: [west, east, west, dropoff, south, dropoff]
    count: 2
    mean_return: -2.6944
  - actions: [west, north, west, east, south, south, dropoff]
    count: 2
    mean_return: -1.45024
  - actions: [west, pickup, south, south, dropoff]
    count: 2
    mean_return: -4.984
  - actions: [west, west, dropoff, east, south, dropoff]
    count: 2
    mean_return: -3.9904
  - actions: [dropoff, east, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [dropoff, east, west, west, south, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [dropoff, north, west, east, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -11.821926
  - actions: [dropoff, pickup, dropoff, west, south, dropoff]
    count: 1
    mean_return: -18.3904
  - actions: [dropoff, west, pickup, south, dropoff]
    count: 1
    mean_return: -11.824
  - actions: [dropoff, west, south, pickup, dropoff]
    count: 1
    mean_return: -10.528
  - actions: [dropoff, west, south, south, dropoff]
    count: 1
    mean_return: -8.584
  - actions: [east, pickup, west, south, west, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [east, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [east, west, pickup, west, dropoff, south, west, east, dropoff]
    count: 1
    mean_return: -6.528486
  - actions: [east, west, pickup, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -6.276544
  - actions: [east, west, south, north, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [east, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [east, west, west, north, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, dropoff, north, west, south, south, south, dropoff]
    count: 1
    mean_return: -7.270144
  - actions: [north, dropoff, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -8.79424
  - actions: [north, south, west, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [north, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [north, west, east, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [north, west, north, south, south, north, south, south, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [north, west, south, south, east, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, west, south, south, pickup, east, west, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [north, west, south, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [pickup, dropoff, west, south, dropoff]
    count: 1
    mean_return: -13.984
  - actions: [pickup, east, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -12.39424
  - actions: [pickup, pickup, west, south, dropoff]
    count: 1
    mean_return: -13.984
  - actions: [pickup, west, dropoff, south, west, east, dropoff]
    count: 1
    mean_return: -13.69024
  - actions: [pickup, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -12.9904
  - actions: [pickup, west, south, east, west, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [pickup, west, west, east, south, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [pickup, west, west, east, south, east, west, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [south, east, west, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [south, north, west, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, dropoff, dropoff, south, dropoff]
    count: 1
    mean_return: -8.224
  - actions: [west, dropoff, pickup, south, pickup, dropoff]
    count: 1
    mean_return: -10.5568
  - actions: [west, dropoff, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -7.270144
  - actions: [west, dropoff, south, west, east, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [west, dropoff, west, east, pickup, south, dropoff]
    count: 1
    mean_return: -8.01664
  - actions: [west, east, dropoff, south, west, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [west, east, east, west, pickup, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.859556
  - actions: [west, east, north, west, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, east, west, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, east, west, south, west, east, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, east, west, west, west, east, west, east, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, north, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [west, north, dropoff, south, south, south, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [west, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, north, south, south, east, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, pickup, dropoff, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -10.762086
  - actions: [west, pickup, dropoff, south, dropoff]
    count: 1
    mean_return: -8.224
  - actions: [west, pickup, north, south, south, south, pickup, west, east, dropoff]
    count: 1
    mean_return: -8.093156
  - actions: [west, pickup, pickup, south, dropoff]
    count: 1
    mean_return: -8.224
  - actions: [west, pickup, south, east, west, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [west, pickup, west, east, south, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [west, south, east, south, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, south, east, west, east, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, south, east, west, east, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, south, east, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, south, north, north, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [west, south, north, south, east, west, pickup, east, west, dropoff]
    count: 1
    mean_return: -2.693156
  - actions: [west, south, pickup, north, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [west, south, pickup, pickup, dropoff]
    count: 1
    mean_return: -4.768
  - actions: [west, south, west, pickup, east, dropoff]
    count: 1
    mean_return: -2.6944
  - actions: [west, west, east, east, west, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, east, south, east, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, east, south, north, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, east, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.61664
  - actions: [west, west, east, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, west, pickup, east, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [west, west, south, west, north, north, east, south, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, west, west, east, east, west, south, north, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, west, west, east, west, east, south, dropoff]
    count: 1
    mean_return: -1.870144
- state: [3, 2, true]
  options:
  - actions: [north, east, pickup]
    count: 16
    mean_return: 2.0
  - actions: [east, north, pickup]
    count: 1
    mean_return: 2.0
  - actions: [north, dropoff, east, pickup]
    count: 1
    mean_return: -5.2
  - actions: [north, east, east, west, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, east, west, east, north, south, north, south, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [north, east, west, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, east, west, pickup, east, pickup]
    count: 1
    mean_return: -3.472
  - actions: [north, north, south, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, pickup, east, pickup]
    count: 1
    mean_return: -5.2
  - actions: [north, west, east, east, dropoff, pickup]
    count: 1
    mean_return: -2.6944
  - actions: [north, west, pickup, west, east, east, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [south, south, north, north, east, pickup]
    count: 1
    mean_return: -1.528
  - actions: [west, north, east, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [west, north, north, east, south, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, north, west, east, east, east, pickup]
    count: 1
    mean_return: -1.9168
- state: [3, 3, false]
  options:
  - actions: [west, west, south, dropoff]
    count: 304
    mean_return: 2.36
  - actions: [west, west, dropoff, south, dropoff]
    count: 16
    mean_return: -2.824
  - actions: [south, west, west, dropoff]
    count: 15
    mean_return: 2.36
  - actions: [west, south, west, dropoff]
    count: 15
    mean_return: 2.36
  - actions: [west, west, south, west, east, dropoff]
    count: 14
    mean_return: -0.7504
  - actions: [west, dropoff, west, south, dropoff]
    count: 13
    mean_return: -4.984
  - actions: [west, east, west, west, south, dropoff]
    count: 13
    mean_return: -0.7504
  - actions: [west, west, east, west, south, dropoff]
    count: 13
    mean_return: -0.7504
  - actions: [west, west, south, south, dropoff]
    count: 13
    mean_return: 0.416
  - actions: [west, west, west, east, south, dropoff]
    count: 12
    mean_return: -0.7504
  - actions: [dropoff, west, west, south, dropoff]
    count: 11
    mean_return: -8.584
  - actions: [pickup, west, west, south, dropoff]
    count: 10
    mean_return: -8.584
  - actions: [west, pickup, west, south, dropoff]
    count: 9
    mean_return: -4.984
  - actions: [west, west, south, east, west, dropoff]
    count: 9
    mean_return: -0.7504
  - actions: [west, west, south, north, south, dropoff]
    count: 9
    mean_return: -0.7504
  - actions: [east, west, west, west, south, dropoff]
    count: 8
    mean_return: -0.7504
  - actions: [west, west, pickup, south, dropoff]
    count: 8
    mean_return: -2.824
  - actions: [north, south, west, west, south, dropoff]
    count: 7
    mean_return: -0.7504
  - actions: [west, west, south, pickup, dropoff]
    count: 7
    mean_return: -1.528
  - actions: [west, north, west, south, south, dropoff]
    count: 6
    mean_return: -0.7504
  - actions: [west, west, north, south, south, dropoff]
    count: 4
    mean_return: -0.7504
  - actions: [south, south, west, west, dropoff]
    count: 3
    mean_return: 0.416
  - actions: [dropoff, south, south, west, west, dropoff]
    count: 2
    mean_return: -9.7504
  - actions: [dropoff, west, west, east, west, south, dropoff]
    count: 2
    mean_return: -10.45024
  - actions: [east, pickup, west, west, west, south, dropoff]
    count: 2
    mean_return: -6.85024
  - actions: [north, dropoff, south, west, west, south, dropoff]
    count: 2
    mean_return: -6.85024
  - actions: [pickup, south, west, west, dropoff]
    count: 2
    mean_return: -8.584
  - actions: [south, west, south, west, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [west, east, west, west, south, west, east, dropoff]
    count: 2
    mean_return: -1.870144
  - actions: [west, pickup, west, north, south, south, dropoff]
    count: 2
    mean_return: -6.85024
  - actions: [west, west, dropoff, pickup, south, dropoff]
    count: 2
    mean_return: -5.9344
  - actions: [west, west, east, west, dropoff, south, dropoff]
    count: 2
    mean_return: -2.61664
  - actions: [west, west, north, west, east, south, south, dropoff]
    count: 2
    mean_return: -1.870144
  - actions: [west, west, west, dropoff, east, south, dropoff]
    count: 2
    mean_return: -3.39424
  - actions: [dropoff, east, west, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -11.122086
  - actions: [dropoff, east, west, west, west, west, pickup, east, south, dropoff]
    count: 1
    mean_return: -11.693156
  - actions: [dropoff, pickup, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -16.270144
  - actions: [dropoff, pickup, west, west, south, dropoff]
    count: 1
    mean_return: -15.1504
  - actions: [dropoff, west, pickup, west, south, dropoff]
    count: 1
    mean_return: -12.9904
  - actions: [dropoff, west, west, north, dropoff, south, south, dropoff]
    count: 1
    mean_return: -12.036544
  - actions: [dropoff, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [dropoff, west, west, south, south, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [dropoff, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [east, dropoff, west, south, west, west, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [east, east, south, west, west, east, west, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, east, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [east, south, pickup, west, pickup, west, west, dropoff]
    count: 1
    mean_return: -6.276544
  - actions: [east, south, south, west, west, pickup, pickup, west, dropoff]
    count: 1
    mean_return: -3.24183
  - actions: [east, west, dropoff, pickup, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -7.457252
  - actions: [east, west, east, west, south, west, south, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, south, west, south, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [east, west, west, east, west, south, north, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [east, west, west, north, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -2.821926
  - actions: [east, west, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.61664
  - actions: [east, west, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [east, west, west, west, west, pickup, east, south, dropoff]
    count: 1
    mean_return: -2.821926
  - actions: [north, north, south, west, west, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [north, south, dropoff, west, pickup, west, south, dropoff]
    count: 1
    mean_return: -6.276544
  - actions: [north, south, dropoff, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -5.362086
  - actions: [north, south, east, south, pickup, west, pickup, west, west, dropoff]
    count: 1
    mean_return: -3.859556
  - actions: [north, south, north, south, west, dropoff, west, south, pickup, dropoff]
    count: 1
    mean_return: -3.124257
  - actions: [north, south, north, south, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.54199
  - actions: [north, south, south, west, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [north, south, west, dropoff, pickup, dropoff, west, south, dropoff]
    count: 1
    mean_return: -5.932326
  - actions: [north, south, west, dropoff, west, south, pickup, dropoff]
    count: 1
    mean_return: -4.234048
  - actions: [north, south, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [north, south, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.61664
  - actions: [north, south, west, west, south, east, west, east, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [north, west, east, south, west, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [pickup, dropoff, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -16.270144
  - actions: [pickup, east, west, west, north, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -11.693156
  - actions: [pickup, pickup, west, west, east, west, south, west, east, dropoff]
    count: 1
    mean_return: -16.673252
  - actions: [pickup, pickup, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -16.270144
  - actions: [pickup, south, north, west, west, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [pickup, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -12.9904
  - actions: [pickup, west, east, west, west, north, south, south, dropoff]
    count: 1
    mean_return: -11.122086
  - actions: [pickup, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [pickup, west, south, west, dropoff]
    count: 1
    mean_return: -8.584
  - actions: [pickup, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -11.6944
  - actions: [pickup, west, west, east, west, south, west, east, dropoff]
    count: 1
    mean_return: -11.122086
  - actions: [pickup, west, west, south, east, west, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [pickup, west, west, south, north, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [pickup, west, west, south, pickup, north, south, dropoff]
    count: 1
    mean_return: -12.036544
  - actions: [pickup, west, west, west, east, south, dropoff]
    count: 1
    mean_return: -10.45024
  - actions: [south, dropoff, west, west, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [south, dropoff, west, west, west, east, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [south, east, north, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, east, pickup, west, west, west, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [south, north, west, west, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, west, dropoff, west, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [south, west, west, east, pickup, west, dropoff]
    count: 1
    mean_return: -2.61664
  - actions: [south, west, west, east, west, pickup, dropoff]
    count: 1
    mean_return: -2.15008
  - actions: [south, west, west, pickup, dropoff]
    count: 1
    mean_return: -1.528
  - actions: [west, dropoff, east, west, west, east, west, south, dropoff]
    count: 1
    mean_return: -7.522086
  - actions: [west, dropoff, east, west, west, south, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [west, dropoff, north, west, east, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -8.093156
  - actions: [west, dropoff, pickup, dropoff, west, south, dropoff]
    count: 1
    mean_return: -12.03424
  - actions: [west, dropoff, south, west, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [west, dropoff, west, pickup, south, dropoff]
    count: 1
    mean_return: -8.0944
  - actions: [west, dropoff, west, south, pickup, dropoff]
    count: 1
    mean_return: -7.3168
  - actions: [west, dropoff, west, south, south, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [west, east, pickup, west, south, west, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [west, east, west, pickup, west, dropoff, south, west, east, dropoff]
    count: 1
    mean_return: -4.917092
  - actions: [west, east, west, south, north, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, east, west, west, north, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, north, dropoff, north, west, south, south, south, dropoff]
    count: 1
    mean_return: -5.362086
  - actions: [west, north, dropoff, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -6.276544
  - actions: [west, north, south, west, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, north, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [west, north, west, south, south, east, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, north, west, south, south, pickup, east, west, dropoff]
    count: 1
    mean_return: -2.821926
  - actions: [west, north, west, south, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, pickup, east, west, dropoff, west, south, dropoff]
    count: 1
    mean_return: -8.436544
  - actions: [west, pickup, pickup, west, south, dropoff]
    count: 1
    mean_return: -9.3904
  - actions: [west, pickup, west, dropoff, south, west, east, dropoff]
    count: 1
    mean_return: -9.214144
  - actions: [west, pickup, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -8.79424
  - actions: [west, pickup, west, south, east, west, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [west, pickup, west, west, east, south, dropoff]
    count: 1
    mean_return: -6.85024
  - actions: [west, pickup, west, west, east, south, east, west, dropoff]
    count: 1
    mean_return: -7.522086
  - actions: [west, south, east, west, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, south, north, west, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, south, south, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, west, dropoff, dropoff, south, dropoff]
    count: 1
    mean_return: -5.9344
  - actions: [west, west, dropoff, pickup, south, pickup, dropoff]
    count: 1
    mean_return: -7.33408
  - actions: [west, west, dropoff, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -5.362086
  - actions: [west, west, dropoff, west, east, pickup, south, dropoff]
    count: 1
    mean_return: -5.809984
  - actions: [west, west, east, dropoff, south, west, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [west, west, east, north, west, south, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, west, east, west, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, east, west, south, west, east, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, west, north, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [west, west, north, dropoff, south, south, south, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [west, west, north, south, south, east, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, west, pickup, dropoff, north, south, east, west, south, dropoff]
    count: 1
    mean_return: -7.457252
  - actions: [west, west, pickup, dropoff, south, dropoff]
    count: 1
    mean_return: -5.9344
  - actions: [west, west, pickup, pickup, south, dropoff]
    count: 1
    mean_return: -5.9344
  - actions: [west, west, pickup, south, east, west, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [west, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [west, west, pickup, west, east, south, dropoff]
    count: 1
    mean_return: -4.69024
  - actions: [west, west, south, east, south, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, south, east, west, east, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, west, south, east, west, east, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, west, south, east, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, west, south, north, north, pickup, south, south, dropoff]
    count: 1
    mean_return: -2.821926
  - actions: [west, west, south, pickup, north, south, dropoff]
    count: 1
    mean_return: -3.39424
  - actions: [west, west, south, pickup, pickup, dropoff]
    count: 1
    mean_return: -3.8608
  - actions: [west, west, south, west, pickup, east, dropoff]
    count: 1
    mean_return: -2.61664
  - actions: [west, west, west, east, east, west, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, west, west, east, south, north, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, west, west, east, south, pickup, south, dropoff]
    count: 1
    mean_return: -2.569984
  - actions: [west, west, west, east, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, west, pickup, east, south, dropoff]
    count: 1
    mean_return: -3.39424
- state: [3, 3, true]
  options:
  - actions: [north, pickup]
    count: 28
    mean_return: 5.0
  - actions: [west, north, east, pickup]
    count: 2
    mean_return: 0.2
  - actions: [dropoff, north, pickup]
    count: 1
    mean_return: -7.0
  - actions: [east, west, north, pickup]
    count: 1
    mean_return: 0.2
  - actions: [north, dropoff, pickup]
    count: 1
    mean_return: -3.4
  - actions: [north, east, west, pickup]
    count: 1
    mean_return: 0.2
  - actions: [north, south, north, pickup]
    count: 1
    mean_return: 0.2
  - actions: [north, west, east, pickup]
    count: 1
    mean_return: 0.2
  - actions: [pickup, north, pickup]
    count: 1
    mean_return: -7.0
  - actions: [south, north, dropoff, north, pickup]
    count: 1
    mean_return: -4.12
  - actions: [south, north, north, south, north, pickup]
    count: 1
    mean_return: -1.528
- state: [3, 4, false]
  options:
  - actions: [west, west, west, south, dropoff]
    count: 12
    mean_return: 0.416
  - actions: [south, west, west, west, dropoff]
    count: 4
    mean_return: 0.416
  - actions: [east, south, west, west, west, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [pickup, west, west, west, south, dropoff]
    count: 2
    mean_return: -9.7504
  - actions: [dropoff, west, south, west, west, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [east, south, west, west, east, west, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [east, west, north, west, east, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [north, north, east, west, south, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [north, west, south, dropoff, west, west, south, dropoff]
    count: 1
    mean_return: -3.814144
  - actions: [north, west, west, north, south, west, pickup, south, south, dropoff]
    count: 1
    mean_return: -2.693156
  - actions: [south, east, south, north, east, south, west, west, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [south, pickup, west, pickup, west, west, dropoff]
    count: 1
    mean_return: -8.79424
  - actions: [south, south, west, west, pickup, pickup, west, dropoff]
    count: 1
    mean_return: -3.736384
  - actions: [south, west, west, east, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, dropoff, pickup, west, east, west, west, south, dropoff]
    count: 1
    mean_return: -10.762086
  - actions: [west, east, west, south, west, south, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [west, north, south, north, south, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.525194
  - actions: [west, north, west, east, south, west, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, pickup, west, east, west, west, north, south, south, dropoff]
    count: 1
    mean_return: -7.673252
  - actions: [west, south, west, south, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, south, west, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, west, east, west, south, north, west, south, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [west, west, north, west, dropoff, south, south, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [west, west, west, dropoff, south, dropoff]
    count: 1
    mean_return: -2.6944
  - actions: [west, west, west, dropoff, south, east, west, north, south, dropoff]
    count: 1
    mean_return: -4.217252
  - actions: [west, west, west, south, west, east, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, west, west, west, pickup, east, south, dropoff]
    count: 1
    mean_return: -3.036544
- state: [3, 4, true]
  options:
  - actions: [dropoff, west, north, west, east, pickup]
    count: 1
    mean_return: -10.528
  - actions: [pickup, south, south, north, west, south, north, dropoff, north, pickup]
    count: 1
    mean_return: -11.625971
  - actions: [pickup, west, north, dropoff, pickup]
    count: 1
    mean_return: -11.824
  - actions: [south, south, north, west, south, north, dropoff, north, pickup]
    count: 1
    mean_return: -2.709952
  - actions: [west, north, dropoff, pickup]
    count: 1
    mean_return: -3.04
  - actions: [west, north, pickup]
    count: 1
    mean_return: 2.0
  - actions: [west, north, west, east, pickup]
    count: 1
    mean_return: -0.88
  - actions: [west, south, north, dropoff, north, pickup]
    count: 1
    mean_return: -3.472
- state: [4, 0, false]
  options:
  - actions: [east, dropoff]
    count: 22
    mean_return: 11.0
  - actions: [east, north, south, dropoff]
    count: 2
    mean_return: 2.36
  - actions: [dropoff, east, east, dropoff, east, dropoff, west, west, dropoff]
    count: 1
    mean_return: -13.765926
  - actions: [east, east, dropoff, east, dropoff, west, west, dropoff]
    count: 1
    mean_return: -6.276544
  - actions: [east, north, north, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [east, south, east, west, west, east, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, north, east, south, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [pickup, east, dropoff]
    count: 1
    mean_return: -3.4
  - actions: [pickup, east, south, east, west, west, east, dropoff]
    count: 1
    mean_return: -10.870144
  - actions: [south, dropoff, east, east, dropoff, east, dropoff, west, west, dropoff]
    count: 1
    mean_return: -9.259556
  - actions: [west, east, dropoff]
    count: 1
    mean_return: 5.6
  - actions: [west, north, north, east, south, south, dropoff]
    count: 1
    mean_return: -1.45024
- state: [4, 0, true]
  options:
  - actions: [east, east, east, north, north, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, east, east, east, north, pickup]
    count: 1
    mean_return: -1.528
  - actions: [north, west, north, dropoff, east, east, east, pickup]
    count: 1
    mean_return: -4.09408
  - actions: [south, east, east, east, north, north, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [south, north, west, north, dropoff, east, east, east, pickup]
    count: 1
    mean_return: -3.456448
  - actions: [south, west, south, east, east, east, north, north, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, south, east, east, east, north, north, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [west, south, north, west, north, dropoff, east, east, east, pickup]
    count: 1
    mean_return: -3.073869
- state: [4, 1, false]
  options:
  - actions: [south, dropoff]
    count: 26
    mean_return: 11.0
  - actions: [west, east, dropoff]
    count: 20
    mean_return: 5.6
  - actions: [east, west, dropoff]
    count: 18
    mean_return: 5.6
  - actions: [north, south, dropoff]
    count: 18
    mean_return: 5.6
  - actions: [pickup, dropoff]
    count: 13
    mean_return: 2.0
  - actions: [east, west, north, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [pickup, east, west, dropoff]
    count: 2
    mean_return: -6.64
  - actions: [west, east, north, south, dropoff]
    count: 2
    mean_return: 0.416
  - actions: [east, dropoff, east, dropoff, west, west, dropoff]
    count: 1
    mean_return: -8.79424
  - actions: [east, dropoff, west, dropoff]
    count: 1
    mean_return: -3.04
  - actions: [east, pickup, west, dropoff]
    count: 1
    mean_return: -3.04
  - actions: [east, south, west, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [east, west, east, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [east, west, east, west, south, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [east, west, pickup, dropoff]
    count: 1
    mean_return: -0.88
  - actions: [east, west, pickup, east, west, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [east, west, south, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [east, west, west, east, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [east, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, dropoff, north, north, pickup, south, south, pickup, south, dropoff]
    count: 1
    mean_return: -9.091594
  - actions: [north, north, pickup, south, south, dropoff]
    count: 1
    mean_return: -3.9904
  - actions: [north, north, south, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [north, south, east, west, pickup, east, west, dropoff]
    count: 1
    mean_return: -3.036544
  - actions: [north, south, north, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [pickup, north, south, dropoff]
    count: 1
    mean_return: -6.64
  - actions: [pickup, pickup, dropoff]
    count: 1
    mean_return: -8.8
  - actions: [pickup, south, dropoff]
    count: 1
    mean_return: -3.4
  - actions: [pickup, west, east, dropoff]
    count: 1
    mean_return: -6.64
  - actions: [south, east, west, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [south, east, west, west, east, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [south, pickup, west, east, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [south, south, dropoff]
    count: 1
    mean_return: 5.6
  - actions: [south, west, pickup, east, south, east, west, west, east, dropoff]
    count: 1
    mean_return: -5.513252
  - actions: [west, east, north, north, south, south, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [west, pickup, east, dropoff]
    count: 1
    mean_return: -3.04
  - actions: [west, pickup, east, south, east, west, west, east, dropoff]
    count: 1
    mean_return: -7.522086
- state: [4, 1, true]
  options:
  - actions: [east, east, east, north, dropoff, west, north, west, east, pickup]
    count: 1
    mean_return: -3.540429
  - actions: [east, east, north, north, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, west, east, north, north, east, south, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [west, south, west, south, east, east, east, north, north, pickup]
    count: 1
    mean_return: -2.374029
- state: [4, 2, false]
  options:
  - actions: [west, dropoff]
    count: 71
    mean_return: 11.0
  - actions: [south, west, dropoff]
    count: 5
    mean_return: 5.6
  - actions: [dropoff, west, dropoff]
    count: 2
    mean_return: -3.4
  - actions: [pickup, west, dropoff]
    count: 2
    mean_return: -3.4
  - actions: [west, north, south, dropoff]
    count: 2
    mean_return: 2.36
  - actions: [west, pickup, dropoff]
    count: 2
    mean_return: 0.2
  - actions: [west, west, east, dropoff]
    count: 2
    mean_return: 2.36
  - actions: [west, west, east, north, south, dropoff]
    count: 2
    mean_return: -0.7504
  - actions: [dropoff, east, dropoff, west, west, dropoff]
    count: 1
    mean_return: -12.9904
  - actions: [east, dropoff, west, west, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [east, west, west, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [east, west, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [north, west, south, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [pickup, pickup, west, dropoff]
    count: 1
    mean_return: -12.04
  - actions: [west, east, pickup, west, dropoff]
    count: 1
    mean_return: -2.824
  - actions: [west, east, west, dropoff]
    count: 1
    mean_return: 2.36
  - actions: [west, east, west, pickup, dropoff]
    count: 1
    mean_return: -1.528
  - actions: [west, east, west, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, pickup, east, west, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [west, south, dropoff]
    count: 1
    mean_return: 5.6
- state: [4, 2, true]
  options:
  - actions: [east, east, north, dropoff, west, north, west, east, pickup]
    count: 1
    mean_return: -4.234048
  - actions: [east, north, north, pickup]
    count: 1
    mean_return: 0.2
  - actions: [north, north, east, pickup]
    count: 1
    mean_return: 0.2
  - actions: [south, north, north, east, pickup]
    count: 1
    mean_return: -0.88
- state: [4, 3, false]
  options:
  - actions: [west, west, dropoff]
    count: 27
    mean_return: 5.6
  - actions: [south, west, west, dropoff]
    count: 3
    mean_return: 2.36
  - actions: [dropoff, west, west, dropoff]
    count: 2
    mean_return: -6.64
  - actions: [west, south, west, dropoff]
    count: 2
    mean_return: 2.36
  - actions: [dropoff, west, west, west, east, dropoff]
    count: 1
    mean_return: -9.7504
  - actions: [east, north, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [east, pickup, west, west, west, dropoff]
    count: 1
    mean_return: -6.1504
  - actions: [east, south, east, west, north, west, south, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [north, west, south, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [north, west, west, south, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [pickup, west, west, dropoff]
    count: 1
    mean_return: -6.64
  - actions: [south, east, south, east, west, north, west, south, west, dropoff]
    count: 1
    mean_return: -2.273252
  - actions: [west, dropoff, west, dropoff]
    count: 1
    mean_return: -3.04
  - actions: [west, east, west, west, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, pickup, pickup, west, dropoff]
    count: 1
    mean_return: -8.224
  - actions: [west, west, east, pickup, west, dropoff]
    count: 1
    mean_return: -2.6944
  - actions: [west, west, east, west, pickup, dropoff]
    count: 1
    mean_return: -1.9168
  - actions: [west, west, pickup, dropoff]
    count: 1
    mean_return: -0.88
  - actions: [west, west, west, east, dropoff]
    count: 1
    mean_return: 0.416
  - actions: [west, west, west, east, north, south, dropoff]
    count: 1
    mean_return: -1.45024
- state: [4, 3, true]
  options:
  - actions: [east, north, dropoff, west, north, west, east, pickup]
    count: 1
    mean_return: -5.39008
  - actions: [north, dropoff, north, pickup]
    count: 1
    mean_return: -5.2
  - actions: [north, north, pickup]
    count: 1
    mean_return: 2.0
  - actions: [north, north, south, north, pickup]
    count: 1
    mean_return: -0.88
  - actions: [north, west, north, east, pickup]
    count: 1
    mean_return: -0.88
- state: [4, 4, false]
  options:
  - actions: [west, west, west, dropoff]
    count: 5
    mean_return: 2.36
  - actions: [east, south, north, east, south, west, west, west, dropoff]
    count: 1
    mean_return: -2.122086
  - actions: [east, west, north, west, south, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, east, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.45024
  - actions: [north, south, west, west, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [pickup, west, pickup, west, west, dropoff]
    count: 1
    mean_return: -12.9904
  - actions: [pickup, west, west, west, dropoff]
    count: 1
    mean_return: -8.584
  - actions: [south, east, west, north, west, south, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, north, east, south, west, west, west, dropoff]
    count: 1
    mean_return: -1.870144
  - actions: [south, west, west, pickup, pickup, west, dropoff]
    count: 1
    mean_return: -4.56064
  - actions: [west, north, west, south, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, pickup, west, west, dropoff]
    count: 1
    mean_return: -4.984
  - actions: [west, west, east, west, west, dropoff]
    count: 1
    mean_return: -0.7504
  - actions: [west, west, pickup, pickup, west, dropoff]
    count: 1
    mean_return: -5.9344
- state: [4, 4, true]
  options:
  - actions: [dropoff, east, east, south, west, north, west, north, east, pickup]
    count: 1
    mean_return: -11.374029
  - actions: [east, east, south, west, north, west, north, east, pickup]
    count: 1
    mean_return: -2.290048
  - actions: [east, south, west, north, west, north, east, pickup]
    count: 1
    mean_return: -2.15008
  - actions: [north, dropoff, west, north, west, east, pickup]
    count: 1
    mean_return: -7.3168
  - actions: [north, west, south, north, dropoff, north, pickup]
    count: 1
    mean_return: -3.0832
  - actions: [south, north, west, south, north, dropoff, north, pickup]
    count: 1
    mean_return: -2.84992
  - actions: [south, west, north, west, north, east, pickup]
    count: 1
    mean_return: -1.9168
  - actions: [west, north, west, north, east, pickup]
    count: 1
    mean_return: -1.528
