env_id: HMVariator-v0
package_version: 0.2.0
results_hash: 706bc50e03f5104f
algorithm: PPO (stable-baselines3)
seed: 2
command: python agents/train_ppo.py --config configs/ppo/experiments/mid_lug.yaml
  --run /work/runs/mid_lug_seed2 --seed 2
commit: 16d1991ea34bb8f91affe8cc0a581c45f47d0915
status: complete
timesteps_done: 20004864
config:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 20000000
  learning_rate: lin_3.0e-4
  n_steps: 256
  batch_size: 4096
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -2.0
  normalize:
    norm_obs: true
    norm_reward: true
  env_kwargs:
    dt: 0.1
    episode_params:
      excuse_full_throttle: true
  train_cycles:
  - wltc_3b
  - udds
  micro_trips: true
  time_scales:
  - 1.0
  - 2.0
  synthetic:
    count: 100
    duration_s: 600
    max_grade: 0.03
  eval_cycle: nedc
  eval_freq: 1000000
  checkpoint_freq: 1000000
  residual:
    throttle_scale: 0.5
    valve_scale: 0.5
    lug_guard_rpm: 1000
    stall_guard_rpm: 700
    catch_up_kmh: 2.0
    departure_cost_g_per_s: 0.05
    hold_at_rest: true
  payload_kg:
  - 0.0
  - 300.0
  selection:
    from_step: 10000000.0
  oil_cost:
  - 105.0
  - 0.1
  torch_threads: 1
