import glob

from setuptools import find_packages, setup

package_name = 'pam_controller'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # the parameter files live in the workspace's config/ (one place for people to edit)
        # controller.yaml is the 1 kHz design; controller_<rate>hz.yaml the other rates'
        ('share/' + package_name + '/config', sorted(glob.glob('../../config/controller*.yaml'))),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='PAM positioning maintainers',
    maintainer_email='maintainers@pam-positioning.org',
    description=(
        "The reaching/following controller of the paper (feed-forward S, Compensator D, "
        "C_PV, PID, acceleration feedback), its baselines, and controller_node."
    ),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'controller_node = pam_controller.controller_node:main',
            'calibrate = pam_controller.calibration.node:main',
        ],
        # the controller that sim_node and driver_node host (pam_common.hosting)
        'pam.hosted_controllers': [
            'paper = pam_controller.hosted:PaperController',
        ],
    },
)
