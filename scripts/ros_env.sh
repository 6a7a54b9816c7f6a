# Sourced (POSIX sh and bash) by the scripts and tests that run a private ROS 1 master:
#   private_ros DIR   picks a free port on 127.0.0.1 and exports ROS_MASTER_URI, ROS_IP,
#                     ROS_HOME (DIR/ros) and ROS_LOG_DIR (DIR/ros/log), unsetting ROS_HOSTNAME;
#   start_master      starts rosmaster there, niced so that it does not take a paced run's CPU,
#                     logging to DIR/master.log; its pid is in $master_pid.
private_ros() {
  ros_dir=$1
  mkdir -p "$ros_dir/ros/log"
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOME="$ros_dir/ros" \
    ROS_LOG_DIR="$ros_dir/ros/log"
  unset ROS_HOSTNAME || true
}
start_master() {
  nice -n 19 rosmaster --core -p "$port" >> "$ros_dir/master.log" 2>&1 &
  master_pid=$!
}
