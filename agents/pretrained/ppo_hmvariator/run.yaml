env_id: HMVariator-v0
algorithm: PPO (stable-baselines3)
seed: 0
command: python agents/train_ppo.py --config configs/ppo/hmvariator.yaml --run runs/ppo_seed0
  --seed 0 --no-progress
commit: c6eb9099f07e1b4c586ee5598bd0ab1c8d1f3c17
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
  eval_cycle: nedc
  eval_freq: 1000000
  checkpoint_freq: 1000000
  residual:
    throttle_scale: 0.3
    valve_scale: 0.5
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
  params:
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
      fuel_map_csv: null
      curves_csv: null
    variator:
      i14: 1.6
      v_gh_m3: 0.0001
      v_gm_m3: 0.0001
      i78: 1.25
      carrier_inertia_kg_m2: 0.06
      output_inertia_kg_m2: 0.02
      pump_torque_loss: 0.03
      motor_torque_loss: 0.03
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
      exchanger_ua_w_k: 60.0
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
wall_time_s: 1281.7432296276093
env_time_s: 262.2287362201887
env_share_of_wall_time: 0.2045875727359022
