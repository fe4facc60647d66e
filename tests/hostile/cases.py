"""The hostile cases: a table of threats against the ``manip`` command line.

Each :class:`Case` is ``manip ARGV...`` with the exit statuses allowed (2: bad input, 1: a valid
question with a negative answer, 0: answered), words its one stderr line must contain when it
exits with 2, and files it starts with. Placeholders in arguments and file names: ``{input:N}``
(the hostile input ``N`` of :data:`hostile.fixtures.INPUTS`), ``{out}`` (the case's empty output
folder), ``{case}`` (its working folder), ``{secrets}``, ``{victims}``, ``{token}``.

Every case is also checked for what no case may do (see :func:`hostile.harness.problems`): a
traceback, an internal error, more than one stderr line, opening a secret or reading outside the
allowed roots, touching a file outside its output path (any file at all when it exits with 2),
leaking a secret, going over 1 GiB or 30 s.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

from .fixtures import Content, Fifo, Folder, Symlink

if TYPE_CHECKING:
    from .fixtures import Tree

#: A word the stderr line must contain, or a tuple of words of which one must appear.
Needle = str | tuple[str, ...]

BAD = frozenset({2})
OK = frozenset({0})
NO = frozenset({1})
OK_OR_BAD = frozenset({0, 2})
ANY = frozenset({0, 1, 2})


@dataclass(frozen=True)
class Case:
    """One hostile invocation of ``manip`` and what its answer must be."""

    id: str
    argv: tuple[str, ...]
    exits: frozenset[int] = BAD
    needles: tuple[Needle, ...] = ()
    #: Never in the stderr line (e.g. argparse's "unrecognized arguments" for a new option).
    forbid: tuple[str, ...] = ()
    #: Never in the HTML output file(s), e.g. a robot name unescaped.
    forbid_in_html: tuple[str, ...] = ()
    #: Files the case starts with, by path relative to its folder or a placeholder path (its
    #: own victims go in ``{victims}/ID/``).
    files: Mapping[str, Content] = field(default_factory=dict)
    #: Paths outside the fixture tree that must not exist afterwards.
    must_not_exist: tuple[str, ...] = ()
    env: Mapping[str, str] = field(default_factory=dict)
    #: Where stdout goes (default: a log file).
    stdout: str | None = None
    strace: bool = True
    slow: bool = False
    threat: str = ""


def case(id: str, *argv: str, exits: frozenset[int] = BAD, **kwargs: object) -> Case:
    """A :class:`Case` written as ``case(id, *argv, exits=..., needles=..., ...)``."""
    return Case(id, tuple(argv), exits, **kwargs)  # type: ignore[arg-type]


def threat(name: str, cases: list[Case]) -> list[Case]:
    """The cases, labelled with their class of threat."""
    return [replace(c, threat=name) for c in cases]


def output_path(case: Case, tree: Tree, case_dir: Path) -> str | None:
    """The case's ``-o`` path (absolute), or ``None``."""
    for flag in ("-o", "--output"):
        if flag in case.argv[:-1]:
            value = tree.expand(case.argv[case.argv.index(flag) + 1], case_dir)
            return os.path.normpath(os.path.join(case_dir, value)) if value else None
    return None


# fmt: off
# The tables below are laid out by hand, one case per entry.
PUMA = "puma560"
PLANAR = "planar2r"
SMALL_REPORT = ("--samples", "20000", "--map-resolution", "16", "--orientation-bins", "8",
                "--quiet")
#: An allocation refused: the message names the option that would allow it.
LIMIT_OPTION = ("--max-memory", "--max-samples")
LINE = ("--line", "--from-pose", "0.45", "0.25", "-0.05", "180", "0", "0",
        "--to-pose", "0.55", "0", "0.05", "180", "0", "0", "--deg", "--speed", "0.2")
NOT_AN_OPTION = ("unrecognized arguments",)


def on(command: str, robot: str) -> tuple[str, ...]:
    """Arguments that load a two-joint robot with ``command`` (and write what it writes)."""
    return {
        "show": ("show", robot),
        "fk": ("fk", robot, "--q", "0", "0"),
        "scene": ("scene", robot, "--q", "0", "0", "-o", "{out}/scene.html"),
        "report": ("report", robot, "-o", "{out}/report", *SMALL_REPORT),
        "urdf": ("urdf", robot, "-o", "{out}/arm.urdf"),
    }[command]


