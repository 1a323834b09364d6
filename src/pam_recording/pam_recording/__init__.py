"""pam_recording: rosbag2 recording of the PAM graph that accounts for every message.

The recorder node (bags any rosbag2 tool reads, written with rosbags), the bag
layout and reader, the loss accounting, and the rig launch file; it needs
pam_common and pam_msgs only, so a rig install records without the simulator.
"""
