# Source this file (bash or zsh) to use the built workspace:
#     source env.sh
# It puts the venv (the ROS 2 wheels) and install/ on the paths, exactly as
# `source /opt/ros/jazzy/setup.bash && source install/setup.bash` would on a
# full ROS 2 install, and adds scripts/ (ros2run, for machines without the
# ros2 CLI) to PATH.
#
# Discovery is limited to this machine by default, so a test or experiment
# never talks to a rig or a colleague's graph by accident. To widen it:
#     ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET source env.sh
# (or SYSTEM_DEFAULT; for chosen hosts add ROS_STATIC_PEERS="host1;host2"),
# and pick a ROS_DOMAIN_ID shared with the other machines.
if [ -n "${BASH_SOURCE[0]:-}" ]; then _pam_root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
else _pam_root=$(cd "$(dirname "$0")" && pwd); fi
if [ ! -f "$_pam_root/install/setup.bash" ]; then
  echo "env.sh: $_pam_root/install is not built yet; run: make build" >&2
  unset _pam_root
  return 1 2>/dev/null || exit 1
fi
if [ -n "${ZSH_VERSION:-}" ]; then . "$_pam_root/install/setup.zsh"; else . "$_pam_root/install/setup.bash"; fi
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export PAM_WORKSPACE="$_pam_root"
case ":$PATH:" in *":$_pam_root/scripts:"*) ;; *) export PATH="$_pam_root/scripts:$PATH";; esac
unset _pam_root
