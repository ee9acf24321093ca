"""Progress lines on stderr, with the time since the run started (shared by every step)."""

import sys
import time

_START = time.monotonic()


def say(message):
    """One progress line on stderr: '[bench  12.3 s] message'."""
    print(f"[bench {time.monotonic() - _START:6.1f} s] {message}", file=sys.stderr, flush=True)
