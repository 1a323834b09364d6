"""The rig graph, for a full ROS 2 install:

    ros2 launch pam_recording rig_graph.launch.py port:=/dev/ttyACM0 [rate:=1000.0] \
        [controller:=hosted|external] [controller_file:=config/rig2.yaml] \
        [thread_priority:=50] [bag:=bags/rig]

driver_node on the I/O board and the recorder; the controller inside
driver_node's I/O thread (hosted, the default: as ros2_control runs a
controller beside its hardware) or as controller_node over the topics
(external, real time: no sim clock; its answers come later, see
docs/realtime.md). An empty
controller_file takes the installed design for the rate
(config/controller_<rate>hz.yaml, controller.yaml at 1 kHz): a 1 kHz file
at another rate is refused, so the default follows the rate. The loop
threads run SCHED_FIFO at thread_priority (0: normal scheduling), as
ros2_control_node's update thread. Run the protocol with
`ros2 run pam_experiments positioning_runner --ros-args -p reset_service:=""`
where pam_experiments is installed (a rig has no plant reset: the runner
waits settle_time at the start); this launch needs pam_driver,
pam_controller, pam_recording and pam_common only.
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration, PythonExpression
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue


def generate_launch_description():
    rate = LaunchConfiguration('rate')
    controller = LaunchConfiguration('controller')
    priority = ParameterValue(LaunchConfiguration('thread_priority'), value_type=int)
    external = PythonExpression(["'", controller, "' == 'external'"])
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
                'controller',
                default_value='hosted',
                description='hosted (inside driver_node) or external (controller_node)',
            ),
            DeclareLaunchArgument(
                'controller_file',
                default_value='',
                description='controller YAML (e.g. written by calibrate); empty: the '
                'installed design for the rate',
            ),
            DeclareLaunchArgument(
                'thread_priority',
                default_value='50',
                description='SCHED_FIFO priority of the loop threads (0: normal)',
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
                        'controller': controller,
                        'controller_config': LaunchConfiguration('controller_file'),
                        'variant': LaunchConfiguration('variant'),
                        'thread_priority': priority,
                    }
                ],
            ),
            Node(
                package='pam_controller',
                executable='controller_node',
                output='screen',
                condition=IfCondition(external),
                parameters=[
                    {
                        'config_file': LaunchConfiguration('controller_file'),
                        'variant': LaunchConfiguration('variant'),
                        'sample_rate': ParameterValue(rate, value_type=float),
                        'thread_priority': priority,
                    },
                ],
            ),
            Node(
                package='pam_recording',
                executable='recorder',
                output='screen',
                parameters=[{'bag': LaunchConfiguration('bag')}],
            ),
        ]
    )
