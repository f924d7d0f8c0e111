env_id: HMVariator-v0
package_version: 0.2.0
results_hash: 706bc50e03f5104f
algorithm: PPO (stable-baselines3)
seed: 0
command: python agents/train_ppo.py --config configs/ppo/experiments/mid_lug.yaml
  --run /work/runs/mid_lug_seed0 --seed 0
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
wall_time_s: 2350.5119194984436
env_time_s: 234.8246189804995
env_share_of_wall_time: 0.09990360696856487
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
  chosen: 19000000
  candidates:
  - step: 10000000
    valid: true
    worst_change: -0.006769946148052153
    mean_change: -0.09366527754491412
    cycles:
      markov_500:
        fuel_l_per_100km: 11.127577371732547
        valid: true
        reason: ''
        change: -0.07884911668737071
      markov_501:
        fuel_l_per_100km: 10.839008230948597
        valid: true
        reason: ''
        change: -0.05396013641290853
      markov_502:
        fuel_l_per_100km: 10.605022258886168
        valid: true
        reason: ''
        change: -0.06396013681128498
      markov_503:
        fuel_l_per_100km: 11.035789473575145
        valid: true
        reason: ''
        change: -0.006769946148052153
      markov_504:
        fuel_l_per_100km: 10.596934066412148
        valid: true
        reason: ''
        change: -0.008354846500496338
      markov_505/2:
        fuel_l_per_100km: 14.148840694592675
        valid: true
        reason: ''
        change: -0.15895652634250723
      markov_506/2:
        fuel_l_per_100km: 13.589636791061986
        valid: true
        reason: ''
        change: -0.28480623391177884
  - step: 11000000
    valid: true
    worst_change: -0.011984127609678041
    mean_change: -0.09591479990055873
    cycles:
      markov_500:
        fuel_l_per_100km: 11.121967059546277
        valid: true
        reason: ''
        change: -0.07931354338631869
      markov_501:
        fuel_l_per_100km: 10.848390203798408
        valid: true
        reason: ''
        change: -0.053141268106335016
      markov_502:
        fuel_l_per_100km: 10.594579240152008
        valid: true
        reason: ''
        change: -0.0648818776231922
      markov_503:
        fuel_l_per_100km: 10.97785464904546
        valid: true
        reason: ''
        change: -0.011984127609678041
      markov_504:
        fuel_l_per_100km: 10.549448931366117
        valid: true
        reason: ''
        change: -0.012798434026525918
      markov_505/2:
        fuel_l_per_100km: 14.096422696518273
        valid: true
        reason: ''
        change: -0.16207238693732717
      markov_506/2:
        fuel_l_per_100km: 13.543924751543724
        valid: true
        reason: ''
        change: -0.2872119616145341
  - step: 12000000
    valid: true
    worst_change: -0.01470439294421344
    mean_change: -0.10007484455248827
    cycles:
      markov_500:
        fuel_l_per_100km: 11.02838481524414
        valid: true
        reason: ''
        change: -0.08706036590855748
      markov_501:
        fuel_l_per_100km: 10.74438096807292
        valid: true
        reason: ''
        change: -0.062219301915423464
      markov_502:
        fuel_l_per_100km: 10.53114858136517
        valid: true
        reason: ''
        change: -0.07048051039579684
      markov_503:
        fuel_l_per_100km: 10.94762975257986
        valid: true
        reason: ''
        change: -0.01470439294421344
      markov_504:
        fuel_l_per_100km: 10.486443278431238
        valid: true
        reason: ''
        change: -0.01869440827571711
      markov_505/2:
        fuel_l_per_100km: 14.081245785908168
        valid: true
        reason: ''
        change: -0.16297454153037383
      markov_506/2:
        fuel_l_per_100km: 13.59753836374947
        valid: true
        reason: ''
        change: -0.28439039089733575
  - step: 13000000
    valid: true
    worst_change: -0.01776525112150884
    mean_change: -0.09973332472032648
    cycles:
      markov_500:
        fuel_l_per_100km: 11.05913960685589
        valid: true
        reason: ''
        change: -0.08451445654186762
      markov_501:
        fuel_l_per_100km: 10.771142395312726
        valid: true
        reason: ''
        change: -0.05988353683102632
      markov_502:
        fuel_l_per_100km: 10.556170173965105
        valid: true
        reason: ''
        change: -0.0682720088441493
      markov_503:
        fuel_l_per_100km: 10.913620525490828
        valid: true
        reason: ''
        change: -0.01776525112150884
      markov_504:
        fuel_l_per_100km: 10.467323216866077
        valid: true
        reason: ''
        change: -0.02048363488285443
      markov_505/2:
        fuel_l_per_100km: 14.079942784054372
        valid: true
        reason: ''
        change: -0.16305199531114312
      markov_506/2:
        fuel_l_per_100km: 13.601870694639727
        valid: true
        reason: ''
        change: -0.2841623895097357
  - step: 14000000
    valid: true
    worst_change: -0.019895066043078002
    mean_change: -0.10210591631440302
    cycles:
      markov_500:
        fuel_l_per_100km: 10.995915245529714
        valid: true
        reason: ''
        change: -0.08974822615199218
      markov_501:
        fuel_l_per_100km: 10.737009325920168
        valid: true
        reason: ''
        change: -0.06286270647680103
      markov_502:
        fuel_l_per_100km: 10.494278108703275
        valid: true
        reason: ''
        change: -0.07373483946212434
      markov_503:
        fuel_l_per_100km: 10.889956129713674
        valid: true
        reason: ''
        change: -0.019895066043078002
      markov_504:
        fuel_l_per_100km: 10.452053993599112
        valid: true
        reason: ''
        change: -0.02191250583321558
      markov_505/2:
        fuel_l_per_100km: 14.07418602027102
        valid: true
        reason: ''
        change: -0.16339419215354778
      markov_506/2:
        fuel_l_per_100km: 13.620273705377983
        valid: true
        reason: ''
        change: -0.28319387808006224
  - step: 15000000
    valid: true
    worst_change: -0.019775897709651935
    mean_change: -0.10168368236678714
    cycles:
      markov_500:
        fuel_l_per_100km: 11.031022831953399
        valid: true
        reason: ''
        change: -0.08684198850791136
      markov_501:
        fuel_l_per_100km: 10.736909480952622
        valid: true
        reason: ''
        change: -0.06287142104897081
      markov_502:
        fuel_l_per_100km: 10.511329377925033
        valid: true
        reason: ''
        change: -0.0722298291641823
      markov_503:
        fuel_l_per_100km: 10.891280210307597
        valid: true
        reason: ''
        change: -0.019775897709651935
      markov_504:
        fuel_l_per_100km: 10.429104252318659
        valid: true
        reason: ''
        change: -0.02406010810876069
      markov_505/2:
        fuel_l_per_100km: 14.09952660904924
        valid: true
        reason: ''
        change: -0.16188788239498886
      markov_506/2:
        fuel_l_per_100km: 13.60270181071723
        valid: true
        reason: ''
        change: -0.284118649633044
  - step: 16000000
    valid: true
    worst_change: -0.023459993302414217
    mean_change: -0.10381798198897298
    cycles:
      markov_500:
        fuel_l_per_100km: 11.011849046710141
        valid: true
        reason: ''
        change: -0.08842921173029394
      markov_501:
        fuel_l_per_100km: 10.710644301668884
        valid: true
        reason: ''
        change: -0.06516387309783356
      markov_502:
        fuel_l_per_100km: 10.492533452537874
        valid: true
        reason: ''
        change: -0.07388882949425324
      markov_503:
        fuel_l_per_100km: 10.850346185803833
        valid: true
        reason: ''
        change: -0.023459993302414217
      markov_504:
        fuel_l_per_100km: 10.3755304437756
        valid: true
        reason: ''
        change: -0.029073464544054684
      markov_505/2:
        fuel_l_per_100km: 14.088119932465421
        valid: true
        reason: ''
        change: -0.16256592458261554
      markov_506/2:
        fuel_l_per_100km: 13.60220915285986
        valid: true
        reason: ''
        change: -0.28414457717134567
  - step: 17000000
    valid: true
    worst_change: -0.023185108656611275
    mean_change: -0.10290134620756826
    cycles:
      markov_500:
        fuel_l_per_100km: 11.029676901153465
        valid: true
        reason: ''
        change: -0.08695340587251998
      markov_501:
        fuel_l_per_100km: 10.727284827371381
        valid: true
        reason: ''
        change: -0.06371147078111061
      markov_502:
        fuel_l_per_100km: 10.498295783702385
        valid: true
        reason: ''
        change: -0.07338022408606015
      markov_503:
        fuel_l_per_100km: 10.853400431966477
        valid: true
        reason: ''
        change: -0.023185108656611275
      markov_504:
        fuel_l_per_100km: 10.385338935523501
        valid: true
        reason: ''
        change: -0.02815560063700495
      markov_505/2:
        fuel_l_per_100km: 14.091596596962583
        valid: true
        reason: ''
        change: -0.16235926270490053
      markov_506/2:
        fuel_l_per_100km: 13.632235566135165
        valid: true
        reason: ''
        change: -0.28256435071477026
  - step: 18000000
    valid: true
    worst_change: -0.02422915651799462
    mean_change: -0.10375275303984124
    cycles:
      markov_500:
        fuel_l_per_100km: 11.03000728409441
        valid: true
        reason: ''
        change: -0.08692605647491825
      markov_501:
        fuel_l_per_100km: 10.706112672215866
        valid: true
        reason: ''
        change: -0.06555939840957925
      markov_502:
        fuel_l_per_100km: 10.496940404664974
        valid: true
        reason: ''
        change: -0.07349985502862455
      markov_503:
        fuel_l_per_100km: 10.841800005304115
        valid: true
        reason: ''
        change: -0.02422915651799462
      markov_504:
        fuel_l_per_100km: 10.370879720381808
        valid: true
        reason: ''
        change: -0.029508672245151857
      markov_505/2:
        fuel_l_per_100km: 14.071081799389534
        valid: true
        reason: ''
        change: -0.16357871502503385
      markov_506/2:
        fuel_l_per_100km: 13.624576757392823
        valid: true
        reason: ''
        change: -0.28296741757758637
  - step: 19000000
    valid: true
    worst_change: -0.024514820423517825
    mean_change: -0.1039356566095712
    cycles:
      markov_500:
        fuel_l_per_100km: 10.992100570156577
        valid: true
        reason: ''
        change: -0.09006400841727147
      markov_501:
        fuel_l_per_100km: 10.710380953708663
        valid: true
        reason: ''
        change: -0.0651868583805324
      markov_502:
        fuel_l_per_100km: 10.481327836885045
        valid: true
        reason: ''
        change: -0.07487788002960971
      markov_503:
        fuel_l_per_100km: 10.838625990674446
        valid: true
        reason: ''
        change: -0.024514820423517825
      markov_504:
        fuel_l_per_100km: 10.38743621675408
        valid: true
        reason: ''
        change: -0.027959340213490447
      markov_505/2:
        fuel_l_per_100km: 14.076072777832888
        valid: true
        reason: ''
        change: -0.16328203843240308
      markov_506/2:
        fuel_l_per_100km: 13.649331074350703
        valid: true
        reason: ''
        change: -0.2816646503701735
  - step: 20000000
    valid: true
    worst_change: -0.023420064529565576
    mean_change: -0.10282972480976983
    cycles:
      markov_500:
        fuel_l_per_100km: 11.012550538311249
        valid: true
        reason: ''
        change: -0.08837114162335058
      markov_501:
        fuel_l_per_100km: 10.736274141878585
        valid: true
        reason: ''
        change: -0.06292687410132825
      markov_502:
        fuel_l_per_100km: 10.498231549789574
        valid: true
        reason: ''
        change: -0.07338589361710801
      markov_503:
        fuel_l_per_100km: 10.850789834814842
        valid: true
        reason: ''
        change: -0.023420064529565576
      markov_504:
        fuel_l_per_100km: 10.400687507970616
        valid: true
        reason: ''
        change: -0.02671930430969649
      markov_505/2:
        fuel_l_per_100km: 14.073905240110523
        valid: true
        reason: ''
        change: -0.1634108824482946
      markov_506/2:
        fuel_l_per_100km: 13.651055204833785
        valid: true
        reason: ''
        change: -0.28157391303904533
  - step: final
    valid: true
    worst_change: -0.023419637036833474
    mean_change: -0.10283002856789422
    cycles:
      markov_500:
        fuel_l_per_100km: 11.012949387587632
        valid: true
        reason: ''
        change: -0.08833812452079759
      markov_501:
        fuel_l_per_100km: 10.736358279691137
        valid: true
        reason: ''
        change: -0.06291953046591314
      markov_502:
        fuel_l_per_100km: 10.498337866424077
        valid: true
        reason: ''
        change: -0.07337650970394072
      markov_503:
        fuel_l_per_100km: 10.850794584691041
        valid: true
        reason: ''
        change: -0.023419637036833474
      markov_504:
        fuel_l_per_100km: 10.400693322912572
        valid: true
        reason: ''
        change: -0.02671876015617325
      markov_505/2:
        fuel_l_per_100km: 14.073075101343107
        valid: true
        reason: ''
        change: -0.16346022803127458
      markov_506/2:
        fuel_l_per_100km: 13.650988756758705
        valid: true
        reason: ''
        change: -0.28157741006032677
