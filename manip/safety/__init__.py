"""The one place where untrusted input and outputs are handled.

Robot files, worlds, maps and logs are untrusted input (see ``SECURITY.md``). Every command and
every public reader uses these pieces instead of its own:

* :mod:`~manip.safety.inputs`: bounded reads, strict YAML, bounded JSON, XML without DTDs;
* :mod:`~manip.safety.paths`: references confined to the allowed roots, safe file names;
* :mod:`~manip.safety.output`: atomic, exclusive writing of files and folders;
* :mod:`~manip.safety.budget`: size estimates checked against limits before allocating;
* :mod:`~manip.safety.interrupts`: interrupts held back while an output is published or a
  library that would swallow them is imported;
* :mod:`~manip.safety.messages`: bounded quotes of values in error messages.
"""

from __future__ import annotations

from manip.safety.budget import (
    ResourceLimits,
    current_limits,
    format_bytes,
    parse_size,
    require_count,
    require_file_size,
    require_memory,
    resource_limits,
)
from manip.safety.inputs import (
    describe_path,
    load_json,
    load_yaml,
    parse_xml,
    read_bytes,
    read_text,
)
from manip.safety.messages import first_line, native_stderr_captured, quote
from manip.safety.output import (
    atomic_dir,
    atomic_path,
    check_output_dir,
    check_output_file,
    write_bytes,
    write_text,
    write_with,
)
from manip.safety.paths import MeshResolver, confine, real, safe_filename

__all__ = [
    "MeshResolver",
    "ResourceLimits",
    "atomic_dir",
    "atomic_path",
    "check_output_dir",
    "check_output_file",
    "confine",
    "current_limits",
    "describe_path",
    "first_line",
    "format_bytes",
    "load_json",
    "load_yaml",
    "native_stderr_captured",
    "parse_size",
    "parse_xml",
    "quote",
    "read_bytes",
    "read_text",
    "real",
    "require_count",
    "require_file_size",
    "require_memory",
    "resource_limits",
    "safe_filename",
    "write_bytes",
    "write_text",
    "write_with",
]
