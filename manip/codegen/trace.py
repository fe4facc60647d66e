"""The trace of a Pinocchio kinematic tree into the expression graph, shared by every lowering.

``oMi[j] = oMi[parent(j)] · jointPlacement[j] · M_j(q)`` and ``oMf = oMi[parent] ·
frame.placement``: exactly what :func:`pinocchio.forwardKinematics` and
:func:`pinocchio.updateFramePlacement` compute, built once as :mod:`~manip.codegen.graph`
expressions whose leaves are the joint coordinates. Constant placements are snapped and folded
there (a constant prefix of a chain, the base placement, is multiplied out). The same
expressions are then lowered to numpy (:mod:`~manip.codegen.numpy_program`), to C
(:mod:`~manip.codegen.c_emit`) or to CasADi ``SX`` (:mod:`~manip.codegen.casadi_lower`).

Joints are dispatched on :func:`manip.model.joints.joint_kind`, the one joint table. Traced
families (:data:`TRACED_FAMILIES`): ``revolute`` (about any unit axis), ``continuous`` (``q =
(cos θ, sin θ)``, used as given, not normalised, as Pinocchio does), ``prismatic``,
``translation`` and ``planar`` (``q = (x, y, cos θ, sin θ)``). Any other joint (free-flyer and
spherical, whose quaternions are not traced, and whatever the joint table does not know:
composite, mimic, helical, …) raises :class:`UnsupportedJoint` naming the joint and its type,
and only when an expression needs that joint (a frame on another branch is fine). Callers turn
it into their fallback (batch FK: a loop over Pinocchio) or their error (the CasADi mirror).

Jacobians (:meth:`KinematicTracer.frame_jacobian`), rows linear then angular, with ``p_f`` the
frame origin and ``R_j``, ``p_j`` the world pose of joint j: revolute/continuous about local
``a``: ``ω = R_j a`` and ``ω × (p_f − p_j)`` (LOCAL_WORLD_ALIGNED) or ``p_j × ω`` (WORLD);
prismatic along ``a``: ``R_j a``; translation: the columns of ``R_j``; planar (``v = (vx, vy,
ω_z)`` in the joint's moving frame): ``R_j e_x``, ``R_j e_y`` and the revolute column about
``e_z``. LOCAL is ``R_fᵀ`` times the aligned one. Columns of joints that do not support the
frame are exactly 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import pinocchio as pin

from manip.codegen.graph import Expr, ExprPose, Graph, live_nodes, rotation, snap
from manip.errors import InvalidInput, UnsupportedJoint
from manip.model.joints import JointKind, joint_kind

__all__ = [
    "TRACED_FAMILIES",
    "JACOBIAN_REFERENCES",
    "POSE_PAD",
    "UnsupportedJoint",
    "traced_kind",
    "KinematicTracer",
    "Trace",
    "trace_frame",
    "describe_unsupported",
]

#: The joint families the trace builds expressions for.
TRACED_FAMILIES = ("revolute", "continuous", "prismatic", "translation", "planar")

#: Jacobian references of :meth:`KinematicTracer.frame_jacobian` (Pinocchio's names:
#: LOCAL_WORLD_ALIGNED, WORLD, LOCAL).
JACOBIAN_REFERENCES = ("aligned", "world", "local")

#: The constant last row of a homogeneous transform, appended to a traced pose.
POSE_PAD = (0.0, 0.0, 0.0, 1.0)


def traced_kind(model: pin.Model, j: int) -> JointKind:
    """The :class:`~manip.model.joints.JointKind` of joint ``j`` when the trace supports it.

    Raises:
        UnsupportedJoint: a family outside :data:`TRACED_FAMILIES`, or a joint model the joint
            table does not know.
    """
    joint = model.joints[j]
    try:
        kind = joint_kind(joint)
    except InvalidInput:
        kind = None
    if kind is None or kind.family not in TRACED_FAMILIES:
        short = joint.shortname().removeprefix("JointModel")
        raise UnsupportedJoint(
            str(model.names[j]), short, None if kind is None else kind.family, TRACED_FAMILIES
        )
    return kind


class KinematicTracer:
    """Expressions of the joint and frame poses (and frame Jacobians) of one model, built on
    demand in one graph and memoised, so branches and frames share their subexpressions.

    Not thread-safe (the graph is extended in place): one tracer per thread, or a lock.

    Attributes:
        model: The Pinocchio model (not modified; must not change afterwards).
        graph: The expression graph, leaves ``("q", j)`` the configuration coordinates.
    """

    def __init__(self, model: pin.Model, graph: Graph | None = None) -> None:
        self.model = model
        self.graph = Graph() if graph is None else graph
        self._motions: dict[int, ExprPose] = {}
        self._placed: dict[int, ExprPose] = {}  # oMi[parent] · jointPlacement
        self._oMi: dict[int, ExprPose] = {0: ExprPose.identity()}
        self._local: dict[int, ExprPose] = {}  # jointPlacement · M_j(q)
        self._oMf: dict[int, ExprPose] = {}
        self._jacobians: dict[tuple[int, str], list[list[Expr]]] = {}

    def kind(self, j: int) -> JointKind:
        """Joint ``j``'s kind (see :func:`traced_kind`)."""
        return traced_kind(self.model, j)

    def path(self, frame_id: int) -> list[int]:
        """The joints that support a frame, root first (the universe left out)."""
        parent = int(self.model.frames[frame_id].parentJoint)
        return [int(j) for j in self.model.supports[parent]][1:]

    def motion(self, j: int) -> ExprPose:
        """The joint's motion ``M_j(q)`` in its own frame.

        Raises:
            UnsupportedJoint: joint ``j`` is not of a traced family.
        """
        found = self._motions.get(j)
        if found is not None:
            return found
        kind = self.kind(j)
        g, iq = self.graph, int(self.model.joints[j].idx_q)
        eye = ExprPose.identity().R
        zero: list[Expr] = [0.0, 0.0, 0.0]
        family = kind.family
        if family == "revolute":
            q = g.q(iq)
            assert kind.axis is not None
            found = ExprPose(rotation(g, kind.axis, g.cos(q), g.sin(q)), zero)
        elif family == "continuous":
            assert kind.axis is not None
            found = ExprPose(rotation(g, kind.axis, g.q(iq), g.q(iq + 1)), zero)
        elif family == "prismatic":
            q = g.q(iq)
            assert kind.axis is not None
            found = ExprPose(eye, [g.mul(snap(a), q) for a in kind.axis])
        elif family == "translation":
            found = ExprPose(eye, [g.q(iq), g.q(iq + 1), g.q(iq + 2)])
        else:  # planar
            c, s = g.q(iq + 2), g.q(iq + 3)
            R: list[list[Expr]] = [[c, g.neg(s), 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
            found = ExprPose(R, [g.q(iq), g.q(iq + 1), 0.0])
        self._motions[j] = found
        return found

    def joint_pose(self, j: int) -> ExprPose:
        """``oMi[j]``, the joint's world pose (the universe's, ``j = 0``, is the identity).

        Raises:
            UnsupportedJoint: a joint of the chain from the root is not of a traced family.
        """
        found = self._oMi.get(j)
        if found is not None:
            return found
        for k in [int(k) for k in self.model.supports[j]]:
            if k in self._oMi:
                continue
            parent = self._oMi[int(self.model.parents[k])]
            placed = parent.compose(self.graph, _constant(self.model.jointPlacements[k]))
            motion = self.motion(k)
            self._placed[k] = placed
            self._oMi[k] = placed.compose(self.graph, motion)
        return self._oMi[j]

    def placed(self, j: int) -> ExprPose:
        """``oMi[parent(j)] · jointPlacement[j]``: joint ``j``'s world pose at ``q_j`` = 0."""
        if j == 0:
            return self._oMi[0]
        self.joint_pose(j)
        return self._placed[j]

    def local(self, j: int) -> ExprPose:
        """``liMi[j] = jointPlacement[j] · M_j(q)``: joint ``j``'s frame in its parent's."""
        found = self._local.get(j)
        if found is None:
            found = _constant(self.model.jointPlacements[j]).compose(self.graph, self.motion(j))
            self._local[j] = found
        return found

    def frame_pose(self, frame_id: int) -> ExprPose:
        """``oMf``, a frame's world pose.

        Raises:
            UnsupportedJoint: a joint that supports the frame is not of a traced family.
        """
        found = self._oMf.get(frame_id)
        if found is None:
            frame = self.model.frames[frame_id]
            parent = self.joint_pose(int(frame.parentJoint))
            found = parent.compose(self.graph, _constant(frame.placement))
            self._oMf[frame_id] = found
        return found

    def frame_jacobian(self, frame_id: int, reference: str = "aligned") -> list[list[Expr]]:
        """A frame's geometric Jacobian, ``6 × nv`` expressions (rows: linear, angular).

        Args:
            frame_id: Index in ``model.frames``.
            reference: ``"aligned"`` (LOCAL_WORLD_ALIGNED), ``"world"`` (WORLD) or ``"local"``
                (LOCAL); see the module docs.

        Raises:
            UnsupportedJoint: a joint that supports the frame is not of a traced family.
            ValueError: an unknown reference.
        """
        key = (frame_id, reference)
        found = self._jacobians.get(key)
        if found is not None:
            return found
        if reference not in JACOBIAN_REFERENCES:
            raise ValueError(f"unknown Jacobian reference {reference!r}")
        g = self.graph
        pose = self.frame_pose(frame_id)
        nv = int(self.model.nv)
        if reference == "local":
            A = self.frame_jacobian(frame_id, "aligned")
            J: list[list[Expr]] = [[0.0] * nv for _ in range(6)]
            for half in (0, 3):
                for i in range(3):
                    col = pose.column(i)
                    for c in range(nv):
                        J[half + i][c] = g.dot(col, [A[half + k][c] for k in range(3)])
            self._jacobians[key] = J
            return J
        world = reference == "world"
        J = [[0.0] * nv for _ in range(6)]
        p_f = pose.p
        zero: list[Expr] = [0.0, 0.0, 0.0]
        for j in self.path(frame_id):
            kind = self.kind(j)
            iv = int(self.model.joints[j].idx_v)
            before, after = self.placed(j), self.joint_pose(j)
            # LOCAL_WORLD_ALIGNED: ω × (p_f − p_j); WORLD: p_j × ω.
            lever = None if world else [g.add(p_f[i], g.neg(after.p[i])) for i in range(3)]
            columns: list[tuple[list[Expr], list[Expr]]] = []  # (linear, angular)
            family = kind.family
            if family in ("revolute", "continuous", "prismatic"):
                assert kind.axis is not None
                axis = [snap(a) for a in kind.axis]  # R_j a = R_before a: M_j keeps a
                w = [g.dot(before.R[i], axis) for i in range(3)]
                if family == "prismatic":
                    columns.append((w, zero))
                else:
                    columns.append((_moment(g, w, after.p, lever), w))
            elif family == "translation":
                columns.extend((after.column(c), zero) for c in range(3))
            else:  # planar: vx, vy, ω_z in the joint's moving frame
                columns.append((after.column(0), zero))
                columns.append((after.column(1), zero))
                w = after.column(2)
                columns.append((_moment(g, w, after.p, lever), w))
            for c, (lin, ang) in enumerate(columns):
                for i in range(3):
                    J[i][iv + c] = lin[i]
                    J[3 + i][iv + c] = ang[i]
        self._jacobians[key] = J
        return J


def _constant(M: pin.SE3) -> ExprPose:
    return ExprPose.constant(M.rotation, M.translation)


def _moment(g: Graph, w: list[Expr], origin: list[Expr], lever: list[Expr] | None) -> list[Expr]:
    """The linear part of a rotational column: ``w × lever``, or ``origin × w`` (WORLD)."""
    return g.cross(origin, w) if lever is None else g.cross(w, lever)


@dataclass
class Trace:
    """A traced frame: graph, output expressions, how they are laid out, a description.

    ``outputs`` is the flat list of traced expressions; ``arrays`` cuts it into consecutive
    groups, one per output array of a kernel: ``(count, pad)`` takes the next ``count``
    expressions and appends the constants ``pad``, so a configuration fills ``count + len(pad)``
    doubles of that array. A pose trace has 12 outputs (the row-major 3×4 top of the transform)
    in one array padded with its last row; a Jacobian trace adds the ``6·nv`` row-major entries
    of the LOCAL_WORLD_ALIGNED Jacobian as a second array.

    Attributes:
        graph: The expression graph.
        outputs: The output expressions.
        nq: Length of a configuration (the row stride of the input).
        structure: A one-line description (joint types), written into generated sources.
        arrays: The output layout, see above.
    """

    graph: Graph
    outputs: list[Expr]
    nq: int
    structure: str = ""
    arrays: tuple[tuple[int, tuple[float, ...]], ...] = ((12, POSE_PAD),)

    @property
    def widths(self) -> tuple[int, ...]:
        """Doubles per configuration in each output array."""
        return tuple(count + len(pad) for count, pad in self.arrays)

    def layout(self) -> list[tuple[int, int, Expr]]:
        """Every written entry as ``(array, index in the row, expression or constant)``."""
        entries: list[tuple[int, int, Expr]] = []
        start = 0
        for a, (count, pad) in enumerate(self.arrays):
            entries.extend((a, k, self.outputs[start + k]) for k in range(count))
            entries.extend((a, count + k, value) for k, value in enumerate(pad))
            start += count
        return entries

    def live_nodes(self) -> list[int]:
        """Indices of the nodes the outputs depend on, in topological order."""
        return live_nodes(self.graph, self.outputs)

    def columns(self) -> list[int]:
        """The configuration coordinates the outputs read, ascending."""
        nodes = self.graph.nodes
        return sorted({nodes[n][1] for n in self.live_nodes() if nodes[n][0] == "q"})


def trace_frame(model: pin.Model, frame_id: int, jacobian: bool = False) -> Trace:
    """Trace one frame's pose (and, with ``jacobian``, its LOCAL_WORLD_ALIGNED Jacobian) into a
    fresh graph holding only the supporting chain.

    Args:
        model: The Pinocchio model.
        frame_id: Index in ``model.frames`` (not checked here).
        jacobian: Also trace the ``6 × nv`` Jacobian (a second output array).

    Returns:
        The :class:`Trace`.

    Raises:
        UnsupportedJoint: a joint of a family outside :data:`TRACED_FAMILIES` supports the
            frame.
    """
    tracer = KinematicTracer(model)
    path = tracer.path(frame_id)
    for j in path:  # the joint motions first: their sines and cosines lead the graph
        tracer.motion(j)
    outputs = tracer.frame_pose(frame_id).entries()
    kinds = " ".join(model.joints[j].shortname().removeprefix("JointModel") for j in path)
    structure = f"nq {model.nq}; joints {kinds or '(none)'}"
    if not jacobian:
        return Trace(tracer.graph, outputs, int(model.nq), structure)
    nv = int(model.nv)
    J = tracer.frame_jacobian(frame_id, "aligned")
    outputs += [J[r][c] for r in range(6) for c in range(nv)]
    return Trace(
        tracer.graph,
        outputs,
        int(model.nq),
        f"{structure}; Jacobian nv {nv}",
        ((12, POSE_PAD), (6 * nv, ())),
    )


def describe_unsupported(model: pin.Model, frame_id: int) -> str:
    """``""`` when every joint that supports the frame is traced, else why not (the first
    unsupported joint's :class:`UnsupportedJoint` message)."""
    tracer = KinematicTracer(model)
    for j in tracer.path(frame_id):
        try:
            tracer.kind(j)
        except UnsupportedJoint as exc:
            return str(exc)
    return ""

