# PPO on HMVariator-v0 (stable-baselines3), rl-baselines3-zoo style: one mapping per env id.
# Train: python agents/train_ppo.py --config configs/ppo/hmvariator.yaml --run runs/ppo --seed 0
# Numbers: 2e6, 2.0e6 and 2000000 all read as numbers. Unknown keys are an error.
HMVariator-v0:
  policy: MlpPolicy
  n_envs: 32
  n_timesteps: 2.0e6
  learning_rate: lin_3.0e-4
  n_steps: 256
  batch_size: 2048
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.5
  normalize:
    norm_obs: true
    norm_reward: true
  env_kwargs:
    dt: 0.1
  # Train/test split (docs/agents.md): train on WLTC 3b and UDDS, cut into micro-trips between stops;
  # evaluate on HWFET, FTP-75, NEDC, US06 and WLTC 3a, never seen in training.
  train_cycles: [wltc_3b, udds]
  micro_trips: true
  eval_cycle: nedc
  eval_freq: 2.0e5
  checkpoint_freq: 2.0e5
  # The agent's action corrects the passive driver's (hmv_gym.rl.residual); null for direct control.
  residual:
    throttle_scale: 0.5
    valve_scale: 1.0
  torch_threads: 1
