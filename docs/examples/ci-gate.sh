#!/usr/bin/env bash
# CI step that scores your estimator on the standard suite and fails on a regression.
# Once, locally:   ... --update-baseline --baseline ci/navbench-baseline.json   (commit the file)
# In CI:           this script (exit code 1 lists each regression).
set -euo pipefail
navbench=${NAVBENCH:-build/bench/navbench}
"$navbench" run --suite standard --seeds 10 --quiet --out navbench-results \
  --estimator-cmd 'python3 docs/examples/interpolate_references.py {in} {out}' \
  --estimator-name ref-interp --estimator-timeout 120 \
  --baseline ci/navbench-baseline.json --check
