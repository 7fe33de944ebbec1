from glob import glob

from setuptools import find_packages, setup

package_name = 'agility_metrics'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    # data read through the package (importlib.resources), not through the source tree
    package_data={'agility_metrics': ['study/*.txt']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),

    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='agility maintainers',
    maintainer_email='agility@example.org',
    description=('ROS-free agility-metric functions, data reduction and studies, plus thin '
                 'metric nodes, recorder, player and the agility command line.'),
    license='Apache-2.0',
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            'agility = agility_metrics.cli.main:main',
            'metric_ta = agility_metrics.nodes.metric_node:main_ta',
            'metric_aa = agility_metrics.nodes.metric_node:main_aa',
            'metric_kalviste = agility_metrics.nodes.metric_node:main_kalviste',
            'metric_dorn = agility_metrics.nodes.metric_node:main_dorn',
            'metric_herbst = agility_metrics.nodes.metric_node:main_herbst',
            'metric_pa = agility_metrics.nodes.metric_node:main_pa',
            'recorder = agility_metrics.nodes.recorder:main',
            'player = agility_metrics.nodes.player:main',
        ],
    },
)
