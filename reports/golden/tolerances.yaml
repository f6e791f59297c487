# Per-quantity tolerances of `make report-diff` (fnmatch patterns over metrics paths; `*`
# also matches dots; the last matching pattern wins). Anything unmatched uses the default
# rtol 1e-6. Paths are prefixed by the experiment's name when folders of reports are compared
# (CI), so a pattern starts with `*`. Every class can fail: tests/test_tolerances.py moves a quantity of each just
# beyond its tolerance and sees `suspctl diff` report it (rtol must stay below 1: with
# rtol ≥ 1 any two numbers of one sign pass).
#
# The goldens were made with the library versions of reports/golden/constraints.txt, which
# CI installs (.ci/run): the LMI optima are ill-conditioned and a newer solver may move
# them by more than these tolerances, which hold for one set of versions.
#
# Norms, poles and simulated responses are deterministic to rounding on one machine; across
# BLAS builds and CPUs they move at the 1e-9 level, so 1e-6 leaves room without hiding a
# change of model or algorithm. The LMI designs, and all that follows from them, move more
# with the linear algebra's kernels: these tolerances hold for the kernels suspctl sets on
# x86-64 CPUs with AVX2 (suspctl/simd.py; README, "Reports"), which made the goldens.
"*": {rtol: 1.0e-6, atol: 1.0e-9}
# Welch/FFT-based and ISO-weighted measures sum many terms: allow 1e-5.
"*.iso2631_*": {rtol: 1.0e-5, atol: 1.0e-9}
# Quantities that are zero by construction (passive force) compare absolutely.
"*.force.*": {rtol: 1.0e-6, atol: 1.0e-6}
# Two-way norm cross-checks: the relative difference of two computations of one norm,
# 1e-16..1e-9 for peaks (at rounding level: compared absolutely, to 1e-9) and up to 1e-7
# (the H2 integral) or 1e-3 (the self-powered criterion's) for quadratures (compared to a
# thousandth of themselves). The invariant gate
# (`suspctl check`) bounds their size; this catches a change of it.
"*controllers.*.rel_diff": {rtol: 1.0e-3, atol: 1.0e-9}
# Published-vs-reproduced differences follow the reproduced number: to 1e-5 (a thousandth
# of a percentage point) plus 1e-5 of themselves.
"*comparisons.*.rel_diff": {rtol: 1.0e-5, atol: 1.0e-5}
# Frequencies found by the bounded scalar search are located to ~1e-7 Hz.
"*_f_hz": {rtol: 1.0e-5, atol: 1.0e-6}
# LMI margins are ~1e-8 numbers left by the interior-point solver: compare absolutely.
"*.lmi.margins*": {rtol: 1.0e-3, atol: 1.0e-9}
