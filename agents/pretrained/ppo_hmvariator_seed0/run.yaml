env_id: HMVariator-v0
package_version: 0.3.0
results_hash: 2942f7ee8957ade0
algorithm: PPO (stable-baselines3)
seed: 0
command: python agents/train_ppo.py --config configs/ppo/experiments/wide_held.yaml
  --run /work/runs/v3_wide_seed0 --seed 0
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
  - markov_train_1000000
  - markov_train_1000001
  - markov_train_1000002
  - markov_train_1000003
  - markov_train_1000004
  - markov_train_1000005
  - markov_train_1000006
  - markov_train_1000007
  - markov_train_1000008
  - markov_train_1000009
  - markov_train_1000010
  - markov_train_1000011
  - markov_train_1000012
  - markov_train_1000013
  - markov_train_1000014
  - markov_train_1000015
  - markov_train_1000016
  - markov_train_1000017
  - markov_train_1000018
  - markov_train_1000019
  - markov_train_1000020
  - markov_train_1000021
  - markov_train_1000022
  - markov_train_1000023
  - markov_train_1000024
  - markov_train_1000025
  - markov_train_1000026
  - markov_train_1000027
  - markov_train_1000028
  - markov_train_1000029
  - markov_train_1000030
  - markov_train_1000031
  - markov_train_1000032
  - markov_train_1000033
  - markov_train_1000034
  - markov_train_1000035
  - markov_train_1000036
  - markov_train_1000037
  - markov_train_1000038
  - markov_train_1000039
  - markov_train_1000040
  - markov_train_1000041
  - markov_train_1000042
  - markov_train_1000043
  - markov_train_1000044
  - markov_train_1000045
  - markov_train_1000046
  - markov_train_1000047
  - markov_train_1000048
  - markov_train_1000049
  - markov_train_1000050
  - markov_train_1000051
  - markov_train_1000052
  - markov_train_1000053
  - markov_train_1000054
  - markov_train_1000055
  - markov_train_1000056
  - markov_train_1000057
  - markov_train_1000058
  - markov_train_1000059
  - markov_train_1000060
  - markov_train_1000061
  - markov_train_1000062
  - markov_train_1000063
  - markov_train_1000064
  - markov_train_1000065
  - markov_train_1000066
  - markov_train_1000067
  - markov_train_1000068
  - markov_train_1000069
  - markov_train_1000070
  - markov_train_1000071
  - markov_train_1000072
  - markov_train_1000073
  - markov_train_1000074
  - markov_train_1000075
  - markov_train_1000076
  - markov_train_1000077
  - markov_train_1000078
  - markov_train_1000079
  - markov_train_1000080
  - markov_train_1000081
  - markov_train_1000082
  - markov_train_1000083
  - markov_train_1000084
  - markov_train_1000085
  - markov_train_1000086
  - markov_train_1000087
  - markov_train_1000088
  - markov_train_1000089
  - markov_train_1000090
  - markov_train_1000091
  - markov_train_1000092
  - markov_train_1000093
  - markov_train_1000094
  - markov_train_1000095
  - markov_train_1000096
  - markov_train_1000097
  - markov_train_1000098
  - markov_train_1000099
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
wall_time_s: 3311.1929502487183
env_time_s: 281.81374553596106
env_share_of_wall_time: 0.08510943027792832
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
  chosen: 17000000
  candidates:
  - step: 10000000
    valid: false
    worst_change: -0.010926004372628806
    mean_change: -0.026556617464081857
    cycles:
      markov_500:
        fuel_l_per_100km: 11.826758587844358
        valid: true
        reason: ''
        change: -0.019793362864531594
      markov_501:
        fuel_l_per_100km: 11.240653350624907
        valid: true
        reason: ''
        change: -0.01799732439237489
      markov_502:
        fuel_l_per_100km: 11.199832343378747
        valid: true
        reason: ''
        change: -0.010926004372628806
      markov_503:
        fuel_l_per_100km: 10.877531776292045
        valid: true
        reason: ''
        change: -0.02056379881361603
      markov_504:
        fuel_l_per_100km: 10.501929945448728
        valid: true
        reason: ''
        change: -0.016669059768435024
      markov_505/2:
        fuel_l_per_100km: 15.51362065510923
        valid: true
        reason: ''
        change: -0.07794335647580597
      markov_506/2:
        fuel_l_per_100km: 18.552570533966566
        valid: false
        reason: oil over its limit
        change: -0.022003415561180684
  - step: 11000000
    valid: false
    worst_change: -0.010252737519804156
    mean_change: -0.02704634070456099
    cycles:
      markov_500:
        fuel_l_per_100km: 11.820558557642551
        valid: true
        reason: ''
        change: -0.020307223928753948
      markov_501:
        fuel_l_per_100km: 11.23451628488435
        valid: true
        reason: ''
        change: -0.018533468937502406
      markov_502:
        fuel_l_per_100km: 11.207456116632645
        valid: true
        reason: ''
        change: -0.010252737519804156
      markov_503:
        fuel_l_per_100km: 10.874708550278203
        valid: true
        reason: ''
        change: -0.020818008115777165
      markov_504:
        fuel_l_per_100km: 10.492792881208143
        valid: true
        reason: ''
        change: -0.01752459375288562
      markov_505/2:
        fuel_l_per_100km: 15.500425430193165
        valid: true
        reason: ''
        change: -0.07872761858116095
      markov_506/2:
        fuel_l_per_100km: 18.530616230556994
        valid: false
        reason: oil over its limit
        change: -0.02316073409604269
  - step: 12000000
    valid: false
    worst_change: -0.011882455905345646
    mean_change: -0.02790023028478585
    cycles:
      markov_500:
        fuel_l_per_100km: 11.810326455287958
        valid: true
        reason: ''
        change: -0.021155264798560003
      markov_501:
        fuel_l_per_100km: 11.217263351605247
        valid: true
        reason: ''
        change: -0.020040714656561653
      markov_502:
        fuel_l_per_100km: 11.189001913240705
        valid: true
        reason: ''
        change: -0.011882455905345646
      markov_503:
        fuel_l_per_100km: 10.868490603073322
        valid: true
        reason: ''
        change: -0.02137788536686458
      markov_504:
        fuel_l_per_100km: 10.496724763639477
        valid: true
        reason: ''
        change: -0.01715643840732839
      markov_505/2:
        fuel_l_per_100km: 15.568976545124134
        valid: true
        reason: ''
        change: -0.07465326273939465
      markov_506/2:
        fuel_l_per_100km: 18.41917036000354
        valid: false
        reason: oil over its limit
        change: -0.02903559011944601
  - step: 13000000
    valid: false
    worst_change: -0.011813032602249973
    mean_change: -0.02692644406072009
    cycles:
      markov_500:
        fuel_l_per_100km: 11.814166212322453
        valid: true
        reason: ''
        change: -0.020837024149421568
      markov_501:
        fuel_l_per_100km: 11.228880688496188
        valid: true
        reason: ''
        change: -0.0190258042635012
      markov_502:
        fuel_l_per_100km: 11.189788031730153
        valid: true
        reason: ''
        change: -0.011813032602249973
      markov_503:
        fuel_l_per_100km: 10.865192957932214
        valid: true
        reason: ''
        change: -0.021674812380850228
      markov_504:
        fuel_l_per_100km: 10.498837411946567
        valid: true
        reason: ''
        change: -0.016958624057301308
      markov_505/2:
        fuel_l_per_100km: 15.62825906165551
        valid: true
        reason: ''
        change: -0.07112978879170684
      markov_506/2:
        fuel_l_per_100km: 18.456912413621954
        valid: false
        reason: oil over its limit
        change: -0.02704602218000951
  - step: 14000000
    valid: false
    worst_change: -0.011954865101696743
    mean_change: -0.026331150338683145
    cycles:
      markov_500:
        fuel_l_per_100km: 11.812209721833693
        valid: true
        reason: ''
        change: -0.020999178889313352
      markov_501:
        fuel_l_per_100km: 11.24436242920146
        valid: true
        reason: ''
        change: -0.01767329295286668
      markov_502:
        fuel_l_per_100km: 11.188181983829118
        valid: true
        reason: ''
        change: -0.011954865101696743
      markov_503:
        fuel_l_per_100km: 10.866276334574232
        valid: true
        reason: ''
        change: -0.021577262833348487
      markov_504:
        fuel_l_per_100km: 10.51129128288476
        valid: true
        reason: ''
        change: -0.015792526332141565
      markov_505/2:
        fuel_l_per_100km: 15.649423652323184
        valid: true
        reason: ''
        change: -0.06987186506993714
      markov_506/2:
        fuel_l_per_100km: 18.4682367485143
        valid: false
        reason: oil over its limit
        change: -0.02644906119147805
  - step: 15000000
    valid: false
    worst_change: -0.012685594541915535
    mean_change: -0.026441558339631625
    cycles:
      markov_500:
        fuel_l_per_100km: 11.808243553998961
        valid: true
        reason: ''
        change: -0.021327896517792988
      markov_501:
        fuel_l_per_100km: 11.22069046533642
        valid: true
        reason: ''
        change: -0.01974131614753849
      markov_502:
        fuel_l_per_100km: 11.17990752989038
        valid: true
        reason: ''
        change: -0.012685594541915535
      markov_503:
        fuel_l_per_100km: 10.86333912619833
        valid: true
        reason: ''
        change: -0.02184173535091516
      markov_504:
        fuel_l_per_100km: 10.5029952784915
        valid: true
        reason: ''
        change: -0.0165693090608936
      markov_505/2:
        fuel_l_per_100km: 15.740755542414302
        valid: true
        reason: ''
        change: -0.06444352710188184
      markov_506/2:
        fuel_l_per_100km: 18.42968087300813
        valid: false
        reason: oil over its limit
        change: -0.02848152965648376
  - step: 16000000
    valid: false
    worst_change: -0.013575716003855764
    mean_change: -0.027687110825544186
    cycles:
      markov_500:
        fuel_l_per_100km: 11.793794491613534
        valid: true
        reason: ''
        change: -0.02252544077688834
      markov_501:
        fuel_l_per_100km: 11.197768940018175
        valid: true
        reason: ''
        change: -0.02174377974902242
      markov_502:
        fuel_l_per_100km: 11.169828191860013
        valid: true
        reason: ''
        change: -0.013575716003855764
      markov_503:
        fuel_l_per_100km: 10.86466597586192
        valid: true
        reason: ''
        change: -0.02172226297236657
      markov_504:
        fuel_l_per_100km: 10.491833018353393
        valid: true
        reason: ''
        change: -0.017614468932815153
      markov_505/2:
        fuel_l_per_100km: 15.629672601862401
        valid: true
        reason: ''
        change: -0.07104577461038664
      markov_506/2:
        fuel_l_per_100km: 18.484678565496857
        valid: false
        reason: oil over its limit
        change: -0.025582332733474433
  - step: 17000000
    valid: false
    worst_change: -0.013737763781055179
    mean_change: -0.0278078996518194
    cycles:
      markov_500:
        fuel_l_per_100km: 11.802076221916876
        valid: true
        reason: ''
        change: -0.02183904754834598
      markov_501:
        fuel_l_per_100km: 11.189966410513723
        valid: true
        reason: ''
        change: -0.02242542205315534
      markov_502:
        fuel_l_per_100km: 11.167993235179043
        valid: true
        reason: ''
        change: -0.013737763781055179
      markov_503:
        fuel_l_per_100km: 10.871800076044321
        valid: true
        reason: ''
        change: -0.021079893349805312
      markov_504:
        fuel_l_per_100km: 10.498092063552972
        valid: true
        reason: ''
        change: -0.017028413528425212
      markov_505/2:
        fuel_l_per_100km: 15.574032011215548
        valid: true
        reason: ''
        change: -0.0743527896132734
      markov_506/2:
        fuel_l_per_100km: 18.51105375532065
        valid: false
        reason: oil over its limit
        change: -0.024191967688675375
  - step: 18000000
    valid: false
    worst_change: -0.013147957877454708
    mean_change: -0.02913643513576523
    cycles:
      markov_500:
        fuel_l_per_100km: 11.80874742148719
        valid: true
        reason: ''
        change: -0.02128613577223193
      markov_501:
        fuel_l_per_100km: 11.220020228273508
        valid: true
        reason: ''
        change: -0.019799869202111076
      markov_502:
        fuel_l_per_100km: 11.174671933905998
        valid: true
        reason: ''
        change: -0.013147957877454708
      markov_503:
        fuel_l_per_100km: 10.870908464918262
        valid: true
        reason: ''
        change: -0.021160175920539426
      markov_504:
        fuel_l_per_100km: 10.515963702980967
        valid: true
        reason: ''
        change: -0.015355031960133103
      markov_505/2:
        fuel_l_per_100km: 15.593256400552884
        valid: true
        reason: ''
        change: -0.07321018233285448
      markov_506/2:
        fuel_l_per_100km: 18.211257487041177
        valid: false
        reason: oil over its limit
        change: -0.03999569288503191
  - step: 19000000
    valid: false
    worst_change: -0.012356834316782583
    mean_change: -0.026145616390230213
    cycles:
      markov_500:
        fuel_l_per_100km: 11.810819089106621
        valid: true
        reason: ''
        change: -0.02111443510417299
      markov_501:
        fuel_l_per_100km: 11.225661593776115
        valid: true
        reason: ''
        change: -0.019307029876420745
      markov_502:
        fuel_l_per_100km: 11.18363026390112
        valid: true
        reason: ''
        change: -0.012356834316782583
      markov_503:
        fuel_l_per_100km: 10.876518538308359
        valid: true
        reason: ''
        change: -0.020655032926468975
      markov_504:
        fuel_l_per_100km: 10.517830962566444
        valid: true
        reason: ''
        change: -0.015180194179517437
      markov_505/2:
        fuel_l_per_100km: 15.628357801709791
        valid: true
        reason: ''
        change: -0.07112392014730362
      markov_506/2:
        fuel_l_per_100km: 18.528318320022358
        valid: false
        reason: oil over its limit
        change: -0.02328186818094513
  - step: 20000000
    valid: false
    worst_change: -0.011599775866861672
    mean_change: -0.026111716388207973
    cycles:
      markov_500:
        fuel_l_per_100km: 11.80704193017666
        valid: true
        reason: ''
        change: -0.021427487596549888
      markov_501:
        fuel_l_per_100km: 11.22819570848501
        valid: true
        reason: ''
        change: -0.019085645287215014
      markov_502:
        fuel_l_per_100km: 11.192202855790844
        valid: true
        reason: ''
        change: -0.011599775866861672
      markov_503:
        fuel_l_per_100km: 10.876658673326746
        valid: true
        reason: ''
        change: -0.020642414870012282
      markov_504:
        fuel_l_per_100km: 10.519138928696114
        valid: true
        reason: ''
        change: -0.015057724921889504
      markov_505/2:
        fuel_l_per_100km: 15.626463269213613
        valid: true
        reason: ''
        change: -0.07123652224795496
      markov_506/2:
        fuel_l_per_100km: 18.519770909487317
        valid: false
        reason: oil over its limit
        change: -0.02373244392697249
  - step: final
    valid: false
    worst_change: -0.011608956463788789
    mean_change: -0.026139013490176017
    cycles:
      markov_500:
        fuel_l_per_100km: 11.80715318947483
        valid: true
        reason: ''
        change: -0.021418266379958695
      markov_501:
        fuel_l_per_100km: 11.22887041452371
        valid: true
        reason: ''
        change: -0.019026701815284652
      markov_502:
        fuel_l_per_100km: 11.192098898810022
        valid: true
        reason: ''
        change: -0.011608956463788789
      markov_503:
        fuel_l_per_100km: 10.876657606229998
        valid: true
        reason: ''
        change: -0.020642510953683413
      markov_504:
        fuel_l_per_100km: 10.519517144482753
        valid: true
        reason: ''
        change: -0.015022311308675707
      markov_505/2:
        fuel_l_per_100km: 15.62208538932814
        valid: true
        reason: ''
        change: -0.07149672283701747
      markov_506/2:
        fuel_l_per_100km: 18.519293231373783
        valid: false
        reason: oil over its limit
        change: -0.023757624672823385
