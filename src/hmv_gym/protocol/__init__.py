"""The evaluation protocol: what a result is measured on and by, and the leaderboard that ranks results.

* :mod:`.gate`: the feasibility gate (which episodes count);
* :mod:`.cycle_sets`: the training, validation and protocol cycles;
* :mod:`.evaluation`: drive a policy over a cycle and keep what happened (``run_episode``,
  ``passive_drives``);
* :mod:`.drivetrains`: the variator against the reference drivetrains under the passive driver;
* :mod:`.versioning`: what makes two results comparable (package version, results hash, commit);
* :mod:`.leaderboard`: the generated fuel-use leaderboard.
"""
