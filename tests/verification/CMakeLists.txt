# Verification tier (docs/style.md §6): closed-form solutions, conservation laws and the NASA
# TM-2015-218675 check cases, each with its tolerance and the measured error beside the bound.
# The check-case data lives in tests/data/nesc/ (see its README.md); docs/verification.md
# lists every test.
tres_test_dir(verification LIBS tres::sim)
