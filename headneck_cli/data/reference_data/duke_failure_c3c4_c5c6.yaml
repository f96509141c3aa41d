# Duke female C3-C4 and C5-C6 motion segments loaded to failure in flexion or extension.
# NHTSA Biomechanics Database records of the Duke University series 'Bending responses of the human cervical spine'
# (female specimens, 1998-1999), as copied in github.com/pranavduraisamy/cervical-segmental-stiffness-ircobi
# @ 1108d28474aea025b2b3211e73938be23337a926, data/Nightingale2002/raw/extracted/bNNNNN/ (channel .006 and header .EV5 of
# each test). Reduced in this project by derive/duke_failure.py (method in its docstring); every per-test value is in
# the source record below, the summaries are their mean and sample SD (derived). The paper on this series was not read.

dataset: duke_failure_c3c4_c5c6
title: "Duke female C3-C4 / C5-C6 motion segments loaded to failure in flexion or extension (NHTSA raw records, reduced here): rotation from 5 to 10 Nm and peak moment (4-6 specimens per level and mode, mean +- SD)"
citations: [nhtsa_duke_bending, duraisamy2025]
specimens:
  n: 19
  type: "unembalmed female cervical motion segments, C3-C4 and C5-C6 (donors B03-B16, aged 33-58 y, .EV5 BIO OCCUPANT records); each segment tested to failure once, in flexion or in extension; 21 records read, 2 left out (see note)"
setup:
  fixation: "segment potted at both ends (the records mention castings and fixation holes); moment about the flexion-extension axis at the lower six-axis load cell (GSE-6607-00, channel code NEKL YG NWM); angle from high-speed video (Kodak EM-2, 125 Hz, channel code YG DEG). How the moment was applied and whether it is transferred to the segment centre is not in the records"
  load_type: "one failure test per specimen, dynamic: about 80 deg/s from the first frame to the peak moment (frames to peak / 125 Hz, derived here), so viscous stiffening is in the data and not in the quasi-static model"
  load_levels: "to failure: 11.7-34.2 Nm"
