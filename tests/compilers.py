"""Whether this machine has a C compiler, for the tests of compiled kernels: ``HAS_CC`` and the
``needs_cc`` skip mark (looked up once, when the suite is collected)."""

from __future__ import annotations

import pytest

from manip.codegen import toolchain

__all__ = ["HAS_CC", "needs_cc"]

HAS_CC = toolchain.find_compiler() is not None
needs_cc = pytest.mark.skipif(not HAS_CC, reason="no C compiler")
