"""A shared check of the test suite: a request the resource limits must refuse at once."""

from __future__ import annotations

import time

import pytest

from manip.errors import ResourceLimitExceeded


def refused(call, match):
    """``call()`` raises ResourceLimitExceeded within a second, the estimate in the message."""
    start = time.perf_counter()
    with pytest.raises(ResourceLimitExceeded, match=match) as info:
        call()
    assert time.perf_counter() - start < 1.0
    assert "over the limit of" in str(info.value) and not info.value.estimate <= info.value.limit
    return info.value
