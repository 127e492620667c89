<?xml version="1.0"?>
<opencv_storage>
<M1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    700. 0. 3.1950000000000000e+02 0. 700. 2.3950000000000000e+02 0. 0.
    1.</data></M1>
<D1 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -1.2000000000000000e-01 5.0000000000000003e-02
    5.0000000000000001e-04 -2.9999999999999997e-04 0.</data></D1>
<M2 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    702. 0. 321. 0. 702. 2.3850000000000000e+02 0. 0. 1.</data></M2>
<D2 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -1.1000000000000000e-01 5.0000000000000003e-02
    5.0000000000000001e-04 -2.9999999999999997e-04 0.</data></D2>
<R type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    9.9996192306417131e-01 0. 8.7265354983739347e-03 0. 1. 0.
    -8.7265354983739347e-03 0. 9.9996192306417131e-01</data></R>
<T type_id="opencv-matrix">
  <rows>3</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    -150. 5.0000000000000000e-01 1.</data></T>
<image_width>640</image_width>
<image_height>480</image_height>
</opencv_storage>
