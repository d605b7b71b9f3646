# Used by catkin_python_setup(); not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["aabb_body_filter", "aabb_body_filter.demo"], package_dir={"": "src"}))
