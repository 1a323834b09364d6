from setuptools import find_packages, setup

package_name = 'pam_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # the parameter files live in the workspace's config/ (one place for people to edit)
        ('share/' + package_name + '/config', ['../../config/plant.yaml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='PAM positioning maintainers',
    maintainer_email='maintainers@pam-positioning.org',
    description=(
        "The nonlinear model of the paper's PAM rig (valve, nozzle flow, pressure "
        "dynamics, muscle force, friction, sensors) as a library and as sim_node, a "
        "drop-in replacement for the rig driver."
    ),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'sim_node = pam_sim.sim_node:main',
        ],
    },
)
