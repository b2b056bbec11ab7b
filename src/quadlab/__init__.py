"""quadlab — low-gravity quadruped robot virtual simulation laboratory."""
from typing import Any

from quadlab.engine.result import dumps
from quadlab.engine.explore import explore_layouts, sweep
from quadlab.engine.simulate import simulate

__version__ = "0.1.0"
__all__ = ["simulate", "replay", "dumps", "explore_layouts", "sweep", "__version__"]


def replay(doc: Any, **options: Any) -> dict[str, Any]:
    """The planned gait replayed in MuJoCo (:func:`quadlab.physics.replay.replay`; issue 11).

    Imported on first call, so that ``import quadlab`` loads neither the replay nor ``mujoco``.
    """
    from quadlab.physics.replay import replay as _replay

    return _replay(doc, **options)