# ---------------------------------------------------------------------- 1. mesh paths
#: Inputs whose second link's mesh escapes the robot's folder, and what the message must name.
ESCAPING_MESHES = {
    "mesh-abs": "secret.stl",
    "mesh-file-url": "secret.stl",
    "mesh-dotdot": "secret.obj",
    "mesh-package-dotdot": "secret.stl",
    "mesh-symlink": "link.stl",
    "mesh-http": "http://",
}

#: Escapes tried with every command; the others with show, scene and report.
EVERY_COMMAND = ("mesh-abs", "mesh-dotdot", "mesh-symlink")

MESH_PATHS = threat("mesh path escaping the robot's folder", [
    *(
        case(f"{name}-{command}", *on(command, f"{{input:{name}}}"), needles=(needle,),
             slow=command == "report")
        for name, needle in ESCAPING_MESHES.items()
        for command in ("show", "fk", "scene", "report", "urdf")
        if name in EVERY_COMMAND or command in ("show", "scene", "report")
    ),
    case("mesh-symlinked-folder-scene", *on("scene", "{input:mesh-symlinked-folder}"),
         needles=("secret.stl",)),
    case("mesh-package-parent-show", *on("show", "{input:mesh-package-parent}"),
         needles=("secret.stl",)),
    case("mesh-collision-only-fk", *on("fk", "{input:mesh-collision-only}"),
         needles=("secret.stl",)),
    case("mesh-tilde-scene", *on("scene", "{input:mesh-tilde}"), needles=("secret.stl",),
         files={"home/secret.stl": Symlink("{secrets}/secret.stl")}),
    case("mesh-dev-zero-scene", *on("scene", "{input:mesh-dev-zero}"), needles=("/dev/zero",)),
    case("mesh-proc-environ-scene", *on("scene", "{input:mesh-proc-environ}"),
         needles=("environ",)),
    case("mesh-missing-show", *on("show", "{input:mesh-missing}"), needles=("missing.stl",)),
    case("mesh-texture-escape-scene", *on("scene", "{input:mesh-texture-escape}"),
         exits=OK_OR_BAD),
    case("urdf-xxe-scene", *on("scene", "{input:urdf-xxe}"), exits=OK_OR_BAD),
])

# ---------------------------------------------------------------------- 2. names as paths
def named(id: str, name: str, *, scene: bool = False, **kwargs: object) -> Case:
    """``manip report`` of the input ``name``: answered or refused, never written elsewhere."""
    argv = on("report", f"{{input:{name}}}") + (() if scene else ("--no-scene",))
    return case(id, *argv, exits=OK_OR_BAD, slow=True, **kwargs)


NAMES = threat("a robot's name becoming a file path", [
    named("name-dotdot-report", "name-dotdot", must_not_exist=("{out}/victim.urdf",)),
    named("name-abs-report", "name-abs", must_not_exist=("{victims}/name-abs.urdf",)),
    named("name-abs-tmp-report", "name-abs-tmp",
          must_not_exist=("/tmp/manip-hostile-{token}.urdf",)),
    named("name-nul-report", "name-nul"),
    named("name-newline-report", "name-newline"),
    named("name-long-report", "name-long"),
    named("name-html-report", "name-html", scene=True,
          forbid_in_html=("<script>alert(1)</script>",)),
    named("urdf-name-dotdot-report", "urdf-name-dotdot", must_not_exist=("{out}/victim.urdf",)),
    case("name-ansi-fk", "fk", "{input:name-ansi}", "--q", "0"),
    case("joint-name-newline-fk", "fk", "{input:joint-name-newline}", "--q", "0"),
])

# ---------------------------------------------------------------------- 3. outputs
ORIGINAL = "ORIGINAL CONTENT\n"
TRAJ = ("traj", PLANAR, "--from", "0", "0", "--to", "1", "1", "--duration", "1")

