# Tests of the sixbar command line, run as a user would.
