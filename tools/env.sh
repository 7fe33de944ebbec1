#!/usr/bin/env bash
# Run a command inside the built workspace's environment (venv + ROS prefix + overlay).
# Usage: tools/env.sh CMD [ARGS...]. The user never needs to source anything.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
ws="$root/ros2_ws/install"
if [ ! -f "$ws/setup.bash" ]; then
  echo "agility: workspace not built; run 'make setup' first" >&2
  exit 2
fi
export VIRTUAL_ENV="$venv"
export PATH="$venv/bin:$PATH"
export AMENT_PREFIX_PATH="$venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export CMAKE_PREFIX_PATH="$venv${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
# shellcheck disable=SC1091
source "$ws/setup.bash"
export AGILITY_ROOT="$root"
exec "$@"
