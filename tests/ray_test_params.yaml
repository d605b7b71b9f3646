# The filters' ray test in tests/ray_test.test (the test node reads them too).
scan_duration: 0.0
shadow_test: true
max_shadow_distance: 0.5   # m
range_tolerance: 0.05      # m
beam_divergence: 0.0       # a crisp ray and the exact model: the geometry below is exact
ray_padding: 0.0
sensor_frame: sensor_mount
