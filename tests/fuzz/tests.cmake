# Mutation fuzz of the scene and checkpoint readers (issue 10); DRUM_FUZZ_ITERATIONS
# raises the count, DRUM_FUZZ_SEED changes the sequence (docs/robustness.md).
drum_catch_test(fuzz_readers "[fuzz]" "unit;fuzz" 1)
