"""Reinforcement learning on HMVariator-v0 with stable-baselines3: adapter, configs, training, loading."""