environment:
  dt: 0.1
  substeps: 4
  cycles:
  - wltc_3b#0
  - wltc_3b#1
  - wltc_3b#2
  - wltc_3b#3
  - wltc_3b#4
  - wltc_3b#5
  - wltc_3b#6
  - udds#0
  - udds#1
  - udds#2
  - udds#3
  - udds#4
  - udds#5
  - udds#6
  - udds#7
  - udds#8
  - udds#9
  - udds#10
  - udds#11
  - udds#12
  - udds#13
  - udds#14
  - udds#15
  - wltc_3b#0/2
  - wltc_3b#1/2
  - wltc_3b#2/2
  - wltc_3b#3/2
  - wltc_3b#4/2
  - wltc_3b#5/2
  - wltc_3b#6/2
  - udds#0/2
  - udds#1/2
  - udds#2/2
  - udds#3/2
  - udds#4/2
  - udds#5/2
  - udds#6/2
  - udds#7/2
  - udds#8/2
  - udds#9/2
  - udds#10/2
  - udds#11/2
  - udds#12/2
  - udds#13/2
  - udds#14/2
  - udds#15/2
  - markov_train_1020000
  - markov_train_1020001
  - markov_train_1020002
  - markov_train_1020003
  - markov_train_1020004
  - markov_train_1020005
  - markov_train_1020006
  - markov_train_1020007
  - markov_train_1020008
  - markov_train_1020009
  - markov_train_1020010
  - markov_train_1020011
  - markov_train_1020012
  - markov_train_1020013
  - markov_train_1020014
  - markov_train_1020015
  - markov_train_1020016
  - markov_train_1020017
  - markov_train_1020018
  - markov_train_1020019
  - markov_train_1020020
  - markov_train_1020021
  - markov_train_1020022
  - markov_train_1020023
  - markov_train_1020024
  - markov_train_1020025
  - markov_train_1020026
  - markov_train_1020027
  - markov_train_1020028
  - markov_train_1020029
  - markov_train_1020030
  - markov_train_1020031
  - markov_train_1020032
  - markov_train_1020033
  - markov_train_1020034
  - markov_train_1020035
  - markov_train_1020036
  - markov_train_1020037
  - markov_train_1020038
  - markov_train_1020039
  - markov_train_1020040
  - markov_train_1020041
  - markov_train_1020042
  - markov_train_1020043
  - markov_train_1020044
  - markov_train_1020045
  - markov_train_1020046
  - markov_train_1020047
  - markov_train_1020048
  - markov_train_1020049
  - markov_train_1020050
  - markov_train_1020051
  - markov_train_1020052
  - markov_train_1020053
  - markov_train_1020054
  - markov_train_1020055
  - markov_train_1020056
  - markov_train_1020057
  - markov_train_1020058
  - markov_train_1020059
  - markov_train_1020060
  - markov_train_1020061
  - markov_train_1020062
  - markov_train_1020063
  - markov_train_1020064
  - markov_train_1020065
  - markov_train_1020066
  - markov_train_1020067
  - markov_train_1020068
  - markov_train_1020069
  - markov_train_1020070
  - markov_train_1020071
  - markov_train_1020072
  - markov_train_1020073
  - markov_train_1020074
  - markov_train_1020075
  - markov_train_1020076
  - markov_train_1020077
  - markov_train_1020078
  - markov_train_1020079
  - markov_train_1020080
  - markov_train_1020081
  - markov_train_1020082
  - markov_train_1020083
  - markov_train_1020084
  - markov_train_1020085
  - markov_train_1020086
  - markov_train_1020087
  - markov_train_1020088
  - markov_train_1020089
  - markov_train_1020090
  - markov_train_1020091
  - markov_train_1020092
  - markov_train_1020093
  - markov_train_1020094
  - markov_train_1020095
  - markov_train_1020096
  - markov_train_1020097
  - markov_train_1020098
  - markov_train_1020099
  params:
    drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1500.0
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  episode_params:
    fuel_weight_per_g: 1.0
    band_weight_per_kmh_s: 5.0
    outside_weight_per_s: 1.0
    stall_penalty: 200.0
    oil_weight_per_k_s: 10.0
    overspeed_weight_per_s: 10.0
    band_speed_kmh: 2.0
    band_time_s: 1.0
    full_throttle: 0.98
    excuse_full_throttle: true
    brake_time_constant_s: 0.5
    hold_brake_n: 3000.0
    terminate_on_stall: true
    terminate_on_overheat: true
  designs:
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1500.0
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1500.0
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1537.5
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1575.0
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1612.5
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1650.0
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1687.5
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1725.0
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1762.5
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
  - drivetrain: variator
    engine:
      inertia_kg_m2: 0.16
      idle_speed_rad_s: 83.7758040957278
      stall_speed_rad_s: 36.65191429188092
      rated_speed_rad_s: 628.3185307179587
      max_speed_rad_s: 680.6784082777884
      torque_lag_s: 0.08
      governor_gain_per_rad_s: 0.04
      cutoff_throttle: 0.02
      cutoff_margin_rad_s: 26.17993877991494
      friction_smoothing_rad_s: 2.0
      accessory_power_w: 0.0
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.1
      motor_torque_loss: 0.1
      pump_viscous_nm_s: 0.0033
      motor_viscous_nm_s: 0.0033
      carrier_drag_nm_s: 0.01
      carrier_drag_nm: 0.5
      loss_smoothing_rad_s: 1.0
    hydraulics:
      bulk_modulus_pa: 1400000000.0
      node1_volume_m3: 0.00015
      node2_volume_m3: 0.00015
      channel_laminar_pa_s_m3: 15000000.0
      channel_turbulent_pa_s2_m6: 4500000000.0
      relief_pressure_pa: 21000000.0
      relief_gain_m3_s_pa: 3.0e-09
      valve17_discharge_coeff: 0.7
      valve17_area_m2: 0.0002
      valve17_lag_s: 0.03
      valve17_laminar_pa: 20000.0
      valve17_in_series: false
      pump_leak_m3_s_pa: 6.6e-12
      motor_leak_m3_s_pa: 6.6e-12
      makeup_pressure_pa: -50000.0
      oil_density_kg_m3: 870.0
    thermal:
      heat_capacity_j_k: 20000.0
      exchanger_ua_w_k: 105.0
      case_ua_w_k: 10.0
      ambient_temp_k: 298.15
      initial_temp_k: 333.15
      max_temp_k: 393.15
      viscosity_ref_temp_k: 333.15
      viscosity_temp_coeff_per_k: 0.03
    vehicle:
      mass_kg: 1800.0
      wheel_radius_m: 0.31
      final_drive_ratio: 2.4
      final_drive_efficiency: 0.97
      wheel_inertia_kg_m2: 3.0
      coast_a_n: 130.0
      coast_b_n_s_m: 1.0
      coast_c_n_s2_m2: 0.42
      rolling_smoothing_m_s: 0.1
      brake_smoothing_m_s: 0.05
      max_brake_force_n: 15000.0
      torque_smoothing_rad_s: 1.0
    solver:
      substep_s: 0.025
      max_active_set_passes: 6
    converter:
      speed_ratio:
      - 0.0
      - 0.01
      - 0.02
      - 0.03
      - 0.04
      - 0.05
      - 0.06
      - 0.07
      - 0.08
      - 0.09
      - 0.1
      - 0.15
      - 0.2
      - 0.25
      - 0.3
      - 0.35
      - 0.4
      - 0.45
      - 0.5
      - 0.55
      - 0.6
      - 0.65
      - 0.7
      - 0.75
      - 0.8
      - 0.85
      - 0.9
      - 0.95
      - 1.0
      torque_ratio:
      - 2.0
      - 1.99
      - 1.98
      - 1.96
      - 1.95
      - 1.94
      - 1.93
      - 1.92
      - 1.91
      - 1.89
      - 1.88
      - 1.83
      - 1.77
      - 1.72
      - 1.66
      - 1.6
      - 1.55
      - 1.49
      - 1.43
      - 1.38
      - 1.32
      - 1.26
      - 1.21
      - 1.15
      - 1.1
      - 1.04
      - 1.0
      - 1.0
      - 1.0
      k_factor_rpm_sqrt_nm:
      - 144.4
      - 144.3
      - 144.6
      - 144.8
      - 145.0
      - 145.3
      - 145.6
      - 145.9
      - 146.1
      - 146.4
      - 146.6
      - 148.0
      - 149.4
      - 150.9
      - 152.5
      - 154.9
      - 157.4
      - 160.4
      - 163.7
      - 167.8
      - 172.2
      - 177.5
      - 183.3
      - 189.9
      - 197.3
      - 210.7
      - 227.2
      - 304.4
      - 304.5
      impeller_inertia_kg_m2: 0.109
      turbine_inertia_kg_m2: 0.056
      lockup_capacity_nm: 450.0
      lockup_smoothing_rad_s: 0.5
      lockup_time_s: 0.5
      lockup_on_rpm: 1300.0
      lockup_off_rpm: 1100.0
      lockup_max_throttle: 0.9
    automatic:
      gear_ratios:
      - 5.9895
      - 3.4485
      - 2.5773
      - 1.815
      - 1.2941
      - 1.1035
      gear_efficiency:
      - 0.97
      - 0.97
      - 0.97
      - 0.99
      - 0.97
      - 0.97
      spin_loss_nm: 1.0
      spin_loss_nm_s: 0.002
      pump_loss_nm: 1.5
      pump_loss_nm_s: 0.0025
      upshift_min_rpm: 1250.0
      upshift_max_load: 0.7
      upshift_max_rpm: 5800.0
      downshift_min_rpm: 900.0
      downshift_load: 0.95
      hysteresis_rpm: 200.0
      min_gear_time_s: 1.0
      pedal_filter_s: 1.0
      lockup_min_gear: 2
    cvt:
      ratio_min: 0.8556
      ratio_max: 5.9895
      ratio_rate_per_s: 1.5
      efficiency_ratio:
      - 0.8556
      - 2.0
      - 4.0
      - 5.9895
      efficiency:
      - 0.95
      - 0.94
      - 0.92
      - 0.9
      pump_loss_nm: 2.5
      pump_loss_nm_s: 0.004
      coast_rpm: 1200.0
