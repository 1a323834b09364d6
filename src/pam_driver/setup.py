from setuptools import find_packages, setup

package_name = 'pam_driver'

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
    description=(
        "The rig driver: unit conversions between the I/O board and SI, and (with its "
        "backend) the driver node that owns the rig's safety."
    ),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'driver_node = pam_driver.driver_node:main',
        ],
    },
)
