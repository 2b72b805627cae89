"""The native assembly file written by ``hyperarc import``: YAML a person can edit."""

from __future__ import annotations

import yaml

from hyperarc.cad.model import CadModel


def _flow(value: object) -> str:
    """One value in YAML flow style on one line (scalars quoted only when they need it)."""
    text = yaml.safe_dump([value], default_flow_style=True, width=10_000, sort_keys=False)
    return text.strip()[1:-1]


def native_text(model: CadModel) -> str:
    """The derived model as a commented native file (contacts, free lists, blocking).

    Attachments cannot be seen in geometry (a screw thread, glue), so the file leaves them
    for the user and says so.
    """
    opts = model.options
    directions = opts.directions if isinstance(opts.directions, int) else "vectors"
    lines = [
        f"# Derived by hyperarc import from {model.source}",
        f"# tolerance {opts.tolerance:g} of the model size ({model.length:.4g} file units; "
        f"model diagonal {model.size:.4g}), directions: {directions}",
        "# contacts: parts whose surfaces come within the tolerance, facing each other;",
        "#   free: directions along which the first part can start to leave the second.",
        "# blocking: direction -> part -> the parts it hits translating along it to infinity;",
        "#   only one of each pair of opposite directions is listed, the reader adds the reverse.",
    ]
    if model.open_bodies:
        lines.append(
            "# not watertight (blocking from the outer surface): " + ", ".join(model.open_bodies)
        )
    if model.dropped:
        lines.append(
            f"# left out (smaller than {opts.drop_small:g} of the model): "
            + ", ".join(model.dropped)
        )
    doc = model.document()
    lines.append(f"name: {_flow(doc['name'])}")
    lines.append(f"parts: {_flow(doc['parts'])}")
    if "directions" in doc:
        lines.append("directions:")
        for name, vector in doc["directions"].items():
            lines.append(f"  {_flow(name)}: {_flow([round(v, 6) for v in vector])}")
    lines.append("contacts:")
    for contact in doc["contacts"]:
        lines.append(f"  - {_flow(contact)}")
    if not doc["contacts"]:
        lines[-1] = "contacts: []"
    lines.append("# attachments: not derived from the geometry. Add the fasteners yourself, e.g.")
    lines.append("#   - {parts: [A, B], kind: screw}     (kinds: bolt screw snap ... weld glue)")
    lines.append("attachments: []")
    if doc.get("all_in_contact"):
        lines.append("all_in_contact: true   # every pair counts as touching (stability)")
    lines.append("blocking:")
    for direction, rows in doc["blocking"].items():
        if not rows:
            lines.append(f"  {_flow(direction)}: {{}}")
            continue
        lines.append(f"  {_flow(direction)}:")
        for mover, hits in rows.items():
            lines.append(f"    {_flow(mover)}: {_flow(hits)}")
    return "\n".join(lines) + "\n"
