# camstick node summary (rewritten with the outputs)
filter: imu-eskf
tracker_error_model: 'white'
calibration: '/work/wt-ros2node/results/.ros2_live.tmp.15735/handeye.yaml'
fusing: true
time_origin_ns: 1798205372000000000
# the CPUs the node may run on
cpus: [1]
samples: {controller_1: 15001, controller_2: 15001, accepted: 29998, not_used: 0, rejected: 4, reinitializations: 0, divergences: 0}
rejected: {bad_covariance: 0, discontinuous: 0, flagged_invalid: 0, invalid_rotation: 0, non_finite: 0, out_of_order: 0, outlier: 3, repeated_timestamp: 0, unconfirmed: 1, unknown_device: 0}
estimates: {valid: 15001, invalid: 0, published: 30001}
images: {received: 462, refused_not_increasing: 0, answered: 462, valid: 462}
imu: {received: 120002, not_used: 0}
# samples the connection merge released after merge_max_wait_s, and after one fuse reads after them
merge_timed_out: 0
merge_misordered: 0
# input messages refused before the fusion, by reason
messages_refused: {}
latency_max_ms: 34.122
# stamp -> publish over the whole run (10 us bins)
latency_ms: {count: 30001, p50: 0.660, p99: 5.680, max: 34.122}
# of it, the node's part: the message's callback -> publish (10 us bins)
in_node_ms: {count: 30001, p50: 0.100, p99: 3.500, max: 15.387}
