# orchard-replay: log playback, plant identification and gain tuning (tools/replay).
# Every key is optional; the values below are the defaults. The chassis' track width and
# limits and the antennas are the robot's (--robot robot.yaml), the datum the site's (--site).
replay:
  identify:
    resample_dt_s: 0.002        # model simulation step of the output-error fits [s]
    max_delay_s: 0.5            # pure delay searched in [0, max] [s]
    max_lag_s: 2.0              # first-order time constant searched in [0, max] [s]
    min_speed_mps: 0.2          # slip fit uses samples at least this fast [m/s]
    max_align_offset_s: 0.1     # track vs ground motion time alignment search [s]
    max_evaluations: 300        # Nelder-Mead budget per fit
    shared_delay: true          # one pure delay for speed and yaw rate (fitted jointly)
  resim:
    rate_hz: 0                  # control rate; 0 = the recorded run's (CONTROLLER_STATUS)
    chassis_feedback_hz: 50     # chassis motion reports [Hz]
    timeout_factor: 2.0         # give up after factor * length / speed + 20 s
    noise_seeds: 2              # GNSS/roughness noise realisations averaged per candidate
    seed: 1
  objective:                    # J = sum of weight * lateral deviation of the true robot [m]
    row_mean: 1.0
    row_max: 1.0
    turn_mean: 1.0
    turn_max: 1.0
    time_per_s: 0.0             # weight of the run time [1/s]
    unfinished_m: 10.0          # penalty x (1 - progress) when the end is not reached [m]
  plant:                        # what the log cannot show about the chassis (+ robot.yaml)
    max_yaw_rate_radps: 2.0
  controller:                   # the recorded controller's (controller.yaml; limits: robot.yaml)
    lookahead_min_m: 0.5
    lookahead_max_m: 4.0
    goal_tolerance_m: 0.15
    max_lateral_error_m: 1.5
  baseline:                     # the recorded run's gains, where TRACKING cannot show them
    from_log: true              # infer Ld0, Kv, Ki from TRACKING
    lookahead_base_m: 1.0
    lookahead_gain_s: 1.0
    integral_gain: 0.5
    lateral_accel_max_mps2: 0.5
    lookahead_curvature_ratio: 0.5  # Ld <= ratio / |kappa| (0 = the paper's law)
  sweep:                        # grid (5 x 4 x 4 x 1 x 1 = 80), then a bounded search from the best
    lookahead_base_m: [0.6, 0.8, 1.0, 1.3, 1.6]
    lookahead_gain_s: [0.3, 0.6, 1.0, 1.5]
    integral_gain: [0.0, 0.25, 0.5, 1.0]
    lateral_accel_max_mps2: [0.5]
    lookahead_curvature_ratio: [0.5]
    # the new modes, swept only when listed (absent: the controller config's value), e.g.
    # control_law: [lqr, pure_pursuit]
    # lqr_weight_lateral: [1000, 2500, 6000]
    # lqr_weight_heading: [30, 100, 300]
    # lqr_weight_omega: [10, 25, 60]
    # lqr_weight_integral: [0, 400, 1500]
    # estimator_yaw_noise_rad2pm: [2.0e-5, 6.0e-5, 2.0e-4]
    # estimator_lateral_noise_m2pm: [5.0e-6, 1.5e-5, 5.0e-5]
    refine: true
    refine_evaluations: 20
    refine_method: sbplx        # sbplx, bobyqa (NLopt) or nelder-mead (simplex in box units)
