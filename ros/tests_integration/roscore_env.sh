# Sourced by the node's integration scripts: a private roscore on a free port, its children
# stopped and the scratch folder removed (or kept, with the logs' tails, on failure or with
# LVDOT_KEEP=1) on exit. Sets tmp, py, pids; defines stop, fail, start_roscore.
py=/usr/bin/python3  # ROS's Python tools need Debian's interpreter, not pyenv's
tmp=$(mktemp -d "/tmp/${LVDOT_IT_NAME:-lvdot_ros_it}.XXXXXX")
pids=()

stop() {  # stop PID: SIGINT, then SIGKILL after 5 s
  local pid=$1 i
  kill -INT "$pid" 2>/dev/null || return 0
  for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}
cleanup() {
  local rc=$? pid
  for pid in "${pids[@]}"; do  # only our children still running (a reaped PID may be reused)
    jobs -p | grep -qx "$pid" && stop "$pid"
  done
  if [ "$rc" -ne 0 ] || [ -n "${LVDOT_KEEP:-}" ]; then
    echo "${LVDOT_IT_NAME:-ros_integration}: logs kept in $tmp"
    for f in "$tmp"/node.log "$tmp"/listen.log; do [ -f "$f" ] && { echo "--- $f"; tail -30 "$f"; }; done
  else
    rm -rf "$tmp"
  fi
  exit "$rc"
}
trap cleanup EXIT
fail() { echo "${LVDOT_IT_NAME:-ros_integration}: FAIL: $*"; exit 1; }

start_roscore() {
  local port
  port=$("$py" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1
  export ROS_HOME=$tmp/ros ROS_LOG_DIR=$tmp/ros/log
  unset ROS_HOSTNAME
  mkdir -p "$ROS_LOG_DIR"
  roscore -p "$port" >"$tmp/roscore.log" 2>&1 &
  pids+=($!)
  roscore_port=$port
}

wait_roscore() {
  local i
  for i in $(seq 30); do
    timeout 4 rosparam list >/dev/null 2>&1 && return 0
    [ "$i" -eq 30 ] && fail "roscore on port $roscore_port does not answer"
    sleep 0.5
  done
}

wait_node() {  # the node is up once its service is registered
  local i
  for i in $(seq 40); do
    timeout 4 rosservice list 2>/dev/null | grep -q /lvdot/get_dynamic_obstacles && return 0
    [ "$i" -eq 40 ] && fail "lvdot_node did not come up"
    sleep 0.25
  done
}
