# COHORT_FLOATING_POINT_OPTIONS: how every Cohort translation unit does floating point,
# so that a run gives the same trajectory bit for bit on every machine and compiler
# (tests/mlab/determinism_test.cpp pins one).
#   -ffp-contract=off  a * b + c stays a multiply and an add, each rounded. Left to
#                      themselves GCC fuses them into one FMA instruction wherever the
#                      target has one (-ffp-contract=fast: every aarch64, x86-64 built
#                      for Haswell or later) and clang within an expression; the fused
#                      result rounds once, differs in the last bit, and moves a robot.
# The top-level CMakeLists.txt applies them to every target it builds; cohort::runtime
# carries them as a usage requirement, so the code cnlc and cdlc generate for a robot,
# in this build or in an outside project after find_package(Cohort), gets them too.
set(COHORT_FLOATING_POINT_OPTIONS -ffp-contract=off)