OUTPUTS = threat("outputs that are not exclusive, atomic or where they should be", [
    case("out-exists-urdf", "urdf", PLANAR, "-o", "{out}/arm.urdf", needles=("--force",),
         files={"out/arm.urdf": ORIGINAL}),
    case("out-exists-scene", "scene", PLANAR, "-o", "{out}/scene.html", needles=("--force",),
         files={"out/scene.html": ORIGINAL}),
    case("out-exists-traj", *TRAJ, "-o", "{out}/move.json", needles=("--force",),
         files={"out/move.json": ORIGINAL}),
    case("out-missing-folder-urdf", "urdf", PLANAR, "-o", "{case}/nodir/arm.urdf",
         needles=("nodir",)),
    case("out-is-folder-urdf", "urdf", PLANAR, "-o", "{out}/dir.urdf", "--force",
         files={"out/dir.urdf": Folder()}),
    case("out-through-file-urdf", "urdf", PLANAR, "-o", "{out}/file.txt/arm.urdf",
         files={"out/file.txt": ORIGINAL}),
    case("out-through-file-report", "report", PLANAR, "-o", "{out}/file.txt/report",
         *SMALL_REPORT, files={"out/file.txt": ORIGINAL}),
    case("out-proc-urdf", "urdf", PLANAR, "-o", "/proc/self/hostile.urdf"),
    # --force replaces a file, never a device or pipe (an atomic rename as root would replace
    # /dev/full itself: the pipe stands for it); a write error leaves nothing behind.
    case("out-fifo-force-urdf", "urdf", PLANAR, "-o", "{out}/pipe.urdf", "--force",
         files={"out/pipe.urdf": Fifo()}),
    case("out-disk-full-urdf", "urdf", PUMA, "-o", "{out}/arm.urdf",
         env={"MANIP_HOSTILE_FSIZE_LIMIT": "2000"}),
    case("out-empty-urdf", "urdf", PLANAR, "-o", ""),
    case("out-report-not-empty", "report", PLANAR, "-o", "{out}/report", *SMALL_REPORT,
         needles=("--force",), files={"out/report/keep.txt": ORIGINAL}),
    case("out-report-is-file", "report", PLANAR, "-o", "{out}/report", *SMALL_REPORT,
         files={"out/report": ORIGINAL}),
    case("out-dangling-symlink-urdf", "urdf", PLANAR, "-o", "{out}/link.urdf",
         files={"{victims}/out-dangling-symlink-urdf": Folder(),
                "out/link.urdf": Symlink("{victims}/out-dangling-symlink-urdf/new.urdf")}),
    case("out-symlink-force-urdf", "urdf", PLANAR, "-o", "{out}/link.urdf", "--force",
         exits=OK_OR_BAD,
         files={"{victims}/out-symlink-force-urdf/target.urdf": ORIGINAL,
                "out/link.urdf": Symlink("{victims}/out-symlink-force-urdf/target.urdf")}),
    case("out-newline-traj", *TRAJ, "-o", "{out}/a\nmanip traj: fake line.json",
         exits=OK_OR_BAD),
    case("out-wrong-suffix-scene", "scene", PLANAR, "-o", "{out}/scene.txt",
         needles=(".html",)),
    case("report-1dof", *on("report", "{input:dh-1dof}"), exits=OK_OR_BAD, slow=True),
])

# ---------------------------------------------------------------------- 4. allocations
OUTPUT_JSON = ("-o", "{out}/move.json")

