"""Benchmarks (``make bench``): they print figures, the real-time ones beside the
machine's floor; nothing here is asserted by a test."""
