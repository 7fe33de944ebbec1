"""ROS 2 launch file of the agility graph, for users with a full ROS 2 install (untested
here: this project's own launcher, ``./agility fly``, is what runs and is tested).

    ros2 launch agility_graph agility_graph.launch.py maneuver:=combat_cycle bag:=bags/run1

It starts the same executables with the same parameters as ``./agility fly`` does, except
the start handshake: without the launcher there is no ``/agility/go``, so flight_dynamics
starts once its state publisher has matched every subscriber of the graph.
"""

from agility_metrics.metrics.registry import NODE_FAMILIES as FAMILIES
from agility_sim.card import CardEntry, encode_entry
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def _nodes(context):
    maneuver = LaunchConfiguration("maneuver").perform(context)
    aircraft = LaunchConfiguration("aircraft").perform(context)
    bag = LaunchConfiguration("bag").perform(context)
    dt = float(LaunchConfiguration("dt_s").perform(context))
    mode = LaunchConfiguration("mode").perform(context)
    card = [encode_entry(CardEntry(maneuver))]
    readers = 1 + len(FAMILIES) + 1  # maneuver_script, metric nodes, recorder
    nodes = [
        Node(package="agility_graph", executable="flight_dynamics", output="screen",
             parameters=[{"aircraft": aircraft, "maneuvers": card, "dt_s": dt, "mode": mode,
                          "expected_subscribers": [f"/agility/state={readers}",
                                                   f"/agility/run_info={readers - 1}"]}]),
        Node(package="agility_graph", executable="maneuver_script", output="screen",
             parameters=[{"maneuvers": card, "dt_s": dt}]),
        Node(package="agility_graph", executable="recorder", output="screen",
             parameters=[{"bag": bag}]),
    ]
    nodes += [Node(package="agility_graph", executable="metric", name=f"metric_{f}",
                   output="screen", parameters=[{"family": f}])
              for f in FAMILIES]
    return nodes


def generate_launch_description():
    return LaunchDescription([
        DeclareLaunchArgument("maneuver", default_value="combat_cycle"),
        DeclareLaunchArgument("aircraft", default_value="f99a"),
        DeclareLaunchArgument("bag", default_value="bags/launch-run"),
        DeclareLaunchArgument("dt_s", default_value="0.01"),
        DeclareLaunchArgument("mode", default_value="lockstep"),
        OpaqueFunction(function=_nodes),
    ])
