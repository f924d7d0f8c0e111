# An experiment of docs/agents.md ("What was tried"); the default is configs/ppo/hmvariator.yaml.
# Train: python agents/train_ppo.py --config configs/ppo/experiments/wide_throttle.yaml --run runs/wide_throttle --seed 0
# Then:  hmv-gym evaluate --agent runs/wide_throttle
# experiments/oil_cost.yaml (the default then) with a wider throttle residual, +-0.7 against +-0.3: the oracle's HWFET replay pulses at
# 0.7-0.8 throttle and glides at 0 where the passive driver cruises at 0.23-0.42 (median 0.32), out of
# reach of +-0.3; every guard, cost and the selection as there.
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
      excuse_full_throttle: true  # the env's default, spelled out: no band penalty behind at full throttle
  # Train/test split (docs/agents.md): train on WLTC 3b and UDDS, cut into micro-trips between stops,
  # each also driven twice as fast (time_scales: accelerations doubled, so the agent meets a car that
  # cannot follow), and on 100 synthetic 600 s cycles from a Markov chain fitted on those two, with
  # road grades up to 3 % (hmv_gym.synthetic; its seeds depend on the training seed and never meet the
  # markov_<N> evaluation cycles); evaluate on HWFET, FTP-75, NEDC, US06 and WLTC 3a and on the
  # generated markov_1 to markov_5, none seen in training.
  train_cycles: [wltc_3b, udds]
  micro_trips: true
  time_scales: [1.0, 2.0]
  synthetic:
    count: 100
    duration_s: 600
    max_grade: 0.03
  eval_cycle: nedc
  # EvalCallback monitors NEDC (TensorBoard only); the model is the one `selection` chooses on validation
  # cycles, so no test cycle takes part in model selection.
  eval_freq: 1.0e6
  checkpoint_freq: 1.0e6
  # The agent's action corrects the passive driver's (hmv_gym.policies.residual); null for direct control.
  # Up to +-0.3 on the throttle and +-0.5 on valve 17 (the full range, 1.0 / 1.0, was worse: the
  # experiment full_residual.yaml in docs/agents.md).
  # Its guards (hmv_gym.policies.residual): valve 17 fully open below 700 rpm (agents without it stalled in
  # steep generated launches, shutting the valve too early), full throttle when 2 km/h behind the trace
  # (what the gate excuses; without it one seed of three was invalid on US06), and the passive controls
  # while the car and the trace stand still (agents without it raced the idling engine at every stop,
  # or shut valve 17 against the held wheels and stalled).
  residual:
    throttle_scale: 0.7  # the experiment: 0.3 in experiments/oil_cost.yaml
    valve_scale: 0.5
    stall_guard_rpm: 700  # 600 was too late in a lugged launch: the engine went 850 -> 690 rpm in 0.2 s
    catch_up_kmh: 2.0
    departure_cost_g_per_s: 0.05  # a departure from passive pays for itself (training reward only)
    hold_at_rest: true
  payload_kg: [0.0, 300.0]  # one to four people with luggage on top of the 1500 kg test mass (an assumption)
  selection:
    from_step: 1.0e7
  oil_cost: [105.0, 0.1]  # without it one seed of three ran its oil to 120.2 C on US06 (invalid)
  torch_threads: 1
