from setuptools import find_packages, setup

package_name = 'agility_metrics'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    # data read through the package (importlib.resources), not through the source tree
    package_data={'agility_metrics': ['study/*.txt', 'sweep/specs/*.yaml',
                                      'reduction/examples/*.yaml',
                                      'reduction/examples/*.md']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='agility maintainers',
    maintainer_email='agility@example.org',
    description=('ROS-free agility-metric library, bag I/O and offline analysis '
                 '(data reduction, the thesis study, envelope charts).'),
    license='Apache-2.0',
    tests_require=['pytest'],
)
