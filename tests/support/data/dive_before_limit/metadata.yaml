rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 2040000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 927
  topics_with_message_count:
  - topic_metadata:
      name: /agility/state
      type: agility_msgs/msg/AircraftState
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_2a27f1ac81aa8db5219441dadfcf720232b8214f6b3d9b43f791c11876dad7bd
    message_count: 206
  - topic_metadata:
      name: /agility/command
      type: agility_msgs/msg/PilotCommand
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_ec294dc5c3851ec0e97d1e981252bc14b34582df7ed6b0a457935670d75f5b78
    message_count: 205
  - topic_metadata:
      name: /agility/event
      type: agility_msgs/msg/ManeuverEvent
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_867db4292a0af9567b479bec6bc2102123ed8e8fdd30bfb77889420cb0658f16
    message_count: 3
  - topic_metadata:
      name: /agility/metric
      type: agility_msgs/msg/AgilityMetric
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_8e6761c382a02bf91285d27ca83a4635bd701292459d75ae1278f6c8e72facaf
    message_count: 70
  - topic_metadata:
      name: /agility/metrics
      type: agility_msgs/msg/AgilityMetricArray
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_1541641ac9682fe49efc23b14615604940e7678370920e38e6bad98066fa0efd
    message_count: 6
  - topic_metadata:
      name: /agility/run_info
      type: std_msgs/msg/String
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18
    message_count: 1
  - topic_metadata:
      name: /clock
      type: rosgraph_msgs/msg/Clock
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564
    message_count: 206
  - topic_metadata:
      name: /agility/pose
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8
    message_count: 206
  - topic_metadata:
      name: /agility/path
      type: nav_msgs/msg/Path
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b
    message_count: 4
  - topic_metadata:
      name: /rosout
      type: rcl_interfaces/msg/Log
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: system_default
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_e28ce254ca8abc06abf92773b74602cdbf116ed34fbaf294fb9f81da9f318eac
    message_count: 20
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - old_dive2.mcap
  files:
  - path: old_dive2.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 2040000000
    message_count: 927
  custom_data:
    agility.run_info: '{"aircraft": {"name": "F-99A", "source": "/work/wt/house/ros2_ws/src/agility_sim/agility_sim/aircraft/f99a.yaml", "text": "# F-99A, reconstructed from Fox (1991). Generated by tools/make_f99a.py; see docs/f99a.md.\n# Units are explicit on every quantity and converted to SI on load.\nname: F-99A\ndescription: Fox (1991) AFIT/GAE/ENY/91S-3 hypothetical fighter, reconstructed; see docs/f99a.md for what\n  pins each value.\nconfiguration:\n  wing_area: {value: 300.0, units: ft2}\n  weight: {value: 20000.0, units: lbf}\n  engines: 1\n  load_factor_max: 10.0\n  load_factor_min: -3.0\n  mach_max: 2.5\n  alpha_max: {value: 30.0, units: deg}\naerodynamics:\n  induced_drag_basis: normal_force\n  mach: [0.0, 0.2728, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.6, 2.0, 2.5]\n  lift_curve_slope:\n    units: per_rad\n    values: [3.0558, 3.0558, 3.0558, 3.0558, 3.0558, 3.0558, 3.0558, 3.0558, 2.7502, 2.2918, 1.9863,\n      1.7571]\n  cl_max:\n    units: ''-''\n    values: [1.6, 1.6, 1.6, 1.6, 1.6, 1.45, 1.3, 1.2, 1.1, 1.0, 0.95, 0.9]\n  cd0:\n    units: ''-''\n    values: [0.02, 0.02, 0.02, 0.02, 0.02, 0.022, 0.038, 0.045, 0.045, 0.042, 0.04, 0.038]\n  induced_drag_factor:\n    units: ''-''\n    values: [0.130721, 0.130721, 0.180715, 0.204846, 0.228977, 0.251875, 0.29767, 0.343466, 0.366363,\n      0.435057, 0.50375, 0.572443]\n  speedbrake_cd:\n    units: ''-''\n    values: [0.106565, 0.106565, 0.051694, 0.041018, 0.030342, 0.030342, 0.0278135, 0.025285, 0.0227565,\n      0.020228, 0.0176995, 0.015171]\npropulsion:\n  altitude:\n    units: ft\n    values: [0.0, 5000.0, 10000.0, 15000.0, 20000.0, 30000.0, 36089.0, 45000.0, 60000.0]\n  mach: [0.0, 0.2728, 0.4, 0.6, 0.8, 1.0, 1.2, 1.6, 2.0, 2.5]\n  thrust_max:\n    units: lbf\n    values:\n    - [33200.0, 33949.2, 34784.9, 35812.5, 36840.2, 42496.0, 46480.0, 53120.0, 58100.0, 59760.0]\n    - [29693.1, 30363.2, 31110.6, 32029.7, 32948.8, 38007.2, 41570.4, 47509.0, 51963.0, 53447.6]\n    - [26450.9, 27047.8, 27713.6, 28532.4, 29351.1, 33857.2, 37031.3, 42321.5, 46289.1, 47611.7]\n    - [23461.9, 23991.4, 24581.9, 25308.2, 26034.4, 30031.3, 32846.7, 37539.1, 41058.4, 42231.5]\n    - [20714.8, 21182.2, 21703.6, 22344.8, 22986.0, 26514.9, 29000.7, 33143.6, 36250.8, 37286.6]\n    - [15901.0, 16259.8, 16660.1, 17152.3, 17644.5, 20353.3, 22261.4, 25441.6, 27826.7, 28621.8]\n    - [13383.9, 13685.9, 14022.8, 14437.1, 14851.3, 17131.3, 18737.4, 21414.2, 23421.8, 24091.0]\n    - [9723.09, 9942.5, 10187.2, 10488.2, 10789.2, 12445.6, 13612.3, 15556.9, 17015.4, 17501.6]\n    - [5677.44, 5805.56, 5948.47, 6124.21, 6299.95, 7267.13, 7948.42, 9083.91, 9935.53, 10219.4]\n  thrust_mil:\n    units: lbf\n    values:\n    - [20584.0, 21048.5, 21566.6, 22203.8, 22840.9, 26347.5, 28817.6, 32934.4, 36022.0, 37051.2]\n    - [18409.7, 18825.2, 19288.6, 19858.4, 20428.3, 23564.5, 25773.6, 29455.6, 32217.0, 33137.5]\n    - [16399.6, 16769.6, 17182.4, 17690.1, 18197.7, 20991.5, 22959.4, 26239.3, 28699.2, 29519.2]\n    - [14546.4, 14874.6, 15240.8, 15691.1, 16141.3, 18619.4, 20365.0, 23274.2, 25456.2, 26183.5]\n    - [12843.1, 13133.0, 13456.2, 13853.8, 14251.3, 16439.2, 17980.4, 20549.0, 22475.5, 23117.7]\n    - [9858.62, 10081.1, 10329.2, 10634.4, 10939.6, 12619.0, 13802.1, 15773.8, 17252.6, 17745.5]\n    - [8297.99, 8485.25, 8694.12, 8950.97, 9207.83, 10621.4, 11617.2, 13276.8, 14521.5, 14936.4]\n    - [6028.31, 6164.35, 6316.09, 6502.69, 6689.29, 7716.24, 8439.64, 9645.3, 10549.6, 10851.0]\n    - [3520.02, 3599.45, 3688.05, 3797.01, 3905.97, 4505.62, 4928.02, 5632.03, 6160.03, 6336.03]\n  thrust_idle:\n    units: lbf\n    values:\n    - [3830.36, 3830.36, 3599.74, 6305.78, 9011.81, 10395.3, 11369.9, 12994.2, 14212.4, 14618.4]\n    - [3425.77, 3425.77, 3219.5, 5639.7, 8059.9, 9297.28, 10168.9, 11621.6, 12711.1, 13074.3]\n    - [3051.71, 3051.71, 2867.96, 5023.9, 7179.84, 8282.11, 9058.55, 10352.6, 11323.2, 11646.7]\n    - [2706.86, 2706.86, 2543.88, 4456.19, 6368.51, 7346.21, 8034.92, 9182.77, 10043.7, 10330.6]\n    - [2389.91, 2389.91, 2246.02, 3934.42, 5622.82, 6486.04, 7094.11, 8107.55, 8867.64, 9121.0]\n    - [1834.54, 1834.54, 1724.08, 3020.12, 4316.17, 4978.8, 5445.56, 6223.49, 6806.95, 7001.43]\n    - [1544.13, 1544.13, 1451.16, 2542.04, 3632.92, 4190.65, 4583.52, 5238.31, 5729.4, 5893.1]\n    - [1121.78, 1121.78, 1054.23, 1846.74, 2639.24, 3044.42, 3329.83, 3805.52, 4162.29, 4281.21]\n    - [655.02, 655.02, 615.582, 1078.33, 1541.09, 1777.68, 1944.33, 2222.1, 2430.42, 2499.86]\n  tsfc_max: {value: 2.0, units: per_h}\n  tsfc_mil: {value: 0.85, units: per_h}\ncontrols:\n  roll_rate_max:\n    units: deg_s\n    load_factor: [-3.0, 10.0]\n    mach: [0.0, 2.5]\n    values:\n    - [80.0, 80.0]\n    - [80.0, 80.0]\n  roll_capture_time_90:\n    units: s\n    load_factor: [1.0, 1.82, 3.92, 8.68, 10.0]\n    values: [3.55, 3.84, 4.59, 6.35, 6.8]\n  g_onset_max: {value: 10.0, units: g_s}\n  spool_time: {value: 4.0, units: s}\n  speedbrake_time: {value: 1.0, units: s}\n  ps_transition_time: {value: 2.0, units: s}\n"}, "dt_s": 0.01, "maneuvers": [{"altitude_ft": 200.0, "mach": 0.6, "name": "pitch_capture", "overrides": {"hold_s": 10.0, "pitch_change_deg": -60.0, "trim_s": 0.1}, "params": {"g_onset_scale": 1.0, "gain_per_s": 3.0, "hold_s": 10.0, "max_time_s": 120.0, "pitch_change_deg": -60.0, "roll_rate_scale": 1.0, "spool_time_scale": 1.0, "throttle": 1.0, "thrust_scale": 1.0, "trim_s": 0.1, "weight_lb": 0.0, "wing_area_scale": 1.0}}], "mode": "lockstep", "software_version": "agility 0.1.0 (git d42a45c)"}'
    agility.recorder: '{"counts": {"/agility/command": 205, "/agility/event": 3, "/agility/metric": 70, "/agility/metrics": 6, "/agility/path": 4, "/agility/pose": 206, "/agility/run_info": 1, "/agility/state": 206, "/clock": 206, "/rosout": 20}, "software_version": "agility_metrics 0.1.0", "started_utc": "2026-12-18T23:52:06.055694+00:00"}'
  ros_distro: jazzy
