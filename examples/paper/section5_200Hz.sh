#!/usr/bin/env bash
# Issue #14 item 6: the seed's Section V at 0-200 Hz settings, 300 samples at 250 and 280 km/h
# (run.band = "200Hz", linearised planar, mixed precision, the contact wire fine over the analysed spans 6-13 with
# 60 m on either side: mesh.contact_fine_around_analysis, ADR 0006). The campaign lives in the
# repository (docs/data/section5/store/samples.jsonl, one line per finished run) because it takes
# several sessions and a session's machine keeps nothing outside git: run this script again to
# resume (ancat mc --resume refuses if any setting or input changed), commit the store now and then.
# store/campaign.partial.json holds the figures so far (examples/paper/section5_table.py shows them).
# When every run is in, ancat writes store/campaign.json and deletes the partial (git rm it too):
#   examples/paper/section5_publish.py docs/data/section5/store/campaign.json docs/data/section5
# Usage: examples/paper/section5_200Hz.sh [THREADS]
set -euo pipefail
cd "$(dirname "$0")/../.."
export ANCAT_EXAMPLE_SET='run.band="200Hz" run.planar=true mesh.contact_fine_around_analysis=true run.precision="mixed"'
exec examples/paper/section5.sh docs/data/section5/store 300 250,280 "${1:-2}"
