# Duke female occiput-C2 specimens loaded to failure in flexion or extension.
# NHTSA Biomechanics Database records of the Duke University series 'Bending responses of the human cervical spine'
# (female specimens, 1998-1999), as copied in github.com/pranavduraisamy/cervical-segmental-stiffness-ircobi
# @ 1108d28474aea025b2b3211e73938be23337a926, data/Nightingale2002/raw/extracted/bNNNNN/ (channel .006 and header .EV5 of
# each test). Reduced in this project by derive/duke_failure.py (method in its docstring); every per-test value is in
# the source record below, the summaries are their mean and sample SD (derived). The paper on this series was not read.

dataset: duke_failure_o_c2
title: "Duke female occiput-C2 specimens loaded to failure in flexion or extension (NHTSA raw records, reduced here): rotation from 5 to 10 Nm and peak moment (5 specimens per mode, mean +- SD)"
citations: [nhtsa_duke_bending, duraisamy2025]
specimens:
  n: 10
  type: "unembalmed female occiput-C2 specimens (donors B03-B16, aged 33-66 y, .EV5 BIO OCCUPANT records); each tested to failure once, in flexion or in extension; 15 records read, 5 left out (see note)"
setup:
  fixation: "occiput held in a halo / casting cup and C2 potted (the records mention halo fixation, fixation wires and casting cups); moment about the flexion-extension axis at the lower load cell (channel code YG NWM); angle from high-speed video (Kodak EM-2, 125 Hz). How the moment was applied and whether it is transferred to the occipital condyles is not in the records"
  load_type: "one failure test per specimen, dynamic: about 80 deg/s from the first frame to the peak moment (frames to peak / 125 Hz, derived here), so viscous stiffening is in the data and not in the quasi-static model"
  load_levels: "to failure: 19.0-78.8 Nm"
sign_convention: "Each record is signed by its own axes; the reduction signs moment and angle positive in the loading direction, and every compared value is a magnitude (rotation increment, peak moment); mode flexion / extension names the direction (ours: +FLX / -FLX)."
how_obtained: "derive/duke_failure.py on the raw records: channel 6 = angle (deg) against moment (N m), one row per video frame; a leading 0 0 placeholder row dropped; failure = the largest moment; rotation at 5 / 10 Nm = the first upward crossing, linear between frames; compared: the rotation from the 5 to the 10 Nm crossing and the peak moment, mean and sample SD (n - 1) per mode. The rotations at 5 and 10 Nm themselves are listed in the source record and not compared: they count from the first video frame, which is not a neutral posture (in extension the specimens reach 5 Nm after 2.3 deg, where the same laboratory's male O-C2 flexibility specimens (nightingale2007, quasi-static) extend 18.8 deg at 1 Nm). The model is read on the seed C0-C1-C2 segment paths (C2 fixed, moment on C0, gravity off), which go on past 20 Nm to 80 Nm or their collapse: the C0-C2 rotation between its 5 and 10 Nm steps, and the load step at which its first element fails"
confidence: low
role: validation
gate: soft
gate_rationale: "Soft (reported, never gated): low confidence. The tests are dynamic (about 80 deg/s) while the model is quasi-static; where the moment acts relative to the specimen is not in the records; several failures went through the fixation; the reduction is this project's own, of a third-party copy of the records. The specimens' peak moment is the strength of the whole specimen, the model's value its first element failure."
substitutes: "None: the seed has no large-load occiput-C2 comparison"
note: "Left out, their records naming a failure of the fixation and no injury of the specimen: b06385 (halo fixation failed; a retest), b06457 (yielding of the fixation wires), b06463 (halo fixation failed), b06489 (no injury), b06491 (fixation wires pulled out). Kept with their test comments: b06363 and b06471 (C2-C3 fused; C2 is potted), b06371 and b06377 (contact between the casting cup and the skull base or maxilla), b06353 (fused occipital condyles), b04426 (casting failure, with a hangman's fracture). Same laboratory as nightingale2007 O-C2 (male; hard validation here): other specimens (female) and another test (dynamic, to failure)."
sources:
  duke_failure_reduction:
    citation: nhtsa_duke_bending
    method: derived
    detail: "derive/duke_failure.py on the NHTSA records (copy @ 1108d28, data/Nightingale2002/raw/extracted/bNNNNN/bNNNNN.006 and .EV5), per test, magnitudes in the loading direction: b04391 C0-C2 flexion: peak 78.78 Nm at 33.19 deg, 4.75 deg at 5 Nm, 25.20 deg at 10 Nm (from the first frame); b06363 C0-C2 flexion: peak 27.15 Nm at 45.14 deg, 9.34 deg at 5 Nm, 16.36 deg at 10 Nm (from the first frame); b06371 C0-C2 flexion: peak 54.32 Nm at 34.50 deg, 23.94 deg at 5 Nm, 26.29 deg at 10 Nm (from the first frame); b06385 C0-C2 flexion: peak 23.77 Nm at 37.63 deg, 18.17 deg at 5 Nm, 27.22 deg at 10 Nm (from the first frame) [left out: record: HALO-FIXATION FAILED]; b06471 C0-C2 flexion: peak 32.89 Nm at 47.31 deg, 13.77 deg at 5 Nm, 25.04 deg at 10 Nm (from the first frame); b06479 C0-C2 flexion: peak 18.99 Nm at 43.04 deg, 24.18 deg at 5 Nm, 32.50 deg at 10 Nm (from the first frame); b04426 C0-C2 extension: peak 34.46 Nm at 16.50 deg, 0.66 deg at 5 Nm, 1.38 deg at 10 Nm (from the first frame); b04908 C0-C2 extension: peak 30.03 Nm at 15.50 deg, 1.84 deg at 5 Nm, 3.17 deg at 10 Nm (from the first frame); b06353 C0-C2 extension: peak 48.66 Nm at 27.60 deg, 3.03 deg at 5 Nm, 4.35 deg at 10 Nm (from the first frame); b06377 C0-C2 extension: peak 65.51 Nm at 26.03 deg, 3.51 deg at 5 Nm, 6.96 deg at 10 Nm (from the first frame); b06457 C0-C2 extension: peak 43.26 Nm at 37.08 deg, 4.02 deg at 5 Nm, 9.81 deg at 10 Nm (from the first frame) [left out: record: YIELDING OF THE FIXATION WIRES]; b06463 C0-C2 extension: peak 52.55 Nm at 35.14 deg, 3.90 deg at 5 Nm, 8.09 deg at 10 Nm (from the first frame) [left out: record: HALO FIXATION FAILED]; b06487 C0-C2 extension: peak 42.76 Nm at 27.85 deg, 2.48 deg at 5 Nm, 5.34 deg at 10 Nm (from the first frame); b06489 C0-C2 extension: peak 57.46 Nm at 35.38 deg, 2.85 deg at 5 Nm, 9.76 deg at 10 Nm (from the first frame) [left out: record: NO INJURY]; b06491 C0-C2 extension: peak 47.05 Nm at 22.72 deg, 1.93 deg at 5 Nm, 4.77 deg at 10 Nm (from the first frame) [left out: record: FIXATION WIRES PULLED OUT]."
    confidence: low
    secondary: false
