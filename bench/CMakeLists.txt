# Benchmarks print figures; they are never part of the test suite.
# quality/: skeleton quality on the synthetic suite and the real scans (geoskel vs the paper).
# perf/:    speed and memory, per stage and end to end.
add_subdirectory(quality)
add_subdirectory(perf)
