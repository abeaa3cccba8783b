#!/usr/bin/env bash
# ctest: the package installed (cmake --install into the build's install/ folder) runs from the
# install space alone: no source path in its binaries, `agri bag report` finds its data there,
# and replay_field_trial.launch, found through the install space's setup.bash in a clean
# environment, writes a complete report of the sample bag.
set -eo pipefail
src="${1:?usage: install_space.sh SOURCE_DIR BUILD_DIR WORK_DIR}"
build="${2:?}"
work="${3:?}"
rm -rf "$work"
mkdir -p "$work"
# The configured install space (catkin writes its setup files there, whatever --prefix says):
# the build's own install/ folder, never a system one.
prefix=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")
case "$prefix" in
  "$build"/*) ;;
  *) echo "CMAKE_INSTALL_PREFIX is $prefix: configure with -DCMAKE_INSTALL_PREFIX=$build/install"; exit 1 ;;
esac
# An install space inside the source tree shows roslaunch every launch file twice (it walks
# the package folder): it is removed again when the test ends, and the test runs alone.
rm -rf "$prefix"
source "$src/test/ros/own_master.bash"
trap 'stop_own_master; rm -rf "$prefix"' EXIT
cmake --install "$build" > "$work/install.log" 2>&1 || { tail -n 20 "$work/install.log"; exit 1; }
for d in launch config urdf scripts; do
  [ -d "$prefix/share/agri_machine_stack/$d" ] || { echo "not installed: share/agri_machine_stack/$d"; exit 1; }
done
n=0
for f in "$prefix"/lib/agri_machine_stack/* "$prefix"/lib/libams_*.so; do
  [ -f "$f" ] || continue
  n=$((n + 1))
  if grep -q -F "$src" "$f"; then
    echo "$f holds the source path $src:"; strings "$f" | grep -F "$src" | head -5; exit 1
  fi
done
[ "$n" -ge 14 ] || { echo "only $n programs and libraries installed"; ls -R "$prefix/lib"; exit 1; }
# The master is the system's roscore, of this test's own; everything else comes from the
# install space.
ROS_HOME="$work/ros_home" ROS_HOSTNAME=localhost own_master "$work"
# A clean environment: nothing of the build or the source on any path.
env -i HOME="$work" PATH=/usr/bin:/bin LANG=C.UTF-8 PREFIX="$prefix" WORK="$work" MASTER="$ROS_MASTER_URI" \
  BAG="$src/test/data/sample_trial.bag" bash -c '
  set -eo pipefail
  export _CATKIN_SETUP_DIR="$PREFIX"
  source "$PREFIX/setup.bash"
  export ROS_HOME="$WORK/ros_home" ROS_HOSTNAME=localhost ROS_MASTER_URI="$MASTER"
  cd "$WORK"
  found=$(/usr/bin/python3 -c "import rospkg; print(rospkg.RosPack().get_path(\"agri_machine_stack\"))")
  [ "$found" = "$PREFIX/share/agri_machine_stack" ] || { echo "the package resolves to $found"; exit 1; }
  "$PREFIX/lib/agri_machine_stack/agri" bag report "$BAG" --out offline > /dev/null
  timeout 120 roslaunch agri_machine_stack replay_field_trial.launch bag:="$BAG" \
    report_dir:="$WORK/live" rate:=20 > live.log 2>&1 || { tail -n 30 live.log; exit 1; }
'
/usr/bin/python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
off, live = (json.load(open(f"{w}/{d}/report.json")) for d in ("offline", "live"))
for name, r in (("offline", off), ("live", live)):
    if r["planter"]["count"] != 2499:
        sys.exit(f"{name} report from the install space: {r['planter']['count']} spacings, expected 2499")
    lost = {t: m for t, m in r["messages"].items() if m["received"] != m["in_bag"]}
    if lost:
        sys.exit(f"{name} report from the install space lost messages: {lost}")
print("install space: data, no source path, the CLI and the replay launch run from it")
PY
