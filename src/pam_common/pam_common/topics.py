"""Names of the topic contract (design brief section 2), in one place."""

ENCODER = '/pam/encoder'
PRESSURE_1 = '/pam/pressure_1'
PRESSURE_2 = '/pam/pressure_2'
PRESSURES = (PRESSURE_1, PRESSURE_2)
VALVE_COMMAND = '/pam/valve_command'
TARGET = '/pam/target'
CONTROLLER_STATE = '/pam/controller_state'
ESTOP = '/pam/estop'
RECORDER_PROGRESS = '/pam/recorder/progress'
EXPERIMENT_EVENTS = '/pam/experiment/events'
EXPERIMENT_PARAMETERS = '/pam/experiment/parameters'
DIAGNOSTICS = '/diagnostics'
CLOCK = '/clock'
MOVE_TO = 'move_to'
TRAJECTORY = '/pam/trajectory'  # pam_msgs/Trajectory: follow it (tracking)
FOLLOW_TRAJECTORY = 'follow_trajectory'  # the action: follow, hold, report the errors
SAMPLES = '/pam/samples'  # pam_msgs/SampleBlock: every loop sample, in blocks
VALVE_OWNER = '/pam/valve_owner'  # std_msgs/String (latched): who the valve takes commands from
DISTURBANCE = '/pam/disturbance'  # std_msgs/Float64 [N]: external force on the simulated mover
