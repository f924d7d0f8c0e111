env_id: HMVariator-v0
package_version: 0.3.0
results_hash: 2942f7ee8957ade0
algorithm: PPO (stable-baselines3)
seed: 2
command: python agents/train_ppo.py --config configs/ppo/experiments/wide_held.yaml
  --run /work/runs/v3_wide_seed2 --seed 2
commit: 07bd0fcbb432d79087eb2d1299de24c211e1298c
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
    throttle_scale: 0.7
    valve_scale: 0.5
    lug_guard_rpm: 1000
    lug_guard_held_rpm: 1000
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
  substeps: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
      substep_s: null
      max_active_set_passes: 6
      order: 2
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
wall_time_s: 3628.014147758484
env_time_s: 278.57897452791076
env_share_of_wall_time: 0.0767855259605387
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
    markov_500: 12.0655769301936
    markov_501: 11.44666265157539
    markov_502: 11.323553538858006
    markov_503: 11.10591150614626
    markov_504: 10.679954749492195
    markov_505/2: 16.825019117930324
    markov_506/2: 18.969974772061345
  chosen: 15000000
  candidates:
  - step: 10000000
    valid: false
    worst_change: -0.01126762212771859
    mean_change: -0.02104816410359202
    cycles:
      markov_500:
        fuel_l_per_100km: 11.92962656859126
        valid: true
        reason: ''
        change: -0.01126762212771859
      markov_501:
        fuel_l_per_100km: 11.244780658851187
        valid: true
        reason: ''
        change: -0.017636755696335493
      markov_502:
        fuel_l_per_100km: 11.093468976004724
        valid: true
        reason: ''
        change: -0.020319112906007963
      markov_503:
        fuel_l_per_100km: 10.873640346797046
        valid: true
        reason: ''
        change: -0.020914191439457275
      markov_504:
        fuel_l_per_100km: 10.519176412664802
        valid: true
        reason: ''
        change: -0.01505421517212302
      markov_505/2:
        fuel_l_per_100km: 16.03418786720658
        valid: true
        reason: ''
        change: -0.047003289873291165
      markov_506/2:
        fuel_l_per_100km: 18.682732144213126
        valid: false
        reason: oil over its limit
        change: -0.015141961510210633
  - step: 11000000
    valid: false
    worst_change: -0.010138398698525175
    mean_change: -0.022115249235033514
    cycles:
      markov_500:
        fuel_l_per_100km: 11.943251300747571
        valid: true
        reason: ''
        change: -0.010138398698525175
      markov_501:
        fuel_l_per_100km: 11.2741898627303
        valid: true
        reason: ''
        change: -0.015067517414899423
      markov_502:
        fuel_l_per_100km: 11.086803179537492
        valid: true
        reason: ''
        change: -0.02090777939169708
      markov_503:
        fuel_l_per_100km: 10.861502768940131
        valid: true
        reason: ''
        change: -0.022007084881854877
      markov_504:
        fuel_l_per_100km: 10.510991341272936
        valid: true
        reason: ''
        change: -0.01582061087171671
      markov_505/2:
        fuel_l_per_100km: 15.840571412686456
        valid: true
        reason: ''
        change: -0.058510941256212146
      markov_506/2:
        fuel_l_per_100km: 18.735611885625353
        valid: false
        reason: oil over its limit
        change: -0.012354412130329173
  - step: 12000000
    valid: false
    worst_change: -0.007287602473399213
    mean_change: -0.02016671296250026
    cycles:
      markov_500:
        fuel_l_per_100km: 11.90919454409431
        valid: true
        reason: ''
        change: -0.012961036758047606
      markov_501:
        fuel_l_per_100km: 11.272950187405959
        valid: true
        reason: ''
        change: -0.015175817568583994
      markov_502:
        fuel_l_per_100km: 11.06868472945793
        valid: true
        reason: ''
        change: -0.02250784689854346
      markov_503:
        fuel_l_per_100km: 10.937695191942884
        valid: true
        reason: ''
        change: -0.015146556328157423
      markov_504:
        fuel_l_per_100km: 10.602123484844004
        valid: true
        reason: ''
        change: -0.007287602473399213
      markov_505/2:
        fuel_l_per_100km: 15.864842471737806
        valid: true
        reason: ''
        change: -0.05706838366497091
      markov_506/2:
        fuel_l_per_100km: 18.760930448608036
        valid: false
        reason: oil over its limit
        change: -0.011019747045799222
  - step: 13000000
    valid: false
    worst_change: -0.014738934987360675
    mean_change: -0.03129470050881503
    cycles:
      markov_500:
        fuel_l_per_100km: 11.887743176234478
        valid: true
        reason: ''
        change: -0.014738934987360675
      markov_501:
        fuel_l_per_100km: 11.192368640508379
        valid: true
        reason: ''
        change: -0.02221555913784301
      markov_502:
        fuel_l_per_100km: 11.025021179279893
        valid: true
        reason: ''
        change: -0.026363840516465675
      markov_503:
        fuel_l_per_100km: 10.74946643004952
        valid: true
        reason: ''
        change: -0.03209507620328833
      markov_504:
        fuel_l_per_100km: 10.388408300101142
        valid: true
        reason: ''
        change: -0.027298472346515834
      markov_505/2:
        fuel_l_per_100km: 15.558535990134283
        valid: true
        reason: ''
        change: -0.0752738002209078
      markov_506/2:
        fuel_l_per_100km: 18.570140437563488
        valid: false
        reason: oil over its limit
        change: -0.021077220149323894
  - step: 14000000
    valid: false
    worst_change: -0.01587658185739249
    mean_change: -0.032346621047061666
    cycles:
      markov_500:
        fuel_l_per_100km: 11.874016810404715
        valid: true
        reason: ''
        change: -0.01587658185739249
      markov_501:
        fuel_l_per_100km: 11.16273340048437
        valid: true
        reason: ''
        change: -0.024804544322964195
      markov_502:
        fuel_l_per_100km: 11.021132893238015
        valid: true
        reason: ''
        change: -0.026707220889820582
      markov_503:
        fuel_l_per_100km: 10.743210571835833
        valid: true
        reason: ''
        change: -0.03265836704260605
      markov_504:
        fuel_l_per_100km: 10.392901995082733
        valid: true
        reason: ''
        change: -0.026877712606704685
      markov_505/2:
        fuel_l_per_100km: 15.607672363838246
        valid: true
        reason: ''
        change: -0.07235336528056358
      markov_506/2:
        fuel_l_per_100km: 18.454967362365092
        valid: false
        reason: oil over its limit
        change: -0.027148555329380097
  - step: 15000000
    valid: true
    worst_change: -0.01807290106776649
    mean_change: -0.05845170624496321
    cycles:
      markov_500:
        fuel_l_per_100km: 11.847516952008686
        valid: true
        reason: ''
        change: -0.01807290106776649
      markov_501:
        fuel_l_per_100km: 11.127181767153951
        valid: true
        reason: ''
        change: -0.027910395732460014
      markov_502:
        fuel_l_per_100km: 10.99621652081762
        valid: true
        reason: ''
        change: -0.02890762311646189
      markov_503:
        fuel_l_per_100km: 10.73978818164724
        valid: true
        reason: ''
        change: -0.03296652636718733
      markov_504:
        fuel_l_per_100km: 10.358963827441302
        valid: true
        reason: ''
        change: -0.030055457123182583
      markov_505/2:
        fuel_l_per_100km: 15.556911506065441
        valid: true
        reason: ''
        change: -0.07537035191320929
      markov_506/2:
        fuel_l_per_100km: 15.254160994833692
        valid: true
        reason: ''
        change: -0.19587868839447486
  - step: 16000000
    valid: true
    worst_change: -0.016394758586820046
    mean_change: -0.05804770497432711
    cycles:
      markov_500:
        fuel_l_per_100km: 11.867764709212372
        valid: true
        reason: ''
        change: -0.016394758586820046
      markov_501:
        fuel_l_per_100km: 11.131742043226511
        valid: true
        reason: ''
        change: -0.027512002225866028
      markov_502:
        fuel_l_per_100km: 11.028316255941135
        valid: true
        reason: ''
        change: -0.026072847353415307
      markov_503:
        fuel_l_per_100km: 10.726156123049181
        valid: true
        reason: ''
        change: -0.03419398604850343
      markov_504:
        fuel_l_per_100km: 10.33065156041678
        valid: true
        reason: ''
        change: -0.0327064296870756
      markov_505/2:
        fuel_l_per_100km: 15.532802057610333
        valid: true
        reason: ''
        change: -0.07680330413074443
      markov_506/2:
        fuel_l_per_100km: 15.315397621473238
        valid: true
        reason: ''
        change: -0.19265060678786494
  - step: 17000000
    valid: false
    worst_change: -0.016659421370578964
    mean_change: -0.031547659887958525
    cycles:
      markov_500:
        fuel_l_per_100km: 11.864571400034368
        valid: true
        reason: ''
        change: -0.016659421370578964
      markov_501:
        fuel_l_per_100km: 11.11746526816681
        valid: true
        reason: ''
        change: -0.028759245679636836
      markov_502:
        fuel_l_per_100km: 11.001571201199777
        valid: true
        reason: ''
        change: -0.028434743259111328
      markov_503:
        fuel_l_per_100km: 10.792559749322084
        valid: true
        reason: ''
        change: -0.028214861666308044
      markov_504:
        fuel_l_per_100km: 10.322451886967574
        valid: true
        reason: ''
        change: -0.033474192626295474
      markov_505/2:
        fuel_l_per_100km: 15.760423492479129
        valid: true
        reason: ''
        change: -0.06327455665810577
      markov_506/2:
        fuel_l_per_100km: 18.552320464275606
        valid: false
        reason: oil over its limit
        change: -0.022016597955673234
  - step: 18000000
    valid: false
    worst_change: -0.018339067618794003
    mean_change: -0.036040958501321975
    cycles:
      markov_500:
        fuel_l_per_100km: 11.84430549901102
        valid: true
        reason: ''
        change: -0.018339067618794003
      markov_501:
        fuel_l_per_100km: 11.106370238906951
        valid: true
        reason: ''
        change: -0.029728526385951026
      markov_502:
        fuel_l_per_100km: 10.992021855159345
        valid: true
        reason: ''
        change: -0.029278060333355005
      markov_503:
        fuel_l_per_100km: 10.701954813302615
        valid: true
        reason: ''
        change: -0.03637312368463286
      markov_504:
        fuel_l_per_100km: 10.277017335229104
        valid: true
        reason: ''
        change: -0.03772838216212948
      markov_505/2:
        fuel_l_per_100km: 15.662814044131006
        valid: true
        reason: ''
        change: -0.0690760031625024
      markov_506/2:
        fuel_l_per_100km: 18.367421102699105
        valid: false
        reason: oil over its limit
        change: -0.031763546161889034
  - step: 19000000
    valid: false
    worst_change: -0.017928818550722925
    mean_change: -0.03835421768044832
    cycles:
      markov_500:
        fuel_l_per_100km: 11.849255390702371
        valid: true
        reason: ''
        change: -0.017928818550722925
      markov_501:
        fuel_l_per_100km: 11.097522264219135
        valid: true
        reason: ''
        change: -0.030501500566910145
      markov_502:
        fuel_l_per_100km: 10.97952234211284
        valid: true
        reason: ''
        change: -0.030381911081586277
      markov_503:
        fuel_l_per_100km: 10.682927412290667
        valid: true
        reason: ''
        change: -0.03808639152414495
      markov_504:
        fuel_l_per_100km: 10.264404685952723
        valid: true
        reason: ''
        change: -0.03890934683587777
      markov_505/2:
        fuel_l_per_100km: 15.629862303256553
        valid: true
        reason: ''
        change: -0.07103449965177744
      markov_506/2:
        fuel_l_per_100km: 18.180120878654737
        valid: false
        reason: oil over its limit
        change: -0.04163705555211872
  - step: 20000000
    valid: false
    worst_change: -0.01984821080273602
    mean_change: -0.03497732504153025
    cycles:
      markov_500:
        fuel_l_per_100km: 11.826096815826489
        valid: true
        reason: ''
        change: -0.01984821080273602
      markov_501:
        fuel_l_per_100km: 11.10243079419382
        valid: true
        reason: ''
        change: -0.030072683004613077
      markov_502:
        fuel_l_per_100km: 10.984389479453267
        valid: true
        reason: ''
        change: -0.02995208688163664
      markov_503:
        fuel_l_per_100km: 10.718706581485257
        valid: true
        reason: ''
        change: -0.03486475868700334
      markov_504:
        fuel_l_per_100km: 10.276699007002179
        valid: true
        reason: ''
        change: -0.03775818830217326
      markov_505/2:
        fuel_l_per_100km: 15.67963318199677
        valid: true
        reason: ''
        change: -0.06807635271646872
      markov_506/2:
        fuel_l_per_100km: 18.50959255113941
        valid: false
        reason: oil over its limit
        change: -0.024268994896080698
  - step: final
    valid: false
    worst_change: -0.019850947965271204
    mean_change: -0.034997097527080294
    cycles:
      markov_500:
        fuel_l_per_100km: 11.826063790381351
        valid: true
        reason: ''
        change: -0.019850947965271204
      markov_501:
        fuel_l_per_100km: 11.102400809294963
        valid: true
        reason: ''
        change: -0.030075302536591075
      markov_502:
        fuel_l_per_100km: 10.984361744940552
        valid: true
        reason: ''
        change: -0.02995453615806032
      markov_503:
        fuel_l_per_100km: 10.717876638251646
        valid: true
        reason: ''
        change: -0.034939488548946795
      markov_504:
        fuel_l_per_100km: 10.277148567621827
        valid: true
        reason: ''
        change: -0.03771609443284585
      markov_505/2:
        fuel_l_per_100km: 15.678590422937988
        valid: true
        reason: ''
        change: -0.06813832941031217
      markov_506/2:
        fuel_l_per_100km: 18.50890984562195
        valid: false
        reason: oil over its limit
        change: -0.02430498363753464
