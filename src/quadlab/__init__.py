"""quadlab — low-gravity quadruped robot virtual simulation laboratory."""
from quadlab.engine.result import dumps
from quadlab.engine.explore import explore_layouts, sweep
from quadlab.engine.simulate import simulate

__version__ = "0.1.0"
__all__ = ["simulate", "dumps", "explore_layouts", "sweep", "__version__"]
