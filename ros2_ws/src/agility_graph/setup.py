from glob import glob

from setuptools import find_packages, setup

package_name = 'agility_graph'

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
    maintainer='agility maintainers',
    maintainer_email='agility@example.org',
    description=('The rclpy node graph over the ROS-free core and metric library '
                 '(flight dynamics, maneuver script, metric nodes, recorder, player, '
                 'launcher) and the agility command line.'),
    license='Apache-2.0',
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            'agility = agility_graph.cli.main:main',
            'flight_dynamics = agility_graph.nodes.flight_dynamics:main',
            'maneuver_script = agility_graph.nodes.maneuver_script:main',
            'metric = agility_graph.nodes.metric:main',
            'recorder = agility_graph.nodes.recorder:main',
            'player = agility_graph.nodes.player:main',
        ],
    },
)
