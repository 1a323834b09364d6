from glob import glob

from setuptools import find_packages, setup

package_name = 'pam_recording'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='PAM positioning maintainers',
    maintainer_email='maintainers@pam-positioning.org',
    description='The recorder of the PAM graph (rosbag2 bags that account for every message) '
    'and the rig launch file; needs no simulator.',
    license='Apache-2.0',
    entry_points={'console_scripts': ['recorder = pam_recording.recorder_node:main']},
)
