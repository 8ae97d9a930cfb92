# Command-line tests: run the seastate executable and check its output and exit status.
add_test(NAME cli.smoke COMMAND seastate summary)
set_tests_properties(cli.smoke PROPERTIES LABELS cli)
# The fast point evaluator agrees with the reference to 1e-5 m, also far out and late.
add_test(NAME cli.probe.agrees COMMAND seastate probe --check-reference --x0 1e6 --z0 -1e6
                                       --t0 1e6 --duration 20 --dt 0.5)
set_tests_properties(cli.probe.agrees PROPERTIES LABELS cli)
add_test(NAME cli.probe.reference COMMAND seastate probe --reference --duration 1)
set_tests_properties(cli.probe.reference PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "^t,dx,dy,dz")
