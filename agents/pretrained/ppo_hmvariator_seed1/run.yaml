env_id: HMVariator-v0
package_version: 0.2.0
results_hash: 706bc50e03f5104f
algorithm: PPO (stable-baselines3)
seed: 1
command: python agents/train_ppo.py --config configs/ppo/experiments/mid_lug.yaml
  --run /work/runs/mid_lug_seed1 --seed 1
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
  - markov_train_1010000
  - markov_train_1010001
  - markov_train_1010002
  - markov_train_1010003
  - markov_train_1010004
  - markov_train_1010005
  - markov_train_1010006
  - markov_train_1010007
  - markov_train_1010008
  - markov_train_1010009
  - markov_train_1010010
  - markov_train_1010011
  - markov_train_1010012
  - markov_train_1010013
  - markov_train_1010014
  - markov_train_1010015
  - markov_train_1010016
  - markov_train_1010017
  - markov_train_1010018
  - markov_train_1010019
  - markov_train_1010020
  - markov_train_1010021
  - markov_train_1010022
  - markov_train_1010023
  - markov_train_1010024
  - markov_train_1010025
  - markov_train_1010026
  - markov_train_1010027
  - markov_train_1010028
  - markov_train_1010029
  - markov_train_1010030
  - markov_train_1010031
  - markov_train_1010032
  - markov_train_1010033
  - markov_train_1010034
  - markov_train_1010035
  - markov_train_1010036
  - markov_train_1010037
  - markov_train_1010038
  - markov_train_1010039
  - markov_train_1010040
  - markov_train_1010041
  - markov_train_1010042
  - markov_train_1010043
  - markov_train_1010044
  - markov_train_1010045
  - markov_train_1010046
  - markov_train_1010047
  - markov_train_1010048
  - markov_train_1010049
  - markov_train_1010050
  - markov_train_1010051
  - markov_train_1010052
  - markov_train_1010053
  - markov_train_1010054
  - markov_train_1010055
  - markov_train_1010056
  - markov_train_1010057
  - markov_train_1010058
  - markov_train_1010059
  - markov_train_1010060
  - markov_train_1010061
  - markov_train_1010062
  - markov_train_1010063
  - markov_train_1010064
  - markov_train_1010065
  - markov_train_1010066
  - markov_train_1010067
  - markov_train_1010068
  - markov_train_1010069
  - markov_train_1010070
  - markov_train_1010071
  - markov_train_1010072
  - markov_train_1010073
  - markov_train_1010074
  - markov_train_1010075
  - markov_train_1010076
  - markov_train_1010077
  - markov_train_1010078
  - markov_train_1010079
  - markov_train_1010080
  - markov_train_1010081
  - markov_train_1010082
  - markov_train_1010083
  - markov_train_1010084
  - markov_train_1010085
  - markov_train_1010086
  - markov_train_1010087
  - markov_train_1010088
  - markov_train_1010089
  - markov_train_1010090
  - markov_train_1010091
  - markov_train_1010092
  - markov_train_1010093
  - markov_train_1010094
  - markov_train_1010095
  - markov_train_1010096
  - markov_train_1010097
  - markov_train_1010098
  - markov_train_1010099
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
wall_time_s: 2490.57452750206
env_time_s: 237.47902665357105
env_share_of_wall_time: 0.09535110233852444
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
    worst_change: -0.008584727490293154
    mean_change: -0.09446263705138565
    cycles:
      markov_500:
        fuel_l_per_100km: 11.164293711534592
        valid: true
        reason: ''
        change: -0.07580970498877615
      markov_501:
        fuel_l_per_100km: 10.789401615328424
        valid: true
        reason: ''
        change: -0.05828985319828073
      markov_502:
        fuel_l_per_100km: 10.703556093786219
        valid: true
        reason: ''
        change: -0.055263163331382925
      markov_503:
        fuel_l_per_100km: 10.808862309685793
        valid: true
        reason: ''
        change: -0.02719357598894223
      markov_504:
        fuel_l_per_100km: 10.594477508556345
        valid: true
        reason: ''
        change: -0.008584727490293154
      markov_505/2:
        fuel_l_per_100km: 14.132609332847407
        valid: true
        reason: ''
        change: -0.1599213602224765
      markov_506/2:
        fuel_l_per_100km: 13.75362135344838
        valid: true
        reason: ''
        change: -0.2761760741395478
  - step: 11000000
    valid: true
    worst_change: -0.00450663940405982
    mean_change: -0.09136904595979209
    cycles:
      markov_500:
        fuel_l_per_100km: 11.208092275270518
        valid: true
        reason: ''
        change: -0.07218402041023864
      markov_501:
        fuel_l_per_100km: 10.80382738112452
        valid: true
        reason: ''
        change: -0.05703075741985786
      markov_502:
        fuel_l_per_100km: 10.726001452367292
        valid: true
        reason: ''
        change: -0.053282050056694175
      markov_503:
        fuel_l_per_100km: 10.85377344982825
        valid: true
        reason: ''
        change: -0.023151536744803525
      markov_504:
        fuel_l_per_100km: 10.638056837729012
        valid: true
        reason: ''
        change: -0.00450663940405982
      markov_505/2:
        fuel_l_per_100km: 14.222353076345069
        valid: true
        reason: ''
        change: -0.1545867613391103
      markov_506/2:
        fuel_l_per_100km: 13.778978973992086
        valid: true
        reason: ''
        change: -0.27484155634378027
  - step: 12000000
    valid: true
    worst_change: -0.004885162141990418
    mean_change: -0.09235596776285297
    cycles:
      markov_500:
        fuel_l_per_100km: 11.177721788725515
        valid: true
        reason: ''
        change: -0.07469811665715675
      markov_501:
        fuel_l_per_100km: 10.796492934556774
        valid: true
        reason: ''
        change: -0.05767091551205539
      markov_502:
        fuel_l_per_100km: 10.72451673247421
        valid: true
        reason: ''
        change: -0.053413097118328534
      markov_503:
        fuel_l_per_100km: 10.844059772792026
        valid: true
        reason: ''
        change: -0.024025775600926225
      markov_504:
        fuel_l_per_100km: 10.634011862081895
        valid: true
        reason: ''
        change: -0.004885162141990418
      markov_505/2:
        fuel_l_per_100km: 14.195003957299718
        valid: true
        reason: ''
        change: -0.15621246330154492
      markov_506/2:
        fuel_l_per_100km: 13.76482891374414
        valid: true
        reason: ''
        change: -0.2755862440079686
  - step: 13000000
    valid: true
    worst_change: 4.9117151399435954e-05
    mean_change: -0.09055779971222877
    cycles:
      markov_500:
        fuel_l_per_100km: 11.159396226625397
        valid: true
        reason: ''
        change: -0.07621512320330814
      markov_501:
        fuel_l_per_100km: 10.78458275401263
        valid: true
        reason: ''
        change: -0.058710448404475146
      markov_502:
        fuel_l_per_100km: 10.744629595760037
        valid: true
        reason: ''
        change: -0.05163785880776073
      markov_503:
        fuel_l_per_100km: 10.87723952383958
        valid: true
        reason: ''
        change: -0.021039570943917618
      markov_504:
        fuel_l_per_100km: 10.686740635224979
        valid: true
        reason: ''
        change: 4.9117151399435954e-05
      markov_505/2:
        fuel_l_per_100km: 14.295551637098013
        valid: true
        reason: ''
        change: -0.1502356506628898
      markov_506/2:
        fuel_l_per_100km: 13.754780644409701
        valid: true
        reason: ''
        change: -0.2761150631146494
  - step: 14000000
    valid: true
    worst_change: 0.007482593891847467
    mean_change: -0.08531327592901523
    cycles:
      markov_500:
        fuel_l_per_100km: 11.131859411899846
        valid: true
        reason: ''
        change: -0.0784946455432286
      markov_501:
        fuel_l_per_100km: 10.774522161082404
        valid: true
        reason: ''
        change: -0.05958854737446584
      markov_502:
        fuel_l_per_100km: 10.796494944629215
        valid: true
        reason: ''
        change: -0.047060024563324254
      markov_503:
        fuel_l_per_100km: 10.916383894162916
        valid: true
        reason: ''
        change: -0.017516545687107143
      markov_504:
        fuel_l_per_100km: 10.766176371511039
        valid: true
        reason: ''
        change: 0.007482593891847467
      markov_505/2:
        fuel_l_per_100km: 14.587032087311693
        valid: true
        reason: ''
        change: -0.1329093031802545
      markov_506/2:
        fuel_l_per_100km: 13.887953482616123
        valid: true
        reason: ''
        change: -0.2691064590465737
  - step: 15000000
    valid: true
    worst_change: 0.00593908869109816
    mean_change: -0.08784377939064061
    cycles:
      markov_500:
        fuel_l_per_100km: 11.138311512322135
        valid: true
        reason: ''
        change: -0.07796053485546017
      markov_501:
        fuel_l_per_100km: 10.755395782850966
        valid: true
        reason: ''
        change: -0.06125791747433529
      markov_502:
        fuel_l_per_100km: 10.740046882106153
        valid: true
        reason: ''
        change: -0.05204234665860141
      markov_503:
        fuel_l_per_100km: 10.90233315696381
        valid: true
        reason: ''
        change: -0.018781123495368535
      markov_504:
        fuel_l_per_100km: 10.749682141911082
        valid: true
        reason: ''
        change: 0.00593908869109816
      markov_505/2:
        fuel_l_per_100km: 14.512951443077657
        valid: true
        reason: ''
        change: -0.13731284716680814
      markov_506/2:
        fuel_l_per_100km: 13.804645627945273
        valid: true
        reason: ''
        change: -0.27349077477500894
  - step: 16000000
    valid: true
    worst_change: 0.011644288309469175
    mean_change: -0.08489594652704402
    cycles:
      markov_500:
        fuel_l_per_100km: 11.135412698321568
        valid: true
        reason: ''
        change: -0.07820050129091838
      markov_501:
        fuel_l_per_100km: 10.767831053349566
        valid: true
        reason: ''
        change: -0.06017255418689227
      markov_502:
        fuel_l_per_100km: 10.738104057360912
        valid: true
        reason: ''
        change: -0.05221382780822481
      markov_503:
        fuel_l_per_100km: 10.916852792643546
        valid: true
        reason: ''
        change: -0.01747434444139817
      markov_504:
        fuel_l_per_100km: 10.810649135979721
        valid: true
        reason: ''
        change: 0.011644288309469175
      markov_505/2:
        fuel_l_per_100km: 14.700413562634633
        valid: true
        reason: ''
        change: -0.12616961673439187
      markov_506/2:
        fuel_l_per_100km: 13.838956439225315
        valid: true
        reason: ''
        change: -0.2716850695369518
  - step: 17000000
    valid: true
    worst_change: 0.015282491212933236
    mean_change: -0.07871559547040052
    cycles:
      markov_500:
        fuel_l_per_100km: 11.140694231352459
        valid: true
        reason: ''
        change: -0.07776329122675762
      markov_501:
        fuel_l_per_100km: 10.792989402790361
        valid: true
        reason: ''
        change: -0.05797670739298655
      markov_502:
        fuel_l_per_100km: 10.757476804061413
        valid: true
        reason: ''
        change: -0.050503915020825185
      markov_503:
        fuel_l_per_100km: 10.951270044191817
        valid: true
        reason: ''
        change: -0.01437676372997021
      markov_504:
        fuel_l_per_100km: 10.84952775718024
        valid: true
        reason: ''
        change: 0.015282491212933236
      markov_505/2:
        fuel_l_per_100km: 15.053719725926976
        valid: true
        reason: ''
        change: -0.10516818988579102
      markov_506/2:
        fuel_l_per_100km: 14.051434643091454
        valid: true
        reason: ''
        change: -0.2605027922494063
  - step: 18000000
    valid: true
    worst_change: 0.014119121425155035
    mean_change: -0.0791038200457477
    cycles:
      markov_500:
        fuel_l_per_100km: 11.152657951783846
        valid: true
        reason: ''
        change: -0.07677292366741151
      markov_501:
        fuel_l_per_100km: 10.814031219416412
        valid: true
        reason: ''
        change: -0.05614015584635201
      markov_502:
        fuel_l_per_100km: 10.744157431293324
        valid: true
        reason: ''
        change: -0.05167953385115387
      markov_503:
        fuel_l_per_100km: 10.944216048178552
        valid: true
        reason: ''
        change: -0.015011629124684678
      markov_504:
        fuel_l_per_100km: 10.837095736620833
        valid: true
        reason: ''
        change: 0.014119121425155035
      markov_505/2:
        fuel_l_per_100km: 15.08321357130751
        valid: true
        reason: ''
        change: -0.10341499987497682
      markov_506/2:
        fuel_l_per_100km: 13.969276152554682
        valid: true
        reason: ''
        change: -0.2648266193808101
  - step: 19000000
    valid: true
    worst_change: 0.01216313279539083
    mean_change: -0.07918037183759895
    cycles:
      markov_500:
        fuel_l_per_100km: 11.139900477687906
        valid: true
        reason: ''
        change: -0.07782899887046202
      markov_501:
        fuel_l_per_100km: 10.805659890445867
        valid: true
        reason: ''
        change: -0.05687081410849115
      markov_502:
        fuel_l_per_100km: 10.721880034137884
        valid: true
        reason: ''
        change: -0.05364582220741887
      markov_503:
        fuel_l_per_100km: 10.9506498236376
        valid: true
        reason: ''
        change: -0.014432584085726452
      markov_504:
        fuel_l_per_100km: 10.816193620101517
        valid: true
        reason: ''
        change: 0.01216313279539083
      markov_505/2:
        fuel_l_per_100km: 15.073043912571608
        valid: true
        reason: ''
        change: -0.10401951054081704
      markov_506/2:
        fuel_l_per_100km: 14.068056753154838
        valid: true
        reason: ''
        change: -0.2596280058456679
  - step: 20000000
    valid: true
    worst_change: 0.00845530631027902
    mean_change: -0.08375706339020458
    cycles:
      markov_500:
        fuel_l_per_100km: 11.164445784042497
        valid: true
        reason: ''
        change: -0.0757971162895198
      markov_501:
        fuel_l_per_100km: 10.805102708438683
        valid: true
        reason: ''
        change: -0.056919445531111945
      markov_502:
        fuel_l_per_100km: 10.734388085126623
        valid: true
        reason: ''
        change: -0.052541813743273824
      markov_503:
        fuel_l_per_100km: 10.907923664574177
        valid: true
        reason: ''
        change: -0.018277973250594437
      markov_504:
        fuel_l_per_100km: 10.776570986285613
        valid: true
        reason: ''
        change: 0.00845530631027902
      markov_505/2:
        fuel_l_per_100km: 14.773285695408202
        valid: true
        reason: ''
        change: -0.12183790977665254
      markov_506/2:
        fuel_l_per_100km: 13.882746500934077
        valid: true
        reason: ''
        change: -0.26938049145055853
  - step: final
    valid: true
    worst_change: 0.008373914518557068
    mean_change: -0.08369760382866243
    cycles:
      markov_500:
        fuel_l_per_100km: 11.164391785214168
        valid: true
        reason: ''
        change: -0.07580158636119416
      markov_501:
        fuel_l_per_100km: 10.804800240877647
        valid: true
        reason: ''
        change: -0.056945845213083324
      markov_502:
        fuel_l_per_100km: 10.739760732455935
        valid: true
        reason: ''
        change: -0.05206760332218063
      markov_503:
        fuel_l_per_100km: 10.907901310473381
        valid: true
        reason: ''
        change: -0.01827998513789897
      markov_504:
        fuel_l_per_100km: 10.77570121603828
        valid: true
        reason: ''
        change: 0.008373914518557068
      markov_505/2:
        fuel_l_per_100km: 14.774036956298696
        valid: true
        reason: ''
        change: -0.12179325289750587
      markov_506/2:
        fuel_l_per_100km: 13.88296735465953
        valid: true
        reason: ''
        change: -0.2693688683873311