wall_time_s: 2386.8192603588104
env_time_s: 237.6795877002951
env_share_of_wall_time: 0.09958005268675632
selection:
  rule: least worst-cycle fuel change against passive on the validation cycles, among
    checkpoints valid on all of them
  cycles:
  - markov_500
  - markov_501
  - markov_502
  - markov_503
  - markov_504
  - markov_505/2
  - markov_506/2
  from_step: 10000000
  passive_l_per_100km:
    markov_500: 12.080081095635187
    markov_501: 11.457242604820498
    markov_502: 11.329669468091968
    markov_503: 11.111010415740152
    markov_504: 10.68621575874767
    markov_505/2: 16.822959975021053
    markov_506/2: 19.001335631588358
  chosen: 10000000
  candidates:
  - step: 10000000
    valid: true
    worst_change: -0.027259691190638313
    mean_change: -0.10470891602214942
    cycles:
      markov_500:
        fuel_l_per_100km: 10.901295366436868
        valid: true
        reason: ''
        change: -0.09758094501735104
      markov_501:
        fuel_l_per_100km: 10.649005946968758
        valid: true
        reason: ''
        change: -0.07054373253052038
      markov_502:
        fuel_l_per_100km: 10.45966334555011
        valid: true
        reason: ''
        change: -0.07679007097180357
      markov_503:
        fuel_l_per_100km: 10.80812770299111
        valid: true
        reason: ''
        change: -0.027259691190638313
      markov_504:
        fuel_l_per_100km: 10.375103474048627
        valid: true
        reason: ''
        change: -0.029113419728996948
      markov_505/2:
        fuel_l_per_100km: 14.226119820367467
        valid: true
        reason: ''
        change: -0.15436285638849567
      markov_506/2:
        fuel_l_per_100km: 13.73204301510936
        valid: true
        reason: ''
        change: -0.27731169632724006
  - step: 11000000
    valid: true
    worst_change: -0.02696837959699383
    mean_change: -0.10526721543026575
    cycles:
      markov_500:
        fuel_l_per_100km: 10.886708742773818
        valid: true
        reason: ''
        change: -0.09878843887004718
      markov_501:
        fuel_l_per_100km: 10.629869981721482
        valid: true
        reason: ''
        change: -0.07221393939506082
      markov_502:
        fuel_l_per_100km: 10.435621222130084
        valid: true
        reason: ''
        change: -0.07891212082398469
      markov_503:
        fuel_l_per_100km: 10.811364469142319
        valid: true
        reason: ''
        change: -0.02696837959699383
      markov_504:
        fuel_l_per_100km: 10.372335519177849
        valid: true
        reason: ''
        change: -0.02937244078315382
      markov_505/2:
        fuel_l_per_100km: 14.217346159620325
        valid: true
        reason: ''
        change: -0.15488438534417115
      markov_506/2:
        fuel_l_per_100km: 13.762082096047196
        valid: true
        reason: ''
        change: -0.2757308031984488
  - step: 12000000
    valid: true
    worst_change: -0.02702994969889283
    mean_change: -0.10470436829003386
    cycles:
      markov_500:
        fuel_l_per_100km: 10.900924380939665
        valid: true
        reason: ''
        change: -0.09761165553115181
      markov_501:
        fuel_l_per_100km: 10.629392982297302
        valid: true
        reason: ''
        change: -0.07225557239879765
      markov_502:
        fuel_l_per_100km: 10.438527489916098
        valid: true
        reason: ''
        change: -0.07865560250328707
      markov_503:
        fuel_l_per_100km: 10.810680363098822
        valid: true
        reason: ''
        change: -0.02702994969889283
      markov_504:
        fuel_l_per_100km: 10.376031581016083
        valid: true
        reason: ''
        change: -0.02902656887473687
      markov_505/2:
        fuel_l_per_100km: 14.23373819154426
        valid: true
        reason: ''
        change: -0.15391000081562956
      markov_506/2:
        fuel_l_per_100km: 13.78658574326773
        valid: true
        reason: ''
        change: -0.2744412282077413
  - step: 13000000
    valid: true
    worst_change: -0.02724497256770253
    mean_change: -0.10484355925780307
    cycles:
      markov_500:
        fuel_l_per_100km: 10.897222419352035
        valid: true
        reason: ''
        change: -0.09791810724768613
      markov_501:
        fuel_l_per_100km: 10.621144612232358
        valid: true
        reason: ''
        change: -0.07297549868031616
      markov_502:
        fuel_l_per_100km: 10.438272385364447
        valid: true
        reason: ''
        change: -0.07867811900761834
      markov_503:
        fuel_l_per_100km: 10.808291241763854
        valid: true
        reason: ''
        change: -0.02724497256770253
      markov_504:
        fuel_l_per_100km: 10.367575574408075
        valid: true
        reason: ''
        change: -0.029817869256360208
      markov_505/2:
        fuel_l_per_100km: 14.247045641659462
        valid: true
        reason: ''
        change: -0.15311897176158906
      markov_506/2:
        fuel_l_per_100km: 13.79209331696657
        valid: true
        reason: ''
        change: -0.27415137628334907
  - step: 14000000
    valid: false
    worst_change: -0.02825321609731135
    mean_change: -0.10591911684307674
    cycles:
      markov_500:
        fuel_l_per_100km: 10.906692060268698
        valid: true
        reason: ''
        change: -0.09713420183830235
      markov_501:
        fuel_l_per_100km: 10.540626179876135
        valid: false
        reason: engine stalled
        change: -0.08000323084358085
      markov_502:
        fuel_l_per_100km: 10.440375285098659
        valid: true
        reason: ''
        change: -0.07849250902666227
      markov_503:
        fuel_l_per_100km: 10.797088637404768
        valid: true
        reason: ''
        change: -0.02825321609731135
      markov_504:
        fuel_l_per_100km: 10.363825096731176
        valid: true
        reason: ''
        change: -0.030168833317125054
      markov_505/2:
        fuel_l_per_100km: 14.246646928989298
        valid: true
        reason: ''
        change: -0.15314267226796574
      markov_506/2:
        fuel_l_per_100km: 13.790425413409627
        valid: true
        reason: ''
        change: -0.27423915451058956
  - step: 15000000
    valid: true
    worst_change: -0.02619255791453856
    mean_change: -0.10257001637063289
    cycles:
      markov_500:
        fuel_l_per_100km: 10.923244697889354
        valid: true
        reason: ''
        change: -0.09576395957836947
      markov_501:
        fuel_l_per_100km: 10.67938924164565
        valid: true
        reason: ''
        change: -0.06789184710530405
      markov_502:
        fuel_l_per_100km: 10.469957059229824
        valid: true
        reason: ''
        change: -0.07588150839557795
      markov_503:
        fuel_l_per_100km: 10.819984631936837
        valid: true
        reason: ''
        change: -0.02619255791453856
      markov_504:
        fuel_l_per_100km: 10.39327585914054
        valid: true
        reason: ''
        change: -0.02741287526104197
      markov_505/2:
        fuel_l_per_100km: 14.26011941572605
        valid: true
        reason: ''
        change: -0.15234183301276005
      markov_506/2:
        fuel_l_per_100km: 13.823366531380119
        valid: true
        reason: ''
        change: -0.27250553332683813
  - step: 16000000
    valid: true
    worst_change: -0.021854192405625583
    mean_change: -0.10031422284620403
    cycles:
      markov_500:
        fuel_l_per_100km: 10.9782756570599
        valid: true
        reason: ''
        change: -0.09120844718280863
      markov_501:
        fuel_l_per_100km: 10.71609940377004
        valid: true
        reason: ''
        change: -0.06468774613698347
      markov_502:
        fuel_l_per_100km: 10.48509616614555
        valid: true
        reason: ''
        change: -0.0745452728629914
      markov_503:
        fuel_l_per_100km: 10.868188256293656
        valid: true
        reason: ''
        change: -0.021854192405625583
      markov_504:
        fuel_l_per_100km: 10.418702047657973
        valid: true
        reason: ''
        change: -0.0250335307773204
      markov_505/2:
        fuel_l_per_100km: 14.282284804576934
        valid: true
        reason: ''
        change: -0.1510242653026903
      markov_506/2:
        fuel_l_per_100km: 13.79789387423467
        valid: true
        reason: ''
        change: -0.2738461052550084
  - step: 17000000
    valid: true
    worst_change: -0.006226115779191743
    mean_change: -0.09479129726859477
    cycles:
      markov_500:
        fuel_l_per_100km: 10.961515623516377
        valid: true
        reason: ''
        change: -0.09259585786414748
      markov_501:
        fuel_l_per_100km: 10.732267227885744
        valid: true
        reason: ''
        change: -0.06327660170429916
      markov_502:
        fuel_l_per_100km: 10.531732535508201
        valid: true
        reason: ''
        change: -0.07042896836761359
      markov_503:
        fuel_l_per_100km: 11.041831978467949
        valid: true
        reason: ''
        change: -0.006226115779191743
      markov_504:
        fuel_l_per_100km: 10.546236228855237
        valid: true
        reason: ''
        change: -0.013099073895999735
      markov_505/2:
        fuel_l_per_100km: 14.329230778193885
        valid: true
        reason: ''
        change: -0.14823367591255576
      markov_506/2:
        fuel_l_per_100km: 13.877078480310493
        valid: true
        reason: ''
        change: -0.26967878735635586
  - step: 18000000
    valid: true
    worst_change: -0.01200335411822373
    mean_change: -0.0977990491842016
    cycles:
      markov_500:
        fuel_l_per_100km: 10.967121046598379
        valid: true
        reason: ''
        change: -0.0921318358896569
      markov_501:
        fuel_l_per_100km: 10.740896562293454
        valid: true
        reason: ''
        change: -0.06252342446040648
      markov_502:
        fuel_l_per_100km: 10.499625925599185
        valid: true
        reason: ''
        change: -0.07326282067014012
      markov_503:
        fuel_l_per_100km: 10.97764102310875
        valid: true
        reason: ''
        change: -0.01200335411822373
      markov_504:
        fuel_l_per_100km: 10.484244709638373
        valid: true
        reason: ''
        change: -0.018900147036986836
      markov_505/2:
        fuel_l_per_100km: 14.269771580993092
        valid: true
        reason: ''
        change: -0.15176808348940785
      markov_506/2:
        fuel_l_per_100km: 13.794899769752664
        valid: true
        reason: ''
        change: -0.2740036786245893
  - step: 19000000
    valid: true
    worst_change: -0.008604350701976737
    mean_change: -0.09663914660782158
    cycles:
      markov_500:
        fuel_l_per_100km: 10.961660348691716
        valid: true
        reason: ''
        change: -0.09258387738370255
      markov_501:
        fuel_l_per_100km: 10.716861232011315
        valid: true
        reason: ''
        change: -0.06462125297911359
      markov_502:
        fuel_l_per_100km: 10.499764429189408
        valid: true
        reason: ''
        change: -0.07325059581304127
      markov_503:
        fuel_l_per_100km: 11.015407385469807
        valid: true
        reason: ''
        change: -0.008604350701976737
      markov_504:
        fuel_l_per_100km: 10.506822488797134
        valid: true
        reason: ''
        change: -0.016787352417406143
      markov_505/2:
        fuel_l_per_100km: 14.309354835281134
        valid: true
        reason: ''
        change: -0.14941515306891018
      markov_506/2:
        fuel_l_per_100km: 13.847955959095362
        valid: true
        reason: ''
        change: -0.2712114438906006
  - step: 20000000
    valid: true
    worst_change: -0.007972526074888187
    mean_change: -0.09620295154438153
    cycles:
      markov_500:
        fuel_l_per_100km: 10.95634565005239
        valid: true
        reason: ''
        change: -0.09302383292681937
      markov_501:
        fuel_l_per_100km: 10.742557544668019
        valid: true
        reason: ''
        change: -0.06237845219859306
      markov_502:
        fuel_l_per_100km: 10.511691122598487
        valid: true
        reason: ''
        change: -0.07219790019445615
      markov_503:
        fuel_l_per_100km: 11.02242759548231
        valid: true
        reason: ''
        change: -0.007972526074888187
      markov_504:
        fuel_l_per_100km: 10.51875290089905
        valid: true
        reason: ''
        change: -0.015670922394724784
      markov_505/2:
        fuel_l_per_100km: 14.28076189701429
        valid: true
        reason: ''
        change: -0.15111479084426593
      markov_506/2:
        fuel_l_per_100km: 13.850791104941766
        valid: true
        reason: ''
        change: -0.27106223617692327
  - step: final
    valid: true
    worst_change: -0.008017000300759691
    mean_change: -0.09625759648293783
    cycles:
      markov_500:
        fuel_l_per_100km: 10.956558036082315
        valid: true
        reason: ''
        change: -0.09300625141985397
      markov_501:
        fuel_l_per_100km: 10.742606917813982
        valid: true
        reason: ''
        change: -0.06237414285928122
      markov_502:
        fuel_l_per_100km: 10.507770279118136
        valid: true
        reason: ''
        change: -0.07254396884997993
      markov_503:
        fuel_l_per_100km: 11.021933441895419
        valid: true
        reason: ''
        change: -0.008017000300759691
      markov_504:
        fuel_l_per_100km: 10.518553329192283
        valid: true
        reason: ''
        change: -0.015689598014913653
      markov_505/2:
        fuel_l_per_100km: 14.280846280091476
        valid: true
        reason: ''
        change: -0.1511097748971727
      markov_506/2:
        fuel_l_per_100km: 13.850787250298891
        valid: true
        reason: ''
        change: -0.2710624390386036
