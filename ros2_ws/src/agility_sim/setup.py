from glob import glob

from setuptools import find_packages, setup

package_name = 'agility_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    # bundled aircraft files, found beside the module (agility_sim.aircraft.BUNDLED_DIR)
    package_data={'agility_sim': ['aircraft/*.yaml', 'aircraft/*.md']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/aircraft',
         glob('agility_sim/aircraft/*.yaml') + glob('agility_sim/aircraft/*.md')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='agility maintainers',
    maintainer_email='agility@example.org',
    description=('ROS-free 3-DOF point-mass flight-dynamics core (atmosphere, aircraft data, '
                 'equations of motion, maneuvers, the maneuver card).'),
    license='Apache-2.0',
    tests_require=['pytest'],
)
