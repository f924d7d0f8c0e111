# PPO for the regulatory track of the protocol (hmv_gym.protocol.tracks; docs/protocol.md).
# Train: python agents/train_ppo.py --config configs/ppo/regulatory.yaml --run runs/regulatory_seed0 --seed 0
# configs/ppo/hmvariator.yaml with the training reward aligned with the track's score (below), fine-tuned for 4.5 M
# steps from the committed 0.3.0 agent of the same seed; checkpoints chosen by the track's fair score and gates.
HMVariator-v0:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 4.5e6
  learning_rate: lin_1.5e-4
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
  # Every training cycle also in slow traffic, every speed times 0.3, for a third of the draws (item 20: the
  # 0.3.0 default without it was dearer than passive on the slow validation cycles by up to 2.1 %, with it 1.8 %)
  speed_scales: [1.0, 1.0, 0.3]
  synthetic:
    count: 100
    duration_s: 600
    max_grade: 0.03
  eval_cycle: nedc
  # EvalCallback monitors NEDC (TensorBoard only); the model is the one `selection` chooses on validation
  # cycles, so no test cycle takes part in model selection.
  eval_freq: 1.5e6
  checkpoint_freq: 1.5e6
  # The agent's action corrects the passive driver's (hmv_gym.policies.residual); null for direct control.
  # Up to +-0.7 on the throttle and +-0.5 on valve 17 (the full range, 1.0 / 1.0, was worse: the experiment
  # full_residual.yaml in docs/agents.md; +-0.3 on the throttle, experiments/oil_cost.yaml, cannot reach the
  # oracle's pulses and glides on HWFET; +-0.7 without the held-carrier guard, experiments/wide_lug.yaml,
  # stalled one seed).
  # Its guards (hmv_gym.policies.residual): valve 17 no more shut than the passive driver's below 1000 rpm of the
  # engine or of the held carrier, K w8 (a wider throttle residual stalled in launches without the first, and
  # shut the valve over creeping wheels with the engine at 1970 rpm without the second), fully open below
  # 700 rpm (agents without it stalled in steep generated launches, shutting the valve too early), full throttle
  # when 1.5 km/h behind the trace (inside the 2 km/h band the gate counts: at 2.0 km/h the guard fired a step
  # after each dip had been counted; without any, one seed of three was invalid on US06), and the passive controls
  # while the car and the trace stand still (agents without it raced the idling engine at every stop,
  # or shut valve 17 against the held wheels and stalled).
  residual:
    throttle_scale: 0.7
    valve_scale: 0.5
    lug_guard_rpm: 1000
    lug_guard_held_rpm: 1000
    stall_guard_rpm: 700  # 600 was too late in a lugged launch: the engine went 850 -> 690 rpm in 0.2 s
    catch_up_kmh: 1.5  # inside the 2 km/h band (experiments/wide_held.yaml: 2.0)
    crawl_guard_kmh: 50.0  # trained with the crawl guard the 0.3.0 agents were evaluated with (their evaluation.yaml)
    ahead_guard_kmh: 1.0  # inside the band: the brake yields to the throttle since 0.5.0 (hmv_gym.policies.residual)
    # the agent corrects the regulatory rule (hmv_gym.policies.rule_based.VALVE_SCHEDULE), not the passive ramp: the
    # lug guards keep the valve no more shut than the base's at low rpm, where that rule's saving is
    base_launch_opening: 0.03
    base_shut_speed_factor: 1.0
    departure_cost_g_per_s: 0.05  # a departure from passive pays for itself (training reward only)
    hold_at_rest: true
    # fresh_integral_at_rest (the default, true): at rest the residual's passive driver forgets its integral term,
    # so what hold_at_rest passes is the passive driver's own (docs/agents.md item 17); the committed agents were
    # trained and are evaluated with it
  payload_kg: [0.0, 300.0]  # one to four people with luggage on top of the 1500 kg test mass (an assumption)
  selection:
    from_step: 3.0e6
  oil_cost: [105.0, 0.1]  # without it one seed of three ran its oil to 120.2 C on US06 (invalid)
  # The training reward charges what the regulatory track's score charges (hmv_gym.protocol.fair: the fuel the passive
  # car would save driving as much less, on the (ER, DR) line of the training cycles' passive families), in place
  # of the shortfall cost, and the drive-quality indices the track gates
  # (quality_cost: each step's share of the episode's IWR and RMSSE squared).
  shortfall_cost: false
  fair_cost: true
  # IWR +10 % costs 10 % of the fuel, RMSSE 1.3 km/h 1.7 %: the gates are felt before they fail. At 0.2 % per % the
  # seed-0 agent rippled to IWR +8.4 % on markov_502 at every checkpoint, buying 1.8 % of fuel over the rule with it.
  quality_cost: [1.0, 1.0]
  track: regulatory
  # Fine-tuned from the 0.3.0 agent of the same seed (20 M steps on the same training cycles only, configs/ppo/hmvariator.yaml)
  init_from: agents/pretrained/ppo_hmvariator_seed{seed}
  torch_threads: 1
