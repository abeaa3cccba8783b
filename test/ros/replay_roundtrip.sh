#!/usr/bin/env bash
# ctest: replay_field_trial.launch on the shipped sample bag, on an empty bag and on a bag
# with the wrong message types; each report is checked by replay_check.py.
set -eo pipefail
src="${1:?usage: replay_roundtrip.sh SOURCE_DIR WORK_DIR}"
work="${2:?}"
mkdir -p "$work"
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://localhost:$port"
run() {  # bag report_dir
  rm -rf "$2"
  timeout 120 roslaunch -p "$port" agri_machine_stack replay_field_trial.launch bag:="$1" \
    report_dir:="$2" rate:=4 > "$2.log" 2>&1 || { tail -n 30 "$2.log"; return 1; }
}
run "$src/test/data/sample_trial.bag" "$work/sample"
/usr/bin/python3 "$src/test/ros/replay_check.py" "$src/test/data/sample_trial.bag" "$work/sample"

/usr/bin/python3 - "$work" <<'PY'
import sys, rosbag, rospy
from std_msgs.msg import String
from nav_msgs.msg import Odometry
w = sys.argv[1]
with rosbag.Bag(f"{w}/empty.bag", "w") as b:
    pass
with rosbag.Bag(f"{w}/wrong_types.bag", "w") as b:
    for i in range(40):
        t = rospy.Time(100 + 0.1 * i)
        o = Odometry(); o.header.stamp = t; o.twist.twist.linear.x = 2.0
        b.write("/implement/odom", o, t)
        b.write("/seed_drops", String(data="seed"), t)
PY
run "$work/empty.bag" "$work/empty"
/usr/bin/python3 "$src/test/ros/replay_check.py" "$work/empty.bag" "$work/empty" --expect-empty \
  --expect-warning "no seed spacings"
run "$work/wrong_types.bag" "$work/wrong"
/usr/bin/python3 "$src/test/ros/replay_check.py" "$work/wrong_types.bag" "$work/wrong" --expect-empty \
  --expect-warning "carries std_msgs/String, expected agri_machine_stack/SeedDrop"
echo "replay round trip: 3 bags checked"
