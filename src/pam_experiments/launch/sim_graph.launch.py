"""The simulator graph, for a full ROS 2 install:

    ros2 launch pam_experiments sim_graph.launch.py [variant:=pid] [clock_mode:=realtime] \
        [rate:=10000.0] [controller:=external|hosted] [thread_priority:=50] [bag:=bags/x] \
        [sim_cpu:=1 controller_cpu:=0]

sim_node (plant from config/plant.yaml), the controller (controller_node with
the installed design for the rate, or hosted inside sim_node) and the
recorder; in lockstep the controller and the recorder run on sim time.
In real time over the topics, sim_cpu and controller_cpu put the two loop
processes' threads on CPUs of their own (cpu_affinity; docs/realtime.md).
Command targets on /pam/target, or run the protocol with
`ros2 run pam_experiments positioning_runner --ros-args -p use_sim_time:=true`.
On machines without `ros2 launch`, `make positioning` starts the same
processes (pam_experiments.cli.positioning).
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution, PythonExpression
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue
from launch_ros.substitutions import FindPackageShare


def generate_launch_description():
    variant = LaunchConfiguration('variant')
    rate = LaunchConfiguration('rate')
    clock_mode = LaunchConfiguration('clock_mode')
    bag = LaunchConfiguration('bag')
    controller = LaunchConfiguration('controller')
    priority = ParameterValue(LaunchConfiguration('thread_priority'), value_type=int)
    sim_cpu = ParameterValue(LaunchConfiguration('sim_cpu'), value_type=int)
    controller_cpu = ParameterValue(LaunchConfiguration('controller_cpu'), value_type=int)
    sim_time = ParameterValue(
        PythonExpression(["'", clock_mode, "' == 'lockstep'"]), value_type=bool
    )
    return LaunchDescription(
        [
            DeclareLaunchArgument(
                'variant',
                default_value='proposed',
                description='proposed, pid or proposed_linear_d',
            ),
            DeclareLaunchArgument('rate', default_value='1000.0', description='sample rate [Hz]'),
            DeclareLaunchArgument(
                'clock_mode', default_value='lockstep', description='lockstep or realtime'
            ),
            DeclareLaunchArgument(
                'bag', default_value='bags/sim_graph', description='new bag folder'
            ),
            DeclareLaunchArgument(
                'controller',
                default_value='external',
                description='external (controller_node) or hosted (inside sim_node)',
            ),
            DeclareLaunchArgument(
                'thread_priority',
                default_value='50',
                description='SCHED_FIFO priority of the loop threads (0: normal)',
            ),
            DeclareLaunchArgument(
                'sim_cpu',
                default_value='-1',
                description='CPU of sim_node\'s loop threads (-1: any)',
            ),
            DeclareLaunchArgument(
                'controller_cpu',
                default_value='-1',
                description='CPU of controller_node\'s sample path (-1: any)',
            ),
            Node(
                package='pam_sim',
                executable='sim_node',
                output='screen',
                parameters=[
                    PathJoinSubstitution([FindPackageShare('pam_sim'), 'config', 'plant.yaml']),
                    {
                        'rate': ParameterValue(rate, value_type=float),
                        'clock_mode': clock_mode,
                        'controller': controller,
                        'variant': variant,
                        'thread_priority': priority,
                        'cpu_affinity': sim_cpu,
                    },
                ],
            ),
            Node(
                package='pam_controller',
                executable='controller_node',
                output='screen',
                condition=IfCondition(PythonExpression(["'", controller, "' == 'external'"])),
                parameters=[
                    {
                        # empty: the installed design for the rate
                        'config_file': '',
                        'variant': variant,
                        'sample_rate': ParameterValue(rate, value_type=float),
                        'use_sim_time': sim_time,
                        'thread_priority': priority,
                        'cpu_affinity': controller_cpu,
                    },
                ],
            ),
            Node(
                package='pam_recording',
                executable='recorder',
                output='screen',
                parameters=[{'bag': bag, 'use_sim_time': sim_time}],
            ),
        ]
    )
