drum_catch_test(verification_stepper "[stepper][verification]" verification 1)
drum_catch_test(verification_stepper_np2 "[stepper][verification]" verification 2)
