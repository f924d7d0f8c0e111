"""hmv_gym: a physical model and RL benchmark of a hydro-mechanical differential variator."""

__version__ = "0.1.0"
