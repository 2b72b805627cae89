"""The sensorless-manipulation commands as library calls, each returning a report (seed V).

One call per command of the command line, taking its options as parameters of the same
names (angles in degrees, as there) and returning a report object that owns its JSON
document (``as_dict()``, schema in `hyperarc.schemas`), its text (``text()``) and its
pictures:

* `feeder_design_report` (``hyperarc feeder``) -> `FeederDesignReport`
* `fence_map_report` (``hyperarc configmap``) -> `FenceMapReport`
* `simulate_feeder` (``hyperarc simulate``) -> `SimulationReport`
* `orient_part` (``hyperarc orient``) -> `OrientReport` (or the feeder's report, by fence)
* `peg_map_report` (``hyperarc peg``) -> `PegReport`

This layer joins the mechanics (`hyperarc.manipulation`), the seeded Monte Carlo
(`hyperarc.montecarlo`) and the pictures (`hyperarc.drawing`); the CLI, the HTML feeder
report and batch use its reports.
"""

from __future__ import annotations

from hyperarc.lazy import lazy_exports

_HOMES = {
    "FeederDesignReport": "hyperarc.sensorless.feeder",
    "FenceMapReport": "hyperarc.sensorless.feeder",
    "feeder_design_report": "hyperarc.sensorless.feeder",
    "fence_map_report": "hyperarc.sensorless.feeder",
    "SimulationReport": "hyperarc.sensorless.simulation",
    "simulate_feeder": "hyperarc.sensorless.simulation",
    "OrientReport": "hyperarc.sensorless.orienting",
    "orient_part": "hyperarc.sensorless.orienting",
    "PegReport": "hyperarc.sensorless.peg",
    "peg_map_report": "hyperarc.sensorless.peg",
}

__all__ = sorted(_HOMES)
__getattr__, __dir__ = lazy_exports(__name__, _HOMES, globals())
