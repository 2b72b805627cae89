"""The assembly model of seed section II: parts, contacts, attachments, directional blocking.

Subassemblies are bitmasks over part indices inside the library (bit k = part k, in file
order) and frozen sets of names at the edges. Blocking is kept per direction as one bitmask
per part: ``hits[d][i]`` holds the parts that part i hits when it translates along direction d
to infinity. Two sources are kept apart because the seed's separability test has two stages:
*local* constraints come from contacts (the ``free`` directions of a contact), *global* ones
from declared blocking. Both are completed so that "i hits j along d" implies "j hits i
along -d".
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Literal, get_args, overload

import numpy as np

from hyperarc.errors import ParameterError, ParameterTypeError, check_integer, check_type, excerpt
from hyperarc.model.directions import AXES, DirectionSet
from hyperarc.model.masks import any_bits, mask_constant
from hyperarc.model.names import check_name, check_part_name

StabilityMode = Literal["contacts", "attachments", "gravity", "none"]
"""How a subassembly counts as stable: connected through contacts, through attachments,
standing under gravity (`Assembly.gravity`; `hyperarc.feasibility.GravityCheck`), or always
(seed precondition 2; `hyperarc.feasibility.StabilityCheck`)."""
STABILITY_MODES: tuple[StabilityMode, ...] = get_args(StabilityMode)

# Kinds of fastener that cannot be undone without destroying the joint.
PERMANENT_KINDS = frozenset({"weld", "glue", "rivet", "solder", "press-fit-permanent"})
RELEASABLE_KINDS = frozenset(
    {"bolt", "screw", "snap", "connector", "clip", "pin", "nut", "clamp", "thread"}
)
# A threaded joint between two parts (a nut on its bolt, a screw in a tapped hole): it is
# released by unscrewing, which turns one of its two parts alone about the thread's axis.
THREADED_KINDS = frozenset({"thread"})


@dataclass(frozen=True)
class Contact:
    """Parts `first` and `second` touch (an edge of the liaison graph).

    `free`, when given, lists the directions along which `first` can leave `second`; along
    every other direction `first` is blocked by `second` (a local constraint).
    `clearance`, when given, is the gap of the fit (file units, > 0): how far the mating may
    be off and still go in (the positional-entropy cost, `hyperarc.plans.costs`).

    Parameters
    ----------
    first, second : int
        Indices of the two parts.
    free : frozenset of int, optional
        Indices of the directions along which `first` can leave `second` (None: unknown).
    clearance : float, optional
        The fit's gap (file units, > 0).

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> contact = satellite.contacts[0]  # the panel lifts off the frame
    >>> satellite.parts[contact.first], satellite.parts[contact.second]
    ('P', 'F')
    >>> [satellite.directions.names[d] for d in contact.free]
    ['+z']
    """

    first: int
    second: int
    free: frozenset[int] | None = None
    clearance: float | None = None

    def __post_init__(self) -> None:
        check_integer(self.first, "first", low=0)
        check_integer(self.second, "second", low=0)
        if self.first == self.second:
            raise ParameterError("second", f"part {self.first} cannot touch itself")
        if self.clearance is not None and not (
            isinstance(self.clearance, int | float)
            and not isinstance(self.clearance, bool)
            and math.isfinite(self.clearance)
            and self.clearance > 0
        ):
            raise ParameterError(
                "clearance", f"expected a finite number > 0, got {self.clearance!r}"
            )


@dataclass(frozen=True)
class Attachment:
    """A fastener joining `parts`; a split that separates them must release it.

    A threaded attachment (kind ``thread``) joins exactly two parts, ``parts[0]`` screwed on
    ``parts[1]`` (a nut on its bolt); `axis`, when known, is the index of the direction along
    which ``parts[0]`` leaves ``parts[1]`` by unscrewing. Releasing it is an unscrew
    operation (`hyperarc.feasibility.ThreadCheck`).

    Parameters
    ----------
    parts : tuple of int
        Indices of the parts it joins.
    kind : str, optional
        ``bolt``, ``screw``, ``glue``, ``weld``, ``thread``, ...
    releasable : bool, optional
        Whether disassembly may undo it (glue and welds may not).
    name : str, optional
        Its name in plans and reports.
    axis : int, optional
        For a thread: the direction along which ``parts[0]`` unscrews.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> bolts = satellite.attachments[0]
    >>> bolts.name, [satellite.parts[p] for p in bolts.parts], bolts.releasable
    ('panel bolts', ['P', 'F'], True)
    """

    parts: tuple[int, ...]
    kind: str
    releasable: bool
    name: str = ""
    axis: int | None = None

    def __post_init__(self) -> None:
        if len(self.parts) < 2:
            raise ParameterError("parts", f"expected at least two parts, got {len(self.parts)}")
        if self.threaded and (len(self.parts) != 2 or not self.releasable):
            raise ParameterError("parts", "a threaded attachment joins two parts, releasably")
        if self.axis is not None:
            check_integer(self.axis, "axis", low=0)
            if not self.threaded:
                raise ParameterError(
                    "axis", f"only a threaded attachment has an axis, not {self.kind!r}"
                )
        for p in self.parts:
            check_integer(p, "parts", low=0)
        if len(set(self.parts)) != len(self.parts):
            raise ParameterError("parts", "a part is listed twice")
        check_name(self.kind, "kind")
        check_name(self.name, "name", allow_empty=True)

    @property
    def threaded(self) -> bool:
        """Whether it is released by unscrewing (`THREADED_KINDS`)."""
        return self.kind.lower() in THREADED_KINDS

    @property
    def mask(self) -> int:
        m = 0
        for p in self.parts:
            m |= 1 << p
        return m


@dataclass(frozen=True)
class PartGroup:
    """Parts that plan as one (`members`, part names of the file), under the part `name`.

    A group is declared (``groups:`` in the file, ``--group`` on import) or found by the
    import (parts trapped inside others); `reason` says which, for the outputs.

    Parameters
    ----------
    name : str
        The group's part name in the plans.
    members : tuple of str
        The parts of the file it stands for.
    reason : str, optional
        ``declared`` or why the import grouped them.

    Examples
    --------
    >>> PartGroup("connectors", ("A", "B")).reason
    'declared'
    """

    name: str
    members: tuple[str, ...]
    reason: str = "declared"

    def __post_init__(self) -> None:
        check_part_name(self.name, "groups")
        if len(self.members) < 2:
            raise ParameterError("groups", f"group {self.name!r} needs at least two parts")
        for member in self.members:
            check_part_name(member, "groups")
        check_name(self.reason, "groups")


def mask_of(indices: Iterable[int]) -> int:
    """Bitmask of part indices.

    Parameters
    ----------
    indices : iterable of int
        Part indices.

    Returns
    -------
    int
        The mask with those bits set.

    Examples
    --------
    >>> mask_of([0, 2])
    5
    """
    m = 0
    try:
        iterator = iter(indices)
    except TypeError:
        raise ParameterTypeError(
            "indices", f"expected an iterable of int, got {type(indices).__name__}"
        ) from None
    for i in iterator:
        m |= 1 << i
    return m


def bits(mask: int) -> Iterator[int]:
    """Indices of the set bits of `mask`, lowest first.

    Parameters
    ----------
    mask : int
        A part mask.

    Returns
    -------
    Iterator[int]
        The part indices in it.

    Examples
    --------
    >>> list(bits(0b10110))
    [1, 2, 4]
    """
    check_type(mask, int, "mask")
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


def popcount(mask: int) -> int:
    """The number of set bits of `mask`.

    Parameters
    ----------
    mask : int
        A part mask.

    Returns
    -------
    int
        How many parts it holds.

    Examples
    --------
    >>> popcount(0b10110)
    3
    """
    try:
        return mask.bit_count()
    except AttributeError:  # a check that costs nothing on the planners' hot path
        raise ParameterTypeError("mask", f"expected int, got {type(mask).__name__}") from None


@overload
def cuts(attachment: int, first: int, second: int) -> bool: ...
@overload
def cuts(attachment: int | np.uint64, first: np.ndarray, second: np.ndarray) -> np.ndarray: ...
def cuts(attachment: Any, first: Any, second: Any) -> Any:
    """Whether splitting ``first | second`` releases the attachment with mask `attachment`.

    It joins parts on both sides and all its parts are in the parent (a split of a smaller
    subassembly finds it released already). The operators work alike on Python integers and
    on mask arrays, so the scalar and the vectorised checks are this one expression.

    Parameters
    ----------
    attachment : int
        The attachment's part mask.
    first, second : int or numpy.ndarray
        The two sides of the split (part masks, or arrays of them).

    Returns
    -------
    bool or numpy.ndarray
        Whether each split releases it.

    Examples
    --------
    >>> cuts(0b011, 0b001, 0b110), cuts(0b011, 0b010, 0b100), cuts(0b101, 0b001, 0b010)
    (True, False, False)
    """
    parent = first | second
    return (
        ((attachment & first) != 0) & ((attachment & second) != 0) & ((attachment & ~parent) == 0)
    )


@overload
def joins(attachment: int, first: int, second: int) -> bool: ...
@overload
def joins(attachment: int | np.uint64, first: np.ndarray, second: np.ndarray) -> np.ndarray: ...
def joins(attachment, first, second):  # type: ignore[no-untyped-def]
    """Whether the split ``first | second`` separates parts of the attachment (mask).

    The rule for permanent attachments: every such split, read as assembly, makes (part of)
    the joint, and none can be undone. Works on integers and on mask arrays alike.

    Parameters
    ----------
    attachment : int
        The attachment's part mask.
    first, second : int or numpy.ndarray
        The two sides of the split (part masks, or arrays of them).

    Returns
    -------
    bool or numpy.ndarray
        Whether each split separates its parts.

    Examples
    --------
    >>> joins(0b011, 0b001, 0b110), joins(0b101, 0b001, 0b010)
    (True, False)
    """
    return ((attachment & first) != 0) & ((attachment & second) != 0)


def _split_rule(attachment: Attachment, first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """`cuts` (releasable) or `joins` (permanent) on mask arrays, flat or rows of words: the
    tests "meets a side" and "lies in the parent" hold per mask, not per word."""
    m = mask_constant(attachment.mask, first)
    both = any_bits(first & m) & any_bits(second & m)
    if not attachment.releasable:
        return both
    return both & ~any_bits(m & ~(first | second))


@dataclass(frozen=True)
class Assembly:
    """A product: parts, contacts, attachments and directional blocking.

    Read one from a file with `hyperarc.readwrite.read_assembly` (or `hyperarc.load_assembly`
    for any input kind), or build one from a parsed document with
    `hyperarc.readwrite.assembly_file.assembly_from_document`; this constructor takes
    already-resolved part indices.

    Parameters
    ----------
    parts : tuple of str
        Part names; a part's index is its place here.
    contacts : tuple of Contact
        The liaison graph, with each contact's local freedom.
    attachments : tuple of Attachment
        Fasteners, glue and other joints.
    directions : DirectionSet, optional
        The directions of motion (default: the six axis directions).
    declared_hits, contact_hits : tuple of tuple of int, optional
        Per direction and part, the mask of parts it hits (global blocking; filled by the
        readers).
    stability : {"none", "contacts", "gravity"}, optional
        Which subassemblies may stand.
    unstable : frozenset of int, optional
        Part masks declared unstable.
    name : str, optional
        The product's name.
    all_in_contact : bool, optional
        Every pair of parts touches (APLAN's convention).
    gravity : int, optional
        Index of the direction of gravity.
    groups : tuple of PartGroup, optional
        Parts that move as one.

    Examples
    --------
    >>> import hyperarc
    >>> satellite = hyperarc.load(hyperarc.example("satellite.yaml"))
    >>> satellite.parts, satellite.n_parts
    (('F', 'P', 'M', 'A', 'B'), 5)
    >>> from hyperarc.model import Contact
    >>> pair = Assembly(("A", "B"), (Contact(0, 1),))
    >>> pair.n_parts, pair.product
    (2, 3)
    """

    parts: tuple[str, ...]
    contacts: tuple[Contact, ...] = ()
    attachments: tuple[Attachment, ...] = ()
    directions: DirectionSet = AXES
    declared_hits: tuple[tuple[int, ...], ...] = ()
    contact_hits: tuple[tuple[int, ...], ...] = ()
    stability: StabilityMode = "contacts"
    unstable: frozenset[int] = frozenset()
    name: str = ""
    all_in_contact: bool = field(default=False)
    gravity: int | None = None
    groups: tuple[PartGroup, ...] = ()

    def __post_init__(self) -> None:
        # The readers check files; these checks make the Python API as safe as the CLI.
        if not isinstance(self.parts, tuple) or not self.parts:
            raise ParameterError("parts", "expected a non-empty tuple of part names")
        for name in self.parts:
            check_part_name(name, "parts")
        if len(set(self.parts)) != len(self.parts):
            raise ParameterError("parts", "a part name is listed twice")
        check_name(self.name, "name", allow_empty=True)
        if self.stability not in STABILITY_MODES:
            raise ParameterError(
                "stability",
                f"expected one of {', '.join(STABILITY_MODES)}, got {excerpt(self.stability)}",
            )
        n = len(self.parts)
        if self.gravity is not None:
            check_integer(self.gravity, "gravity", low=0, high=len(self.directions) - 1)
        elif self.stability == "gravity":
            raise ParameterError("gravity", "stability 'gravity' needs a gravity direction")
        for group in self.groups:
            if group.name not in self.parts:
                raise ParameterError("groups", f"group {group.name!r} is not one of the parts")
        for c in self.contacts:
            if c.first >= n or c.second >= n:
                raise ParameterError("contacts", f"a contact names part index >= {n}")
        for a in self.attachments:
            if max(a.parts) >= n:
                raise ParameterError("attachments", f"an attachment names part index >= {n}")
            if a.axis is not None and a.axis >= len(self.directions):
                raise ParameterError(
                    "attachments", f"an axis names direction index >= {len(self.directions)}"
                )
        for parameter, table in (
            ("declared_hits", self.declared_hits),
            ("contact_hits", self.contact_hits),
        ):
            if table and (
                len(table) != len(self.directions) or any(len(row) != n for row in table)
            ):
                raise ParameterError(
                    parameter, f"expected one row of {n} masks per direction, or none"
                )

    # ------------------------------------------------------------------ naming
    @property
    def n_parts(self) -> int:
        return len(self.parts)

    @property
    def product(self) -> int:
        """Mask of the whole product."""
        return (1 << len(self.parts)) - 1

    @cached_property
    def part_index(self) -> dict[str, int]:
        return {name: k for k, name in enumerate(self.parts)}

    @cached_property
    def _joiner(self) -> str:
        return "" if all(len(p) == 1 for p in self.parts) else "+"

    def node_name(self, mask: int) -> str:
        """A subassembly's name: its parts' names in file order, joined (``FP``, ``a+b``).

        Names are joined without a separator when every part name is one character long
        (the seed's style), and with ``+`` otherwise.
        """
        return self._joiner.join(self.parts[i] for i in bits(mask))

    def part_list(self, mask: int) -> str:
        """``P, M``: the names of the parts of `mask` in file order, for sentences."""
        return ", ".join(self.parts[i] for i in bits(mask))

    def names(self, mask: int) -> frozenset[str]:
        return frozenset(self.parts[i] for i in bits(mask))

    @cached_property
    def group_members(self) -> dict[str, tuple[str, ...]]:
        """Group part name -> the parts of the file it stands for (`PartGroup`)."""
        return {group.name: group.members for group in self.groups}

    def expanded(self, mask: int) -> tuple[str, ...]:
        """The file's part names in `mask`, each group replaced by its members.

        >>> a = Assembly(("ring", "lid"), groups=(PartGroup("ring", ("outer", "ball_1")),))
        >>> a.expanded(0b11)
        ('outer', 'ball_1', 'lid')
        """
        out: list[str] = []
        for i in bits(mask):
            out.extend(self.group_members.get(self.parts[i], (self.parts[i],)))
        return tuple(out)

    def group_note(self, mask: int) -> str:
        """``ring = outer, ball_1`` for each group in `mask`, joined by ``; `` ("" if none)."""
        return "; ".join(
            f"{self.parts[i]} = {', '.join(self.group_members[self.parts[i]])}"
            for i in bits(mask)
            if self.parts[i] in self.group_members
        )

    @property
    def gravity_name(self) -> str | None:
        """The name of the gravity direction, if the assembly has one."""
        return None if self.gravity is None else self.directions.names[self.gravity]

    def mask(self, names: Iterable[str]) -> int:
        """Mask of the named parts (KeyError for an unknown name)."""
        return mask_of(self.part_index[n] for n in names)

    def parse_node(self, text: str) -> int:
        """Inverse of `node_name` (KeyError when `text` names no subassembly: unknown or
        repeated names, or none at all, so ``FFP`` is not taken for ``FP``)."""
        names = text.split(self._joiner) if self._joiner else list(text)
        if not text or len(set(names)) != len(names):
            raise KeyError(text)
        return self.mask(names)

    def name_problem(self, text: str) -> str:
        """Why `text` names no subassembly, for an error message: the first name that is no
        part, a part named twice, or an empty name; "" when every name is a part once.

        Reads both spellings a node or side is written in: parts joined as `node_name` joins
        them, or by ``+`` in any order (``F+Q`` on the satellite: ``no part 'Q'``).
        """
        seen: set[str] = set()
        for token in text.split("+"):
            token = token.strip()
            if not token:
                return "an empty name"
            # One-letter parts may be written together (FPM); longer names only whole.
            names = [token] if token in self.part_index or self._joiner else list(token)
            for name in names:
                if name not in self.part_index:
                    return f"no part {name!r}"
                if name in seen:
                    return f"part {name!r} named twice"
                seen.add(name)
        return ""

    # ---------------------------------------------------------------- relations
    @cached_property
    def contact_neighbours(self) -> tuple[int, ...]:
        """Per part, the mask of the parts it touches (liaison graph)."""
        if self.all_in_contact:
            return tuple(self.product & ~(1 << i) for i in range(self.n_parts))
        nb = [0] * self.n_parts
        for c in self.contacts:
            nb[c.first] |= 1 << c.second
            nb[c.second] |= 1 << c.first
        return tuple(nb)

    @cached_property
    def attachment_neighbours(self) -> tuple[int, ...]:
        """Per part, the mask of the parts joined to it by some attachment."""
        nb = [0] * self.n_parts
        for a in self.attachments:
            m = a.mask
            for p in a.parts:
                nb[p] |= m & ~(1 << p)
        return tuple(nb)

    @cached_property
    def hits(self) -> tuple[tuple[int, ...], ...]:
        """``hits[d][i]``: parts that i hits translating along d (local and global)."""
        n, nd = self.n_parts, len(self.directions)
        local = self.contact_hits or tuple((0,) * n for _ in range(nd))
        declared = self.declared_hits or tuple((0,) * n for _ in range(nd))
        return tuple(tuple(local[d][i] | declared[d][i] for i in range(n)) for d in range(nd))

    def releases(self, first: int, second: int) -> tuple[Attachment, ...]:
        """Releasable attachments that a split of ``first | second`` undoes (seed
        precondition 1).

        An attachment of three or more parts is released by the first split that separates
        any of its parts, the one whose parent still holds all of them; later splits of its
        parts find it undone already. Permanent attachments are never released: see `joints`.

        >>> a = Assembly(("A", "B"), attachments=(Attachment((0, 1), "bolt", True),))
        >>> [r.kind for r in a.releases(0b01, 0b10)]
        ['bolt']
        """
        return tuple(a for a in self.attachments if a.releasable and cuts(a.mask, first, second))

    def joints(self, first: int, second: int) -> tuple[Attachment, ...]:
        """Permanent attachments (weld, glue, ...) with parts on both sides of a split.

        Read as assembly, the operation joining `first` and `second` makes these joints;
        read as disassembly it would have to break them, so a disassembly never performs it.
        Unlike `releases`, every split separating two parts of the attachment counts: none
        of them can be undone.

        >>> a = Assembly(("T", "B"), attachments=(Attachment((0, 1), "glue", False),))
        >>> [j.kind for j in a.joints(0b01, 0b10)], a.releases(0b01, 0b10)
        (['glue'], ())
        """
        return tuple(
            a for a in self.attachments if not a.releasable and joins(a.mask, first, second)
        )

    def release_matrix(self, first: np.ndarray, second: np.ndarray) -> np.ndarray:
        """``out[s, k]``: split ``first[s] | second[s]`` releases attachment k (`releases`),
        or, for a permanent k, makes it (`joints`); one rule per kind, as the scalar forms.

        `first` and `second` are mask arrays (`hyperarc.model.masks`); one column per
        attachment, so a graph's hyperarcs are classified without a Python loop over them.
        """
        out = np.empty((len(first), len(self.attachments)), dtype=bool)
        for k, attachment in enumerate(self.attachments):
            out[:, k] = _split_rule(attachment, first, second)
        return out

    def joint_matrix(self, first: np.ndarray, second: np.ndarray) -> np.ndarray:
        """``out[s, k]``: split s makes permanent attachment k (`joints`); releasable
        attachments' columns are false."""
        out = np.zeros((len(first), len(self.attachments)), dtype=bool)
        for k, attachment in enumerate(self.attachments):
            if not attachment.releasable:
                out[:, k] = _split_rule(attachment, first, second)
        return out

    def attachment_label(self, attachment: Attachment) -> str:
        """``box bolts (M–P)``: the fastener's name (or kind) and the parts it joins."""
        parts = "\u2013".join(self.parts[p] for p in attachment.parts)
        return f"{attachment.name or attachment.kind} ({parts})"

    @cached_property
    def permanent_neighbours(self) -> tuple[int, ...]:
        """Per part, the mask of the parts joined to it by a permanent attachment."""
        nb = [0] * self.n_parts
        for a in self.attachments:
            if a.releasable:
                continue
            for p in a.parts:
                nb[p] |= a.mask & ~(1 << p)
        return tuple(nb)

    def permanently_joined(self, mask: int) -> int:
        """The parts that can never be separated from those of `mask`: its closure under
        permanent attachments (disassembly never breaks one)."""
        closure, frontier = mask, mask
        while frontier:
            grown = 0
            for p in bits(frontier):
                grown |= self.permanent_neighbours[p]
            frontier = grown & ~closure
            closure |= grown
        return closure

    def __str__(self) -> str:
        label = f"{self.name}: " if self.name else ""
        return (
            f"{label}{self.n_parts} parts, {len(self.contacts)} contacts, "
            f"{len(self.attachments)} attachments, {len(self.directions)} directions"
        )


def complete_hits(
    n_parts: int, directions: DirectionSet, pairs: Iterable[tuple[int, int, int]]
) -> tuple[tuple[int, ...], ...]:
    """Per-direction hit masks from ``(direction, i, j)`` = "i hits j along direction".

    Each declaration also yields "j hits i along the opposite direction".

    Parameters
    ----------
    n_parts : int
        Number of parts.
    directions : DirectionSet
        The directions.
    pairs : iterable of (int, int, int)
        ``(direction, i, j)``: part i hits part j along that direction.

    Returns
    -------
    tuple of tuple of int
        Per direction, per part, the mask of parts it hits.

    Examples
    --------
    >>> from hyperarc.model import make_direction_set
    >>> complete_hits(2, make_direction_set(), [(0, 0, 1)])[:2]  # 0 hits 1 along +x
    ((2, 0), (0, 1))
    """
    check_type(n_parts, int, "n_parts")
    check_type(directions, DirectionSet, "directions")
    check_type(pairs, Iterable, "pairs")
    table = [[0] * n_parts for _ in range(len(directions))]
    for d, i, j in pairs:
        table[d][i] |= 1 << j
        table[directions.opposite[d]][j] |= 1 << i
    return tuple(tuple(row) for row in table)


__all__ = [
    "PERMANENT_KINDS",
    "RELEASABLE_KINDS",
    "STABILITY_MODES",
    "THREADED_KINDS",
    "Assembly",
    "Attachment",
    "Contact",
    "PartGroup",
    "StabilityMode",
    "bits",
    "complete_hits",
    "cuts",
    "joins",
    "mask_of",
    "popcount",
]
