# 1 rank only for now: the 2-rank run of the rest case does not finish (see docs/stepper.md).
drum_catch_test(verification_stepper "[stepper][verification]" verification 1)
