#!/usr/bin/env bash
# ctest: record a live pass to a bag, then replay it with --clock and compare the states.
set -eo pipefail
bag="${1:?usage: bag_roundtrip.sh BAG}"
rm -f "$bag"
rostest agri_machine_stack record_pass.test bag:="$bag"
rostest agri_machine_stack replay_pass.test bag:="$bag"
