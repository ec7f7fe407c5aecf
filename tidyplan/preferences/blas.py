"""BLAS limited to one thread around the preference code's many small matrix products."""

from __future__ import annotations

import contextlib
from typing import Iterator

from tidyplan.signals import check as check_signals


@contextlib.contextmanager
def single_threaded_blas() -> Iterator[None]:
    """Inside, BLAS runs on one thread. The products here are small (tens to hundreds of rows), and a
    second OpenBLAS thread only waits for a core: on this shared 2-core machine a 70 x 384 product took
    5-6 ms on two threads against 0.1 ms on one, and a placement call 50-57 ms against 23 ms
    (numpy 2.4.6, OpenBLAS 0.3.31). Without threadpoolctl (it comes with scikit-learn) BLAS is left as it is."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        yield
        return
    with threadpool_limits(limits=1, user_api="blas"):
        # threadpoolctl lists the loaded libraries through a ctypes callback, which drops an exception
        # raised in it: a Ctrl-C landing there would let the work go on (with BLAS unlimited)
        check_signals()
        yield
