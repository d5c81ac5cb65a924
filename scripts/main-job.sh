#!/usr/bin/env bash
# Builds SpudLab and runs the main job on the bundled default session: the forward
# analysis of the 1:210 rig (natural frequencies and the response to a random force).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/app/cli/spudlab-cli forward resources/sessions/default "$@"
