# Benchmarks print figures against floors measured in the same run; they are built with the
# project and run by hand (see the README), never as timed tests.