sign_convention: "Each record is signed by its own axes; the reduction signs moment and angle positive in the loading direction, and every compared value is a magnitude (rotation increment, peak moment); mode flexion / extension names the direction (ours: +FLX / -FLX)."
how_obtained: "derive/duke_failure.py on the raw records: channel 6 = angle (deg) against moment (N m), one row per video frame; a leading 0 0 placeholder row dropped; failure = the largest moment; rotation at 5 / 10 Nm = the first upward crossing, linear between frames; compared: the rotation from the 5 to the 10 Nm crossing and the peak moment, mean and sample SD (n - 1) per mode. The rotations at 5 and 10 Nm themselves are listed in the source record and not compared: they count from the first video frame, which is not a neutral posture (in extension the specimens reach 5 Nm after 3.8 / 2.4 deg, less than the quasi-static specimens of winkelstein2000 at 3 Nm (5.3 / 5.2 deg) and of panjabi2001 at 1 Nm (3.2 / 4.5 deg)). The model is read on the seed C3-C4 / C5-C6 segment paths (lower vertebra fixed, pure moment, seed 7.1.1), which go on past 20 Nm to 80 Nm or their collapse: the rotation between its 5 and 10 Nm steps, and the load step at which its first element fails (the segment carries on after it: the disc has no failure law)"
confidence: low
role: validation
gate: soft
gate_rationale: "Soft (reported, never gated): low confidence. The tests are dynamic (about 80 deg/s) while the model is quasi-static; where the moment acts relative to the specimen is not in the records; several failures went through the fixation; the reduction is this project's own, of a third-party copy of the records. The specimens' peak moment is the strength of the whole specimen, the model's value its first element failure."
substitutes: "None: the seed checks its segments beyond 3.5 Nm only against White & Panjabi's ROM values (15 / 20 deg at C3-C4 / C5-C6, literature_quoted_by_seed); this is specimen data beyond 3.5 Nm"
note: "Left out: b04393 (record: casting failure, no injury) and b04428 (C3-C4 flexion: the moment stops at 9.0 Nm after 7.0 deg, stays at 7-9 Nm to 32 deg, then rises to 17.8 Nm; the ligaments were disrupted before that late rise). b04430 has its two columns swapped (its second column runs monotonically from -6.1 to -20.9): read back. The peak moment includes failures through the fixation (8 of 19 records), which bound the segment's strength from below. Same laboratory as nightingale2007 (male C4-C5 / C6-C7, calibration here); the male failure tests of the same database are not used (the same specimens as that calibration set)."
sources:
  duke_failure_reduction:
    citation: nhtsa_duke_bending
    method: derived
    detail: "derive/duke_failure.py on the NHTSA records (copy @ 1108d28, data/Nightingale2002/raw/extracted/bNNNNN/bNNNNN.006 and .EV5), per test, magnitudes in the loading direction: b04393 C3-C4 extension: peak 14.89 Nm at 18.55 deg, 1.97 deg at 5 Nm, 6.53 deg at 10 Nm (from the first frame) [left out: record: CASTING FAILURE-NO INJURY]; b04910 C3-C4 extension: peak 15.15 Nm at 8.18 deg, 1.33 deg at 5 Nm, 3.32 deg at 10 Nm (from the first frame); b06365 C3-C4 extension: peak 28.27 Nm at 15.90 deg, 3.96 deg at 5 Nm, 5.93 deg at 10 Nm (from the first frame); b06379 C3-C4 extension: peak 14.96 Nm at 13.86 deg, 4.82 deg at 5 Nm, 8.48 deg at 10 Nm (from the first frame); b06465 C3-C4 extension: peak 25.84 Nm at 33.27 deg, 3.38 deg at 5 Nm, 6.96 deg at 10 Nm (from the first frame); b06473 C3-C4 extension: peak 19.33 Nm at 34.45 deg, 5.71 deg at 5 Nm, 13.16 deg at 10 Nm (from the first frame); b04428 C3-C4 flexion: peak 17.84 Nm at 30.50 deg, 3.57 deg at 5 Nm, 28.68 deg at 10 Nm (from the first frame) [left out: moment plateau 7-9 N m from 7 to 32 deg, then a late rise (disrupted before its peak)]; b06348 C3-C4 flexion: peak 14.64 Nm at 17.92 deg, 11.19 deg at 5 Nm, 14.75 deg at 10 Nm (from the first frame); b06451 C3-C4 flexion: peak 12.69 Nm at 12.13 deg, 6.67 deg at 5 Nm, 10.86 deg at 10 Nm (from the first frame); b06459 C3-C4 flexion: peak 11.73 Nm at 16.15 deg, 8.93 deg at 5 Nm, 13.42 deg at 10 Nm (from the first frame); b06481 C3-C4 flexion: peak 18.59 Nm at 18.42 deg, 5.87 deg at 5 Nm, 8.67 deg at 10 Nm (from the first frame); b04430 C5-C6 extension: peak 12.31 Nm at 11.04 deg, 3.76 deg at 5 Nm, 8.41 deg at 10 Nm (from the first frame); b06453 C5-C6 extension: peak 15.95 Nm at 19.34 deg, 1.97 deg at 5 Nm, 6.21 deg at 10 Nm (from the first frame); b06461 C5-C6 extension: peak 30.30 Nm at 27.40 deg, 1.86 deg at 5 Nm, 4.31 deg at 10 Nm (from the first frame); b06483 C5-C6 extension: peak 24.22 Nm at 34.47 deg, 2.04 deg at 5 Nm, 6.70 deg at 10 Nm (from the first frame); b04395 C5-C6 flexion: peak 17.20 Nm at 19.68 deg, 12.62 deg at 5 Nm, 15.55 deg at 10 Nm (from the first frame); b04912 C5-C6 flexion: peak 15.95 Nm at 11.78 deg, 3.07 deg at 5 Nm, 6.81 deg at 10 Nm (from the first frame); b06367 C5-C6 flexion: peak 34.16 Nm at 27.25 deg, 9.33 deg at 5 Nm, 11.51 deg at 10 Nm (from the first frame); b06381 C5-C6 flexion: peak 18.91 Nm at 21.60 deg, 10.24 deg at 5 Nm, 13.63 deg at 10 Nm (from the first frame); b06467 C5-C6 flexion: peak 13.65 Nm at 18.52 deg, 8.71 deg at 5 Nm, 14.10 deg at 10 Nm (from the first frame); b06475 C5-C6 flexion: peak 20.89 Nm at 39.17 deg, 13.05 deg at 5 Nm, 18.04 deg at 10 Nm (from the first frame)."
    confidence: low
    secondary: false