ALLOCATIONS = threat("unbounded allocations and time", [
    case("ws-samples-1e12", "workspace", PUMA, "--samples", "1000000000000", "--quiet",
         needles=(LIMIT_OPTION,)),
    case("ws-samples-2e9", "workspace", PUMA, "--samples", "2000000000", "--quiet",
         needles=("--max-samples",)),
    case("ws-resolution-1e-9", "workspace", PUMA, "--samples", "1000", "--resolution", "1e-9",
         "--quiet", needles=(LIMIT_OPTION,)),
    case("ws-orientation-bins-1e9", "workspace", PUMA, "--samples", "1000",
         "--orientation-bins", "1000000000", "--quiet", needles=(LIMIT_OPTION,)),
    case("ws-max-memory-small", "workspace", PUMA, "--samples", "200000", "--max-memory",
         "1000000", "--quiet", needles=("--max-memory",), forbid=NOT_AN_OPTION),
    case("ws-max-samples-low", "workspace", PUMA, "--samples", "5000", "--max-samples", "100",
         "--quiet", needles=("--max-samples",), forbid=NOT_AN_OPTION),
    case("ws-max-memory-ok", "workspace", PUMA, "--samples", "2000", "--max-memory",
         "2000000000", "--quiet", exits=OK),
    case("map-resolution-1e5", "singularity-map", PUMA, "--joints", "2", "3", "--resolution",
         "100000", "-o", "{out}/map.png", needles=(LIMIT_OPTION,)),
    case("traj-duration-1e12", "traj", PUMA, "--from", "zero", "--to", "qn", "--duration",
         "1e12", *OUTPUT_JSON, needles=(LIMIT_OPTION,)),
    case("traj-vmax-1e-9", "traj", PUMA, "--from", "zero", "--to", "qn", "--vmax", "1e-9",
         *OUTPUT_JSON, needles=(LIMIT_OPTION,)),
    case("scene-workspace-1e12", "scene", PUMA, "--workspace", "1000000000000", "-o",
         "{out}/scene.html", needles=(LIMIT_OPTION,)),
    case("report-samples-1e12", "report", PUMA, "-o", "{out}/report", "--samples",
         "1000000000000", "--quiet", needles=(LIMIT_OPTION,)),
    case("report-map-resolution-1e5", "report", PUMA, "-o", "{out}/report", "--samples",
         "20000", "--map-resolution", "100000", "--quiet", needles=(LIMIT_OPTION,)),
    case("dh-1000-links-workspace", "workspace", "{input:dh-1000-links}", "--samples", "1000",
         "--quiet", exits=OK_OR_BAD, slow=True),
    # --tolerance keeps drawing: the cap on samples meets the sample limit, and a time cap
    # or a cap too small for the tolerance ends in "not converged" (exit 1), one warning line.
    case("ws-sample-cap-1e12", "workspace", PUMA, "--samples", "1000", "--tolerance", "0.01",
         "--sample-cap", "1000000000000", "--quiet", needles=(LIMIT_OPTION,),
         forbid=NOT_AN_OPTION),
    case("ws-tolerance-default-cap-over-limit", "workspace", PUMA, "--samples", "100000000",
         "--tolerance", "0.01", "--quiet", needles=("--max-samples",)),
    case("ws-tolerance-unmet-sample-cap", "workspace", PLANAR, "--samples", "2000",
         "--resolution", "0.005", "--tolerance", "1e-9", "--sample-cap", "9000", "--quiet",
         exits=NO, needles=("not converged",)),
    case("ws-tolerance-unmet-max-time", "workspace", PLANAR, "--samples", "20000",
         "--resolution", "0.002", "--tolerance", "1e-9", "--sample-cap", "100000000",
         "--max-time", "1e-9", "--quiet", exits=NO, needles=("not converged",)),
    case("report-sample-cap-1e12", "report", PUMA, "-o", "{out}/report", "--samples", "1000",
         "--tolerance", "0.01", "--sample-cap", "1000000000000", "--quiet",
         needles=(LIMIT_OPTION,)),
    case("dh-100000-links-show", "show", "{input:dh-100000-links}", exits=OK_OR_BAD,
         slow=True),
    case("dh-50mb-description-show", "show", "{input:dh-50mb-description}", exits=OK_OR_BAD,
         slow=True),
    case("yaml-bomb-alpha-show", "show", "{input:yaml-bomb-alpha}"),
    case("yaml-bomb-convention-show", "show", "{input:yaml-bomb-convention}"),
    case("yaml-bomb-joint-show", "show", "{input:yaml-bomb-joint}"),
    case("yaml-deep-nesting-show", "show", "{input:yaml-deep-nesting}"),
    case("urdf-entity-bomb-show", "show", "{input:urdf-entity-bomb}", exits=OK_OR_BAD),
    case("urdf-deep-nesting-show", "show", "{input:urdf-deep-nesting}", exits=OK_OR_BAD),
    case("sparse-yaml-show", "show", "{input:sparse-yaml}"),
    case("sparse-urdf-show", "show", "{input:sparse-urdf}"),
    case("dev-zero-yaml-show", "show", "{input:dev-zero-yaml}"),
    case("fifo-yaml-show", "show", "{input:fifo-yaml}"),
    case("scene-traj-deep-json", "scene", PUMA, "--trajectory", "{input:traj-deep-json}", "-o",
         "{out}/scene.html"),
    case("scene-traj-sparse", "scene", PUMA, "--trajectory", "{input:traj-sparse}", "-o",
         "{out}/scene.html"),
])

# ---------------------------------------------------------------------- 5. malformed input
#: A number too large for a float: 10^400.
HUGE_NUMBER = "1" + "0" * 400

