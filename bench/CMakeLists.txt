# Benchmarks: built into build/bin, run by hand (not timed tests); results in docs/.
