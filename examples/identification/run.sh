#!/usr/bin/env bash
# The identification example: (re)generate the synthetic records, identify, compare with the truth.
# Usage: examples/identification/run.sh [OUT_DIR]   (default results/identification)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-results/identification}
ancat=${ANCAT:-build/release/apps/ancat/ancat}
/usr/bin/python3 examples/identification/make_synthetic.py
"$ancat" identify examples/identification/identify.toml --out "$out"
/usr/bin/python3 examples/identification/compare.py "$out"
