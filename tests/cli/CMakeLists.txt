# Command-line tests: run the seastate executable and check its output and exit status.
add_test(NAME cli.smoke COMMAND seastate summary)
set_tests_properties(cli.smoke PROPERTIES LABELS cli)
