# Experiment 8 of docs/agents.md ("What was tried"); the default is configs/ppo/hmvariator.yaml.
# Train: python agents/train_ppo.py --config configs/ppo/experiments/waiver_only.yaml --run runs/waiver_only --seed 0
# Then:  hmv-gym evaluate --agent runs/waiver_only
# Item 5's config, band penalty waived behind the trace at full throttle.
HMVariator-v0:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 2.0e7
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
    net_arch: [64, 64]
    log_std_init: -2.0
  normalize:
    norm_obs: true
    norm_reward: true
  env_kwargs:
    dt: 0.1
    episode_params:
      excuse_full_throttle: true
  # Train/test split as in configs/ppo/hmvariator.yaml (docs/agents.md).
  train_cycles: [wltc_3b, udds]
  micro_trips: true
  time_scales: [1.0]
  eval_cycle: nedc
  # EvalCallback monitors NEDC; the leaderboard uses the final model, not the best one on NEDC, so no
  # test cycle takes part in model selection.
  eval_freq: 1.0e6
  checkpoint_freq: 1.0e6
  # The agent's action corrects the passive driver's (hmv_gym.policies.residual); null for direct control.
  residual:
    throttle_scale: 0.3
    valve_scale: 0.5
  torch_threads: 1
