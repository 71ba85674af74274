"""Python package setup for catkin (catkin_python_setup)."""
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    packages=['omni_nav', 'omni_nav.core', 'omni_nav.sim', 'omni_nav.vesc',
              'omni_nav.ros', 'omni_nav.ros.nodes', 'omni_nav.tools'],
    package_dir={'': 'src'},
))
