"""Self-contained HTML reports: a product's plans on an explorable AND/OR graph, a part's
feeder design (`hyperarc report`).

`build_report(path, ...)` is the command as one call: it reads the product or part file and
returns its report object (`AssemblyReport` / `hyperarc.report.feeder.FeederReport`, built by
`assembly_report` / `feeder_report`), whose ``html()`` is one page with everything inlined
(`render_assembly_report` / `render_feeder_report`).
"""

from hyperarc.report.assembly import (
    AssemblyReport,
    Picture,
    PlanView,
    RepairView,
    assembly_report,
)
from hyperarc.report.build import REPORT_SCHEMA, build_report, check_report_path
from hyperarc.report.html import picture_from_bytes, render_assembly_report, render_feeder_report

__all__ = [
    "REPORT_SCHEMA",
    "AssemblyReport",
    "Picture",
    "PlanView",
    "RepairView",
    "assembly_report",
    "build_report",
    "check_report_path",
    "picture_from_bytes",
    "render_assembly_report",
    "render_feeder_report",
]
