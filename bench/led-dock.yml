# bench_led_dock's config for docs/led-monocular.md's "In the loop": the LED pipeline's area limit at 1 px. At
# the default 3 px the saturated cores of the lights at 2.5-3.5 m (1-2 px on the 477 px camera) are dropped and
# the marker is identified in few frames; the pipeline's thresholds are being tuned on the rendered sequences.
led:
  min_area_px: 1
