"""The exception hierarchy of manip.

Every error that a user can cause derives from :class:`ManipError`. The command line turns
any :class:`ManipError` into one line on stderr and exit status 2, so each message must name
what is wrong (the field, the value, the valid choices) in one sentence.
"""

from __future__ import annotations

from collections.abc import Iterable
from difflib import get_close_matches
from typing import Any


def _short(name: str, limit: int = 60) -> str:
    """A name the user gave, quoted and cut to ``limit`` characters (names can be megabytes)."""
    if not isinstance(name, str):
        name = str(name)
    return repr(name) if len(name) <= limit else repr(name[: limit - 1]) + "…"


class ManipError(Exception):
    """Base class of every error raised by manip for bad input or an impossible request."""


class InvalidInput(ManipError, ValueError):
    """A value given to a public function is malformed (shape, type, finiteness, range)."""


class NotARotation(InvalidInput):
    """A 3×3 matrix is not a proper rotation (orthonormal with determinant +1)."""


class InvalidDHTable(InvalidInput):
    """A Denavit–Hartenberg table or its file is inconsistent or incomplete."""


class SpecFileError(ManipError):
    """A robot description file is missing, unreadable or not valid YAML/URDF."""


class URDFError(SpecFileError):
    """A URDF cannot be parsed or turned into a model."""


class RobotNotFound(ManipError, LookupError):
    """A robot spec names no built-in arm, file or example-robot-data robot."""

    def __init__(self, name: str, candidates: Iterable[str], listing: str | None = None) -> None:
        candidates = sorted(candidates)
        close = get_close_matches(str(name)[:200], candidates, n=3, cutoff=0.5)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        if listing is None:
            listing = (
                f"built-in arms: {', '.join(candidates)}; or give a .yaml/.urdf path or erd:NAME"
            )
        super().__init__(f"unknown robot {_short(name)}{hint} ({listing})")
        self.name = name
        self.candidates = candidates
        self.suggestions = close


class FrameNotFound(ManipError, KeyError):
    """A frame name is not in the model; the message lists the valid names."""

    def __init__(self, name: str, valid: Iterable[str]) -> None:
        valid = list(valid)
        close = get_close_matches(str(name)[:200], valid, n=3, cutoff=0.5)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        super().__init__(
            f"unknown frame {_short(name)}{hint} (valid frames: {', '.join(valid)})"
        )
        self.name = name
        self.valid = valid

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


class JointLimitError(InvalidInput):
    """A configuration lies outside the joint limits where that matters.

    Attributes:
        joint: The (first) joint outside its limits, by name.
        value: Its value [rad] or [m].
        lower: Its lower limit.
        upper: Its upper limit.
    """

    def __init__(
        self,
        message: str,
        *,
        joint: str | None = None,
        value: float | None = None,
        lower: float | None = None,
        upper: float | None = None,
    ) -> None:
        super().__init__(message)
        self.joint = joint
        self.value = value
        self.lower = lower
        self.upper = upper


class ManipWarning(UserWarning):
    """Base class of manip's warnings (the CLI prints them as one line each)."""


class JointLimitWarning(ManipWarning):
    """A configuration lies outside the joint limits (issued where limits do not matter)."""


class OutputExists(ManipError, FileExistsError):
    """An output path exists and would be overwritten without ``--force``."""


class FrameGraphError(ManipError):
    """A frame graph query cannot be answered (unknown frame, no path, ill-posed loop)."""


class TransformEquationError(FrameGraphError, InvalidInput):
    """A transform equation does not have exactly one unknown factor (or is otherwise ill-posed)."""


class UnsafePath(SpecFileError):
    """A path named by an input file (a mesh, an include) lies outside the allowed roots.

    Attributes:
        element: The element or field that named the path (e.g. ``link 'arm' visual mesh``).
        path: The path as written in the file.
        roots: The folders that reads are confined to.
    """

    def __init__(self, message: str, *, element: str = "", path: str = "", roots=()) -> None:
        super().__init__(message)
        self.element = element
        self.path = path
        self.roots = tuple(roots)


class OutputError(ManipError):
    """An output cannot be written (no space, read-only, a path through a file, a concurrent
    writer); nothing the user had is changed."""


class ResourceLimitExceeded(InvalidInput):
    """A request would need more memory or work than the limits in force allow.

    Attributes:
        what: The quantity that is too large (e.g. ``"singularity map"``).
        estimate: What the request would need (bytes for memory, a count otherwise).
        limit: The limit in force, in the same unit.
        option: The command-line option (or Python setting) that raises the limit.
    """

    def __init__(
        self, message: str, *, what: str, estimate: float, limit: float, option: str
    ) -> None:
        super().__init__(message)
        self.what = what
        self.estimate = estimate
        self.limit = limit
        self.option = option


class ColladaError(SpecFileError):
    """A COLLADA mesh cannot be read by manip's own reader (the viewer's loader may still)."""


class CompiledBackendError(ManipError):
    """A compiled kernel was asked for and cannot be used."""


class CompilerNotFound(CompiledBackendError):
    """No C compiler: ``$CC`` is unset and none of ``cc``/``gcc``/``clang`` is on ``PATH``, or
    ``$CC`` names a program that does not exist."""


class CompilationFailed(CompiledBackendError):
    """Generated code did not build, load or pass its check (the message says which, with the
    end of the compiler's output)."""


class UnsupportedJoint(InvalidInput):
    """A joint the kinematic trace (or a kernel built on it) does not support.

    Attributes:
        joint: The joint's name in the model.
        type: Pinocchio's joint model name without ``JointModel`` (``"Spherical"``).
        family: Its family in :mod:`manip.model.joints`, or ``None`` when the table does not
            know it.
    """

    def __init__(
        self, joint: str, type_: str, family: str | None, supported: Iterable[str] = ()
    ) -> None:
        self.joint, self.type, self.family = joint, type_, family
        listed = f" (traced families: {', '.join(supported)})" if supported else ""
        super().__init__(
            f"joint {joint!r} has type {type_}, which the kinematic trace does not support{listed}"
        )


class RepresentationSingular(ManipError):
    """An orientation representation has no rates at this orientation (e.g. pitch = ±90°)."""


class CartesianPathError(ManipError):
    """A Cartesian path cannot be followed (``strict=True``); carries the problem and result.

    Attributes:
        problem: The first problem (a :class:`manip.trajectory.cartesian.CartesianProblem`).
        result: The whole :class:`manip.trajectory.cartesian.CartesianTrajectory`.
    """

    def __init__(self, problem: Any, result: Any) -> None:
        super().__init__(problem.message)
        self.problem = problem
        self.result = result


class TimingInfeasible(ManipError):
    """No timing of the path meets the limits (e.g. gravity alone exceeds a torque limit).

    Attributes:
        s: Path parameter where the problem was found (or ``nan``).
        reason: One sentence.
    """

    def __init__(self, reason: str, s: float = float("nan")) -> None:
        super().__init__(reason)
        self.reason = reason
        self.s = s
