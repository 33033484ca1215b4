"""meshgen's benchmarks: `python -m benchmarks [NAME...]` runs every bench_*.py module."""
