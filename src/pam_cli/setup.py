from setuptools import find_packages, setup

package_name = 'pam_cli'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='PAM positioning maintainers',
    maintainer_email='maintainers@pam-positioning.org',
    description='pam: the command line of the graph (targets, moves, trajectories, state, '
    'faults, e-stop, the emulated board).',
    license='Apache-2.0',
    entry_points={'console_scripts': ['pam = pam_cli.main:main']},
)
