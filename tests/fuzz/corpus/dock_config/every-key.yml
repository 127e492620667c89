preset: defaults
backend: auto
device: ""
cpu_threads: 0
vehicle: ""
search:
  x_mm: [-400, 400]
  y_mm: [-200, 200]
  z_mm: [200, 1200]
  e_max: 0.5
ga:
  search: islands
  population: 60
  generations_per_frame: 9
  selection_rate: 0.6
  mutation_rate: 0.01
  bits: 12
  seed: 1
  frame_budget_ms: 25
  reseed_fraction: 0.5
  islands: 6
  island_restart_frames: 8
  leader_restart_frames: 4
  leader_generations: 18
  polish_rounds: 8
  pivot_rate: 0.3
  pivot_max_deg: 45
fitness:
  detect_threshold: 0.6
  ring_scale: 1.5
  definition: dualeye
  papers_reference_mm: 600
adaptation:
  enabled: true
  smoothing: 0.5
  hue_margin_deg: 10
  max_hue_shift_deg: 30
  sat_floor: 0.12
  val_floor: 0.04
  min_fitness: 0.35
  reset_frames: 15
refine:
  enabled: true
  max_iterations: 60
  step_mm: 1
  step_deg: 0.5
  hold_hidden_rotation: true
  hidden_score: 0.3
filter:
  enabled: false
  alpha: 0.5
  beta: 0.1
  rotation_alpha: 0.5
  gate_mm: 20
  gate_deg: 15
rig:
  T_H_cam:
    translation_mm: [0, 0, 0]
    rpy_deg: [0, 0, 0]
control:
  law: pid
  kp: [0.02, 0.02, 0.025, 0.05]
  ki: [0.002, 0.002, 0.002, 0.005]
  kd: [0.011, 0.023, 0.029, 0.066]
  onoff_threshold_mm: 5
  sta_beta: [1, 1, 1, 1]
  sta_k1: [0.006, 0.004, 0.006, 0.006]
  sta_k2: [0.001, 0.001, 0.002, 0.001]
  linearise_dead_band: true
  plugin:
    path: ""
    params: ""
  driver:
    path: ""
    params: ""
docking:
  servo:
    x_mm: 600
    y_mm: 0
    z_mm: -67
    yaw_deg: 0
  dock_x_mm: 350
  approach_mm_per_s: 40
  enter_error_mm: 20
  enter_hold_s: 0.165
  not_before_s: 0
  abort_error_mm: 35
  docked_x_error_mm: 15
  docked_yz_error_mm: 20
  docked_hold_s: 0.3
  docking_timeout_s: 20
  stay_s: 3
  launched_error_mm: 20
  lost_s: 0.5
  search_yaw_effort: 0.25
  search_sweep_s: 8
  search_timeout_s: 30
  stale_pose_s: 0.25
