"""Example inputs shipped with the package, so that docstring examples (and a user's first
lines of Python) run without a checkout: `example` gives the path of one.

``satellite.yaml`` is the seed's Solar Max electrical module (Fig. 3: frame F, panel P, box M,
connectors A and B); ``rectangle.yaml`` a 40 x 20 planar part for the manipulation side. They
are copies of ``examples/satellite.yaml`` and ``examples/parts/rectangle.yaml`` in the source
tree (a test keeps them equal).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from hyperarc.errors import InputError, check_type

#: The bundled example files, by name.
EXAMPLES = ("rectangle.yaml", "satellite.yaml")


def example(name: str) -> Path:
    """The path of the bundled example file `name`.

    Parameters
    ----------
    name : str
        One of `EXAMPLES`: ``"satellite.yaml"`` (an assembly, seed Fig. 3) or
        ``"rectangle.yaml"`` (a planar part).

    Returns
    -------
    Path
        The file inside the installed package (read it, never write beside it).

    Raises
    ------
    TypeError
        `name` is not a string.
    InputError
        `name` is not a bundled example.

    Examples
    --------
    >>> import hyperarc
    >>> hyperarc.load(hyperarc.example("satellite.yaml")).parts
    ('F', 'P', 'M', 'A', 'B')
    >>> hyperarc.load(hyperarc.example("rectangle.yaml")).name
    'rectangle'
    """
    check_type(name, str, "name")
    if name not in EXAMPLES:
        raise InputError(
            None, None, f"no example '{name}' (expected one of {', '.join(EXAMPLES)})",
            parameter="name",
        )
    return Path(str(resources.files("hyperarc.examples").joinpath(name)))


__all__ = ["EXAMPLES", "example"]
