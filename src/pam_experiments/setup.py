from glob import glob

from setuptools import find_packages, setup

package_name = 'pam_experiments'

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
    description='Protocol runners, offline kernels, bag analysis and benchmarks of the PAM graph.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'positioning_runner = pam_experiments.nodes.positioning_runner:main',
            'tracking_runner = pam_experiments.nodes.tracking_runner:main',
            'analyze = pam_experiments.cli.analyze:main',
            'calibrate_sim = pam_experiments.cli.calibrate_sim:main',
            'table2 = pam_experiments.cli.table2:main',
        ],
    },
)
