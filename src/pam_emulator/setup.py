from setuptools import find_packages, setup

package_name = 'pam_emulator'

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
    description='board_emulator: the rig\'s I/O board on a pseudo-terminal, backed by the '
    'pam_sim model, with fault injection (a development tool, not part of a rig install).',
    license='Apache-2.0',
    entry_points={'console_scripts': ['board_emulator = pam_emulator.board_emulator:main']},
)
