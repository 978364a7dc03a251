"""tvmpc launcher library: composition files, DDS domains, the probe, process supervision.

Used by `deploy/launch`, `deploy/demo` and the Python test harness in `tests/harness/`.
Python 3.11 standard library plus python3-yaml only.
"""
