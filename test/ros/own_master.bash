# Sourced by the shell tests: `own_master LOG_DIR` starts a ROS master (roscore) of the test's
# own and exports ROS_MASTER_URI; `with_own_master LOG_DIR CMD...` runs one command (a
# roslaunch) against a fresh one, so that no parameter of one launch lingers into the next. A free port is picked, and the master is only taken once it
# answers at that port as a child of this roscore: when another test took the port in the
# meantime, that roscore is given up and another port tried. `stop_own_master` (the EXIT trap
# unless the script sets its own and calls it) stops it.
OWN_MASTER_PID=""
stop_own_master() {
  if [ -n "$OWN_MASTER_PID" ]; then
    kill -INT "$OWN_MASTER_PID" 2>/dev/null || true
    wait "$OWN_MASTER_PID" 2>/dev/null || true
    OWN_MASTER_PID=""
  fi
}
own_master() {
  local logdir="${1:?usage: own_master LOG_DIR}" try port pid
  local here
  here="$(dirname "${BASH_SOURCE[0]}")"
  for try in 1 2 3 4 5 6; do
    port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("",0)); print(s.getsockname()[1])')
    roscore -p "$port" > "$logdir/roscore_$try.log" 2>&1 &
    pid=$!
    if /usr/bin/python3 "$here/wait_master.py" "$port" "$pid"; then
      export ROS_MASTER_URI="http://localhost:$port"
      OWN_MASTER_PID=$pid
      return 0
    fi
    kill -INT "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  echo "own_master: no ROS master of this test's own on $try ports (logs: $logdir/roscore_*.log)"
  return 1
}
with_own_master() {
  local logdir="$1" rc=0
  shift
  own_master "$logdir" || return 1
  "$@" || rc=$?
  stop_own_master
  return "$rc"
}
trap stop_own_master EXIT