series:
  - id: "C3-C4_extension_rotation_5_to_10"
    quantity: rotation_change
    level: "C3-C4"
    mode: extension
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_failure_reduction
    note: "rotation from the 5 Nm to the 10 Nm crossing (x = the upper moment), a magnitude; mean and sample SD of 5 tests (b04910, b06365, b06379, b06465, b06473)"
    points:
      - {x: 10.0, mean: 3.73, sd: 2.235, label: "5-10 Nm"}
  - id: "C3-C4_extension_failure_moment"
    quantity: failure_moment
    level: "C3-C4"
    mode: extension
    kind: mean_sd
    x_label: index
    x_unit: "1"
    y_unit: "Nm"
    src: duke_failure_reduction
    note: "largest moment of each test, a magnitude; mean and sample SD of the same 5 tests. Model: the load step of the first element failure on the C3-C4 / C5-C6 -FLX path"
    points:
      - {x: 0, mean: 20.71, sd: 6.109}
  - id: "C3-C4_flexion_rotation_5_to_10"
    quantity: rotation_change
    level: "C3-C4"
    mode: flexion
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_failure_reduction
    note: "rotation from the 5 Nm to the 10 Nm crossing (x = the upper moment), a magnitude; mean and sample SD of 4 tests (b06348, b06451, b06459, b06481)"
    points:
      - {x: 10.0, mean: 3.759, sd: 0.748, label: "5-10 Nm"}
  - id: "C3-C4_flexion_failure_moment"
    quantity: failure_moment
    level: "C3-C4"
    mode: flexion
    kind: mean_sd
    x_label: index
    x_unit: "1"
    y_unit: "Nm"
    src: duke_failure_reduction
    note: "largest moment of each test, a magnitude; mean and sample SD of the same 4 tests. Model: the load step of the first element failure on the C3-C4 / C5-C6 +FLX path"
    points:
      - {x: 0, mean: 14.414, sd: 3.037}
  - id: "C5-C6_extension_rotation_5_to_10"
    quantity: rotation_change
    level: "C5-C6"
    mode: extension
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_failure_reduction
    note: "rotation from the 5 Nm to the 10 Nm crossing (x = the upper moment), a magnitude; mean and sample SD of 4 tests (b04430, b06453, b06461, b06483)"
    points:
      - {x: 10.0, mean: 4.001, sd: 1.05, label: "5-10 Nm"}
  - id: "C5-C6_extension_failure_moment"
    quantity: failure_moment
    level: "C5-C6"
    mode: extension
    kind: mean_sd
    x_label: index
    x_unit: "1"
    y_unit: "Nm"
    src: duke_failure_reduction
    note: "largest moment of each test, a magnitude; mean and sample SD of the same 4 tests. Model: the load step of the first element failure on the C3-C4 / C5-C6 -FLX path"
    points:
      - {x: 0, mean: 20.695, sd: 8.114}
  - id: "C5-C6_flexion_rotation_5_to_10"
    quantity: rotation_change
    level: "C5-C6"
    mode: flexion
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_failure_reduction
    note: "rotation from the 5 Nm to the 10 Nm crossing (x = the upper moment), a magnitude; mean and sample SD of 6 tests (b04395, b04912, b06367, b06381, b06467, b06475)"
    points:
      - {x: 10.0, mean: 3.769, sd: 1.223, label: "5-10 Nm"}
  - id: "C5-C6_flexion_failure_moment"
    quantity: failure_moment
    level: "C5-C6"
    mode: flexion
    kind: mean_sd
    x_label: index
    x_unit: "1"
    y_unit: "Nm"
    src: duke_failure_reduction
    note: "largest moment of each test, a magnitude; mean and sample SD of the same 6 tests. Model: the load step of the first element failure on the C3-C4 / C5-C6 +FLX path"
    points:
      - {x: 0, mean: 20.127, sd: 7.308}
