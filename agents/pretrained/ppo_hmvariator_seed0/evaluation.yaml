# What this agent is evaluated with beyond its training (hmv_gym.rl.policy); run.yaml is the training record.
residual:
  crawl_guard_kmh: 50.0
note: >-
  The crawl guard (hmv_gym.rl.residual): while the trace is slower than 50 km/h and the car slower than
  the trace, the throttle is at least the passive driver's. Added after training to the models of
  configs/ppo/experiments/shortfall_cost.yaml (docs/agents.md, items 21 and 24), at the speed chosen on
  the validation cycles (30, 50, 80 and 130 km/h tried; hmv_gym.rl.select.VALIDATION_CYCLES), where it
  took every seed below passive on every cycle: worst change -0.17 / -0.49 / -0.37 % for seeds 0 / 1 / 2,
  against +1.24 / +0.78 / +1.34 % without it.