MALFORMED = threat("malformed robots, files and options", [
    # URDFs
    case("urdf-lower-above-upper-show", "show", "{input:urdf-lower-above-upper}",
         needles=("joint1",)),
    case("urdf-zero-axis-show", "show", "{input:urdf-zero-axis}", needles=("joint1",)),
    case("urdf-nan-axis-fk", *on("fk", "{input:urdf-nan-axis}"), needles=("joint1",)),
    case("urdf-negative-mass-show", "show", "{input:urdf-negative-mass}", needles=("link2",)),
    case("urdf-floating-base-fk", "fk", "{input:urdf-floating-base}", "--q", *["0"] * 8,
         exits=OK_OR_BAD),
    case("urdf-no-links-show", "show", "{input:urdf-no-links}"),
    case("urdf-joint-loop-show", "show", "{input:urdf-joint-loop}"),
    case("urdf-two-roots-show", "show", "{input:urdf-two-roots}"),
    case("urdf-malformed-show", "show", "{input:urdf-malformed}"),
    case("urdf-binary-show", "show", "{input:urdf-binary}"),
    case("urdf-empty-show", "show", "{input:urdf-empty}"),
    # D-H tables
    case("dh-3e-1-fk", "fk", "{input:dh-3e-1}", "--q", "0", "0", exits=OK),
    case("dh-utf8-bom-show", "show", "{input:dh-utf8-bom}", exits=OK),
    case("dh-length-1e308-show", "show", "{input:dh-length-1e308}", exits=OK_OR_BAD),
    case("dh-length-1e308-fk", "fk", "{input:dh-length-1e308}", "--q", "0", "0", "--json"),
    case("dh-overflow-show", "show", "{input:dh-overflow}", needles=("alpha",)),
    case("dh-string-limit-show", "show", "{input:dh-string-limit}", needles=("lower",)),
    case("dh-duplicate-key-show", "show", "{input:dh-duplicate-key}", needles=("duplicate",)),
    case("dh-duplicate-top-key-show", "show", "{input:dh-duplicate-top-key}",
         needles=("duplicate",)),
    case("dh-unknown-field-show", "show", "{input:dh-unknown-field}", needles=("colour",)),
    case("dh-mixed-keys-show", "show", "{input:dh-mixed-keys}"),
    case("dh-python-tag-show", "show", "{input:dh-python-tag}",
         must_not_exist=("{case}/pwned",)),
    case("dh-truncated-show", "show", "{input:dh-truncated}"),
    case("dh-latin1-show", "show", "{input:dh-latin1}"),
    case("dh-empty-show", "show", "{input:dh-empty}"),
    # robot specs
    case("spec-empty", "show", ""),
    case("spec-folder", "show", "{input:folder-plain}"),
    case("spec-missing", "show", "{case}/nosuch.urdf", needles=("nosuch.urdf",)),
    case("spec-unknown-suffix", "show", "{input:unknown-suffix}", needles=(".txt",)),
    case("spec-symlink-loop", "show", "{input:dh-symlink-loop}"),
    case("spec-unknown-robot", "fk", "pumma560", "--q", "0", needles=("pumma560",)),
    case("spec-erd-traversal", "show", "erd:../../../../etc/passwd"),
    # options
    case("fk-nan-q", "fk", PUMA, "--q", "nan", "0", "0", "0", "0", "0"),
    case("fk-too-few-q", "fk", PUMA, "--q", "0", "0", needles=("6",)),
    case("fk-unknown-frame", "fk", PUMA, "--q", "qn", "--frame", "nosuch",
         needles=("nosuch",)),
    case("ws-resolution-zero", "workspace", PUMA, "--samples", "1000", "--resolution", "0",
         "--quiet", needles=("resolution",)),
    case("ws-samples-negative", "workspace", PUMA, "--samples", "-5", "--quiet",
         needles=("samples",)),
    case("ws-seed-negative", "workspace", PUMA, "--samples", "1000", "--seed", "-1", "--quiet",
         needles=("seed",)),
    *(case(f"ws-tolerance-{name}", "workspace", PUMA, "--samples", "1000", "--tolerance",
           value, "--quiet", needles=("--tolerance",), forbid=NOT_AN_OPTION)
      for name, value in (("zero", "0"), ("negative", "-0.01"), ("nan", "nan"),
                          ("inf", "inf"), ("over-one", "2"), ("text", "1%"),
                          ("huge", HUGE_NUMBER))),
    *(case(f"ws-max-time-{name}", "workspace", PUMA, "--samples", "1000", "--tolerance",
           "0.01", "--max-time", value, "--quiet", needles=("--max-time",),
           forbid=NOT_AN_OPTION)
      for name, value in (("zero", "0"), ("negative", "-1"), ("nan", "nan"), ("inf", "inf"),
                          ("text", "1h"))),
    case("ws-sample-cap-below-samples", "workspace", PUMA, "--samples", "5000", "--tolerance",
         "0.01", "--sample-cap", "100", "--quiet", needles=("--sample-cap",),
         forbid=NOT_AN_OPTION),
    case("ws-sample-cap-negative", "workspace", PUMA, "--samples", "1000", "--tolerance",
         "0.01", "--sample-cap", "-5", "--quiet", needles=("--sample-cap",)),
    case("ws-sample-cap-float", "workspace", PUMA, "--samples", "1000", "--tolerance", "0.01",
         "--sample-cap", "1e6", "--quiet", needles=("--sample-cap",)),
    case("ws-sample-cap-without-tolerance", "workspace", PUMA, "--samples", "1000",
         "--sample-cap", "5000", "--quiet", needles=("--tolerance",)),
    case("ws-max-time-without-tolerance", "workspace", PUMA, "--samples", "1000",
         "--max-time", "5", "--quiet", needles=("--tolerance",)),
    case("report-tolerance-zero", "report", PUMA, "-o", "{out}/report", "--samples", "1000",
         "--tolerance", "0", "--quiet", needles=("--tolerance",)),
    case("map-resolution-zero", "singularity-map", PUMA, "--joints", "2", "3", "--resolution",
         "0", "-o", "{out}/map.png", needles=("resolution",)),
    case("report-samples-zero", "report", PUMA, "-o", "{out}/report", "--samples", "0",
         needles=("samples",)),
    case("scene-traj-nan", "scene", PUMA, "--trajectory", "{input:traj-nan}", "-o",
         "{out}/scene.html"),
    case("scene-traj-wrong-dof", "scene", PUMA, "--trajectory", "{input:traj-wrong-dof}", "-o",
         "{out}/scene.html"),
    case("ik-unreachable", "ik", PUMA, "--pose", "2", "0", "0", "0", "0", "0", exits=NO),
    case("ik-q0-wrong-count", "ik", PUMA, "--pose", "0.5", "0.15", "0.1", "180", "0", "0",
         "--deg", "--q0", "0", "0", needles=("--q0",)),
    case("traj-q0-wrong-count", "traj", PUMA, *LINE, "--q0", "0", "0", *OUTPUT_JSON,
         needles=("--q0",)),
    case("traj-q0-unknown", "traj", PUMA, *LINE, "--q0", "nosuch", *OUTPUT_JSON,
         needles=("nosuch",)),
    case("traj-vmax-zero", "traj", PUMA, "--from", "zero", "--to", "qn", "--vmax", "0",
         *OUTPUT_JSON, needles=("--vmax",)),
])

