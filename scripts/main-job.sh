#!/usr/bin/env bash
# Builds SpudLab and runs the main job: the whole campaign on the bundled demo session
# (static fits, impact frequencies, model calibration, identification in both domains,
# sim-to-real diagnosis) and its report in build/campaign-report/ (report.html,
# campaign.json, figures/). Extra arguments go to `spudlab-cli campaign` (e.g. --json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/app/cli/spudlab-cli campaign resources/sessions/demo --report build/campaign-report --jobs "$(nproc)" "$@"
