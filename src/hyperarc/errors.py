"""One exception family for everything a user can get wrong.

The CLI prints a `HyperarcError` as one line and exits with status 2; nothing else of the
library's failure modes is meant to reach a user as a traceback.

The library names its own parameters, never command-line flags: a message refers to a
parameter as ``{max_nodes}`` and lists it in `parameters`. ``str(error)`` spells it as the
parameter (``max_nodes``); `describe` takes the caller's spelling, so the CLI prints
``--max-nodes``.

>>> error = LimitExceeded("stopped; raise {max_nodes}", parameters=("max_nodes",))
>>> str(error), error.describe(lambda p: "--" + p.replace("_", "-"))
('stopped; raise max_nodes', 'stopped; raise --max-nodes')
>>> str(InputError(None, "item 2", "empty part name", parameter="replace"))
'replace: item 2: empty part name'
"""

from __future__ import annotations

from collections.abc import Callable, Sequence


def _as_is(parameter: str) -> str:
    return parameter


class HyperarcError(Exception):
    """Base of every error hyperarc reports to a user."""

    def __init__(self, message: str = "", *, parameters: Sequence[str] = ()) -> None:
        self.template = message
        self.parameters = tuple(parameters)
        super().__init__(self.describe())

    def describe(self, spell: Callable[[str], str] = _as_is) -> str:
        """The message with each ``{parameter}`` of `parameters` written as `spell` gives it."""
        text = self.template
        for name in self.parameters:
            text = text.replace("{" + name + "}", spell(name))
        return text


class InputError(HyperarcError):
    """Bad input: names the file (or the parameter), the place in it and what was expected.

    ``str(error)`` is the one line the CLI prints, e.g.
    ``parts.yaml: contacts[2].parts[1]: unknown part 'Q' (expected one of F, P, M)``.
    A value passed to a function rather than read from a file is named by its `parameter`
    (``replace: 'Q' is not a part of the product``; the CLI prints its flag instead).
    """

    def __init__(
        self,
        source: str | None,
        place: str | None,
        message: str,
        *,
        parameter: str | None = None,
    ) -> None:
        self.source = source
        self.place = place
        self.message = message
        self.parameter = parameter
        named = "{" + parameter + "}" if parameter else None
        prefix = [p for p in (source, named, place) if p]
        super().__init__(
            ": ".join([*prefix, message]), parameters=(parameter,) if parameter else ()
        )


class LimitExceeded(HyperarcError):
    """A user-set guard (such as ``max_nodes``) stopped a computation before it finished."""


class MissingTool(HyperarcError):
    """An external program the command needs (such as Graphviz ``dot``) is not installed."""
