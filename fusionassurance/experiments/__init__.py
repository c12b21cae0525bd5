"""Experiments built on batches: the paper's corner cases, the
traffic-density stress test and the paper's tables."""
