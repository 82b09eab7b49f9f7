# 1 rank only for now: the 2-rank run of the rest case does not finish (see docs/stepper.md).
drum_catch_test(verification_stepper "[stepper][verification]" verification 1)
# Known gap, kept out of the default set and expected to FAIL until the
# rotating wall's flux enters the cut-cell divergence (docs/stepper.md):
# solid-body rotation in the cut-cell drum is not yet kept to round-off.
drum_catch_test(validation_stepper_solid_body "[.stepper-gap]" validation 1)
