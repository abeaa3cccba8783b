#!/usr/bin/env bash
# ctest: sim_vrt_soil_bin.launch end to end on the tiny bin (topics and report against the
# engine's counts), a pass that started later (its tractor standing first) the same bit for
# bit up to where it was stopped at a checkpoint, that pass resumed, and the run's bag replayed
# by replay_field_trial.launch. Each part is checked by check_dem_soil_bag.py. Then
# sim_plant_soil_bin.launch on a tiny PLANT bin: the clearing rotor, then row 1 seeding the
# band on the same run (check_dem_seeding.py).
set -eo pipefail
src="${1:?usage: dem_soil_bin.sh SOURCE_DIR WORK_DIR}"
work="${2:?}"
rm -rf "$work" && mkdir -p "$work"
# Each launch joins a fresh master of the test's own (roslaunch then starts none).
source "$src/test/ros/own_master.bash"
check="/usr/bin/python3 $src/test/ros/check_dem_soil_bag.py"
# Each launch ends by itself; the limit only stops a hung one. Alone on 2 cores the PLANT run
# takes 176 s; beside the other heavy tests in ctest -j2 it has taken over 240 s.
limit=480
soil_bin() {  # log_name output_dir [launch args]
  local log="$work/$1.log" out="$2"
  shift 2
  with_own_master "$work" timeout "$limit" roslaunch agri_machine_stack sim_vrt_soil_bin.launch \
    scenario:="$src/test/data/dem_tiny_node.yaml" working_depth:=0.02 output_dir:="$out" "$@" > "$log" 2>&1 \
    || { tail -n 40 "$log"; return 1; }
}
soil_bin full "$work/full" record:="$work/full.bag" speed:=1.09 rotor_rpm:=281.5
$check run "$work/full.bag" "$work/full" 1.09 281.5

# The stopped run's tractor stands 0.5 s first: its pass up to the stop must be the full one's.
soil_bin cut "$work/cut" stop_after:=0.12 drive_settle:=0.5 record:="$work/cut.bag" speed:=1.09 rotor_rpm:=281.5
$check repeat "$work/full.bag" "$work/cut.bag" 0.5
[ -f "$work/cut/node.ckpt" ] || { echo "no checkpoint after stop_after"; exit 1; }
[ ! -f "$work/cut/summary.json" ] || { echo "a stopped pass wrote a report"; exit 1; }
soil_bin resumed "$work/cut" resume:=true
$check restart "$work/full" "$work/cut"

with_own_master "$work" timeout 240 roslaunch agri_machine_stack replay_field_trial.launch bag:="$work/full.bag" \
  report_dir:="$work/replay" rate:=2 > "$work/replay.log" 2>&1 || { tail -n 30 "$work/replay.log"; exit 1; }
$check replay "$work/full" "$work/replay"
with_own_master "$work" timeout "$limit" roslaunch agri_machine_stack sim_plant_soil_bin.launch \
  scenario:="$src/test/data/dem_tiny_plant_node.yaml" working_depth:=0.01 output_dir:="$work/plant" \
  record:="$work/plant.bag" > "$work/plant.log" 2>&1 || { tail -n 40 "$work/plant.log"; exit 1; }
cp "$work/plant.bag" "$work/plant/pass.bag"
/usr/bin/python3 "$src/scripts/scenario_report.py" plant "$work/plant"
/usr/bin/python3 "$src/test/ros/check_dem_seeding.py" "$work/plant.bag" "$work/plant" "$work/plant/report.json"
echo "dem soil bin: run, restart, replay and seeding checked"
