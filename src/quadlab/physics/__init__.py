"""Physics checks of the planned gait beyond the textbook model (issue 11).

Depends on the engine, never the other way; ``mujoco`` is imported only when a replay runs.
"""