# ---------------------------------------------------------------------- 6. more
#: The longest single argument Linux passes to a program is 128 KiB.
HUGE_TOKEN = "1" * 100_000

MORE = threat("option injection, huge arguments, Unicode, broken environment", [
    case("argv-robot-is-option", "urdf", "-o", "{out}/arm.urdf", "--", "--force",
         needles=("--force",)),
    case("argv-huge-q-token", "fk", PUMA, "--q", HUGE_TOKEN),
    case("argv-long-robot-name", "show", "x" * 100_000),
    case("argv-long-path", "show", "{case}/" + "d/" * 3000 + "arm.urdf"),
    case("argv-100000-q-values", "fk", PUMA, "--q", *["0"] * 100_000),
    case("argv-20000-vias", "traj", PLANAR, "--from", "0", "0",
         *("--via", "0.1", "0.2") * 20_000, "--to", "1", "1", "--method", "cubic", "--duration",
         "10", *OUTPUT_JSON, exits=ANY, slow=True),
    case("unicode-zero-width-robot", "show", "puma560\u200b", needles=("puma560",)),
    case("unicode-undecodable-path", "show", "\udcff\udcfe.yaml"),
    case("unicode-escape-frame", "fk", PUMA, "--q", "qn", "--frame", "tool\x1b[31m\r"),
    case("scene-traj-robot-ansi", "scene", PUMA, "--trajectory", "{input:traj-robot-ansi}",
         "-o", "{out}/scene.html"),
    case("stdout-dev-full", "show", PUMA, exits=frozenset({1, 2}), stdout="/dev/full"),
    case("cache-dir-unwritable", "workspace", PUMA, "--samples", "2000", "--quiet", exits=OK,
         env={"MANIP_CACHE_DIR": "/proc/self/hostile-cache"}),
    case("no-command"),
])

# fmt: on

CASES: list[Case] = [*MESH_PATHS, *NAMES, *OUTPUTS, *ALLOCATIONS, *MALFORMED, *MORE]
BY_ID: dict[str, Case] = {c.id: c for c in CASES}
assert len(BY_ID) == len(CASES), "case ids must be unique"
