# Google Benchmark targets and comparison scripts.
