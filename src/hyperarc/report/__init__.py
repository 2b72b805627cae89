"""Self-contained HTML reports: a product's plans on an explorable AND/OR graph, a part's
feeder design (`hyperarc report`).

`assembly_report` / `feeder_report` build plain report objects; `render_assembly_report` /
`render_feeder_report` turn them into one HTML page with everything inlined.
"""

from hyperarc.report.assembly import (
    AssemblyReport,
    Picture,
    PlanView,
    RepairView,
    assembly_report,
)
from hyperarc.report.html import picture_from_bytes, render_assembly_report, render_feeder_report

__all__ = [
    "AssemblyReport",
    "Picture",
    "PlanView",
    "RepairView",
    "assembly_report",
    "picture_from_bytes",
    "render_assembly_report",
    "render_feeder_report",
]
