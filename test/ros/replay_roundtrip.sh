#!/usr/bin/env bash
# ctest: replay_field_trial.launch and `agri bag report` on the shipped sample bag, on an
# empty bag, a bag without seed drops and on a bag with the wrong message types; each report
# is checked by replay_check.py, and the offline report against the live one at rate 1.
set -eo pipefail
src="${1:?usage: replay_roundtrip.sh SOURCE_DIR WORK_DIR AGRI}"
work="${2:?}"
agri="${3:?}"
mkdir -p "$work"
# Each launch joins a fresh master of the test's own (roslaunch then starts none).
source "$src/test/ros/own_master.bash"
run() {  # bag report_dir [rate [launch args...]]
  local bag="$1" dir="$2" rate="${3:-4}"
  shift $(($# < 3 ? $# : 3))
  rm -rf "$dir"
  with_own_master "$work" timeout 120 roslaunch agri_machine_stack replay_field_trial.launch bag:="$bag" \
    report_dir:="$dir" rate:="$rate" "$@" > "$dir.log" 2>&1 || { tail -n 30 "$dir.log"; return 1; }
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

# The offline report: every message read from the bag, no clock.
"$agri" bag report "$src/test/data/sample_trial.bag" --out "$work/offline" > "$work/offline.json"
/usr/bin/python3 "$src/test/ros/replay_check.py" "$src/test/data/sample_trial.bag" "$work/offline"
cat > "$work/compare.py" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[3])
from report_compare import differences, figures
off, live = (json.load(open(p)) for p in sys.argv[1:3])
d = differences(off, live)
if d:
    sys.exit("the offline and live reports differ:\n  " + "\n  ".join(d[:20]))
print(f"{len(figures(off))} figures equal")
for name, rep in (("offline", off), ("live", live)):
    for topic, m in rep["messages"].items():
        if m["in_bag"] != m["received"] or "lost" in m:
            sys.exit(f"the {name} report lost messages on {topic}: {m}")
if sorted(off["messages"]) != sorted(live["messages"]):
    sys.exit(f"the reports count other topics: offline {sorted(off['messages'])}, live {sorted(live['messages'])}")
# The sample bag's own counts (rosbag info): 2514 drops, 521 odometry, 5 profiles, 20 depths.
want = {"/seed_drops": 2514, "/implement/odom": 521, "/seedbed/profile_cloud": 5, "/seedbed/tillage_depth": 20}
got = {t: m["in_bag"] for t, m in live["messages"].items()}
if got != want:
    sys.exit(f"messages in the bag: {got}, expected {want}")
print(f"messages: {sum(want.values())} in the bag, all received")
PY
# Live replay may drop messages on a loaded machine (issue: replay that loses nothing): a
# mismatch gets a second live run before it fails the test.
run "$src/test/data/sample_trial.bag" "$work/live1" 1
if ! /usr/bin/python3 "$work/compare.py" "$work/offline/report.json" "$work/live1/report.json" "$src/scripts"; then
  echo "the live replay at rate 1 differs from the offline report: running it again"
  run "$src/test/data/sample_trial.bag" "$work/live1" 1
  /usr/bin/python3 "$work/compare.py" "$work/offline/report.json" "$work/live1/report.json" "$src/scripts"
fi
# At 100 times real time the default queues lose nothing on the sample bag.
run "$src/test/data/sample_trial.bag" "$work/live100" 100
if ! /usr/bin/python3 "$work/compare.py" "$work/offline/report.json" "$work/live100/report.json" "$src/scripts"; then
  echo "the live replay at rate 100 differs from the offline report: running it again"
  run "$src/test/data/sample_trial.bag" "$work/live100" 100
  /usr/bin/python3 "$work/compare.py" "$work/offline/report.json" "$work/live100/report.json" "$src/scripts"
fi
# A seed_drops queue of 1 at rate 100 loses drops: the report counts them and warns first,
# and the report node said so while it happened.
run "$src/test/data/sample_trial.bag" "$work/lossy" 100 seed_drop_queue:=1
/usr/bin/python3 - "$work/lossy" <<'PY'
import json, sys
d = sys.argv[1]
m = json.load(open(f"{d}/report.json"))["messages"]["/seed_drops"]
if not (m["in_bag"] == 2514 and m.get("lost", 0) > 0 and m["received"] + m["lost"] == 2514):
    sys.exit(f"a queue of 1 at rate 100: expected lost drops counted, got {m}")
md = open(f"{d}/report.md").read()
head = md[:md.index("## Seed spacing")]
if f"{m['lost']} messages of the bag were not received" not in head:
    sys.exit("report.md does not warn of the lost drops before the tables:\n" + head)
log = open(f"{d}.log").read()
if "messages lost so far" not in log:
    sys.exit("the report node did not say while replaying that drops were lost")
print(f"a queue of 1 at rate 100: {m['lost']} of 2514 drops lost, counted and warned")
PY
"$agri" bag report "$work/empty.bag" --out "$work/offline_empty"
/usr/bin/python3 "$src/test/ros/replay_check.py" "$work/empty.bag" "$work/offline_empty" --expect-empty \
  --expect-warning "no seed spacings"
# A bag without seed drops: profiles and ground speed only. No seeding index, a flatness.
/usr/bin/python3 - "$work" <<'PY'
import sys, rosbag, rospy
from nav_msgs.msg import Odometry
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointField
from std_msgs.msg import Header
w = sys.argv[1]
fields = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
          PointField("z", 8, PointField.FLOAT32, 1)]
with rosbag.Bag(f"{w}/profiles_only.bag", "w") as b:
    for i in range(12):
        t = rospy.Time(100 + 0.5 * i)
        o = Odometry(); o.header.stamp = t; o.twist.twist.linear.x = 2.0
        b.write("/implement/odom", o, t)
        pts = [(0.0, 0.01 * k, 0.002 * ((k + i) % 5)) for k in range(40)]
        b.write("/seedbed/profile_cloud", point_cloud2.create_cloud(Header(stamp=t, frame_id="profilometer"), fields, pts), t)
PY
"$agri" bag report "$work/profiles_only.bag" --out "$work/offline_profiles"
/usr/bin/python3 "$src/test/ros/replay_check.py" "$work/profiles_only.bag" "$work/offline_profiles" --expect-empty \
  --expect-warning "no seed drops on /seed_drops"
/usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['seedbed']; assert s['flatness_mm'] is not None and s['profile_lines'] == 10 and s['tillage_depth_mean_m'] is None, s" \
  "$work/offline_profiles/report.json"
# Bad bags: exit 2, naming the file and what is wrong.
fails() {  # expected-text command...
  local want="$1"; shift
  set +e; "$@" > "$work/fail.out" 2>&1; local rc=$?; set -e
  [ "$rc" -eq 2 ] || { echo "expected exit 2 from $*, got $rc"; cat "$work/fail.out"; return 1; }
  grep -qF -- "$want" "$work/fail.out" || { echo "expected '$want' from $*:"; cat "$work/fail.out"; return 1; }
}
fails "carries std_msgs/String, expected agri_machine_stack/SeedDrop" "$agri" bag report "$work/wrong_types.bag" --out "$work/x"
fails "$work/missing.bag: not a readable bag" "$agri" bag report "$work/missing.bag" --out "$work/x"
head -c 20000 "$src/test/data/sample_trial.bag" > "$work/truncated.bag"
fails "$work/truncated.bag" "$agri" bag report "$work/truncated.bag" --out "$work/x"
fails "--implement tiller: there is no" "$agri" bag report "$src/test/data/sample_trial.bag" --implement tiller
echo "replay round trip: 3 bags live (the sample at rates 4, 1, 100 and lossy), 4 offline, 4 bad inputs checked"
