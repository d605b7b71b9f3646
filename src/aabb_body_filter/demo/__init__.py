"""The demo: a walking hexapod, its joint states, a simulated lidar and the report scoring the filter."""
