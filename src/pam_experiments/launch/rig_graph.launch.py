"""The rig graph, for a full ROS 2 install:

    ros2 launch pam_experiments rig_graph.launch.py port:=/dev/ttyACM0 \
        [controller_file:=config/rig2.yaml] [bag:=bags/rig]

driver_node on the I/O board, controller_node (real time: no sim clock) and
the recorder. Run the protocol with
`ros2 run pam_experiments positioning --ros-args -p reset_service:=""`
(a rig has no plant reset: the runner waits settle_time at the start).
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackageShare


def generate_launch_description():
    rate = LaunchConfiguration('rate')
    return LaunchDescription(
        [
            DeclareLaunchArgument(
                'port', default_value='/dev/ttyACM0', description='the I/O board'
            ),
            DeclareLaunchArgument(
                'rate', default_value='1000.0', description='board sample rate [Hz]'
            ),
            DeclareLaunchArgument('safe_mode', default_value='hold', description='hold or vent'),
            DeclareLaunchArgument('variant', default_value='proposed'),
            DeclareLaunchArgument(
                'controller_file',
                default_value=PathJoinSubstitution(
                    [FindPackageShare('pam_controller'), 'config', 'controller.yaml']
                ),
                description='controller YAML, e.g. one written by calibrate',
            ),
            DeclareLaunchArgument(
                'bag', default_value='bags/rig_graph', description='new bag folder'
            ),
            Node(
                package='pam_driver',
                executable='driver_node',
                output='screen',
                parameters=[
                    {
                        'port': LaunchConfiguration('port'),
                        'rate': ParameterValue(rate, value_type=float),
                        'safe_mode': LaunchConfiguration('safe_mode'),
                    }
                ],
            ),
            Node(
                package='pam_controller',
                executable='controller_node',
                output='screen',
                parameters=[
                    LaunchConfiguration('controller_file'),
                    {
                        'variant': LaunchConfiguration('variant'),
                        'sample_rate': ParameterValue(rate, value_type=float),
                    },
                ],
            ),
            Node(
                package='pam_experiments',
                executable='recorder',
                output='screen',
                parameters=[{'bag': LaunchConfiguration('bag')}],
            ),
        ]
    )