series:
  - id: "C0-C2_extension_rotation_5_to_10"
    quantity: rotation_change
    level: "C0-C2"
    mode: extension
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_failure_reduction
    note: "rotation from the 5 Nm to the 10 Nm crossing (x = the upper moment), a magnitude; mean and sample SD of 5 tests (b04426, b04908, b06353, b06377, b06487)"
    points:
      - {x: 10.0, mean: 1.936, sd: 1.158, label: "5-10 Nm"}
  - id: "C0-C2_extension_failure_moment"
    quantity: failure_moment
    level: "C0-C2"
    mode: extension
    kind: mean_sd
    x_label: index
    x_unit: "1"
    y_unit: "Nm"
    src: duke_failure_reduction
    note: "largest moment of each test, a magnitude; mean and sample SD of the same 5 tests. Model: the load step of the first element failure on the C0-C1-C2 -FLX path"
    points:
      - {x: 0, mean: 44.285, sd: 13.893}
  - id: "C0-C2_flexion_rotation_5_to_10"
    quantity: rotation_change
    level: "C0-C2"
    mode: flexion
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_failure_reduction
    note: "rotation from the 5 Nm to the 10 Nm crossing (x = the upper moment), a magnitude; mean and sample SD of 5 tests (b04391, b06363, b06371, b06471, b06479)"
    points:
      - {x: 10.0, mean: 9.878, sd: 6.723, label: "5-10 Nm"}
  - id: "C0-C2_flexion_failure_moment"
    quantity: failure_moment
    level: "C0-C2"
    mode: flexion
    kind: mean_sd
    x_label: index
    x_unit: "1"
    y_unit: "Nm"
    src: duke_failure_reduction
    note: "largest moment of each test, a magnitude; mean and sample SD of the same 5 tests. Model: the load step of the first element failure on the C0-C1-C2 +FLX path"
    points:
      - {x: 0, mean: 42.426, sd: 24.168}
