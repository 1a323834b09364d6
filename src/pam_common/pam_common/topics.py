"""Names of the topic contract (design brief section 2), in one place.

Relative, so that a namespace moves a whole graph (`--ros-args -r __ns:=/rig2`
on every node, `pam --namespace /rig2`): without one they resolve to the
contract's /pam/... names. /diagnostics and /clock are the standard absolute
topics. Bags name the topics as an un-namespaced graph does (BAG_NAMES).
"""

ENCODER = 'pam/encoder'
PRESSURE_1 = 'pam/pressure_1'
PRESSURE_2 = 'pam/pressure_2'
PRESSURES = (PRESSURE_1, PRESSURE_2)
VALVE_COMMAND = 'pam/valve_command'
TARGET = 'pam/target'
CONTROLLER_STATE = 'pam/controller_state'
ESTOP = 'pam/estop'
RECORDER_PROGRESS = 'pam/recorder/progress'
RECORDER_EVENTS_RECEIVED = 'pam/recorder/events_received'
EXPERIMENT_EVENTS = 'pam/experiment/events'
EXPERIMENT_PARAMETERS = 'pam/experiment/parameters'
DIAGNOSTICS = '/diagnostics'
CLOCK = '/clock'
MOVE_TO = 'move_to'
TRAJECTORY = 'pam/trajectory'  # pam_msgs/Trajectory: follow it (tracking)
FOLLOW_TRAJECTORY = 'follow_trajectory'  # the action: follow, hold, report the errors
SAMPLES = 'pam/samples'  # pam_msgs/SampleBlock: every loop sample, in blocks
VALVE_OWNER = 'pam/valve_owner'  # std_msgs/String (latched): who the valve takes commands from
DISTURBANCE = 'pam/disturbance'  # std_msgs/Float64 [N]: external force on the simulated mover


def subscription_name(bag_name: str) -> str:
    """The name to subscribe to for a bag's topic ('/pam/encoder' -> 'pam/encoder')."""
    return bag_name[1:] if bag_name.startswith('/pam/') else bag_name
