preset: papers
vehicle: papers-rov
control: {law: p}
docking: {servo: {x_mm: 700}, not_before_s: 5}
