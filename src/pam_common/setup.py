from setuptools import find_packages, setup

package_name = 'pam_common'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # the opt-in Fast DDS profiles: a real-time graph's receiving threads, and
        # UDP over loopback without shared memory (docs/realtime.md)
        (
            'share/' + package_name + '/config',
            ['../../config/fastdds_realtime.xml', '../../config/fastdds_loopback_udp.xml'],
        ),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='PAM positioning maintainers',
    maintainer_email='maintainers@pam-positioning.org',
    description='What every PAM node shares: topic names, QoS, stamps, message builders, '
    'parameter schemas, diagnostics, run_node, the paper\'s published figures.',
    license='Apache-2.0',
    entry_points={'console_scripts': []},
)
