# Ligament transection studies of the upper cervical spine (Yale biomechanics laboratory): how much motion a
# specimen gains when one ligament is cut. A test of each ligament's FUNCTION (which motion it restrains), independent
# of the curves' calibration: nothing in the model is fitted to these numbers.
# Source: the two papers' abstracts (read at the urls in citations.yaml); the values are quoted from them.

dataset: upper_cervical_transections
title: "Upper-cervical transections: tectorial membrane (Oda 1992) and alar ligaments (Panjabi 1991), occiput-C3 specimens to 1.5 N m"
citations: [oda1992, panjabi1991_alar]
specimens:
  n: null
  type: "fresh human cadaveric occiput-C3 specimens"
  note: "Oda 1992: 5 specimens (summary); Panjabi 1991: the number is not in the abstract"
setup:
  fixation: "C3 fixed, occiput loaded (both abstracts: occiput to C3, unconstrained three-dimensional motion)"
  load_type: "pure moments, flexibility protocol, intact then after sequential transection"
  load_levels: "up to 1.5 N m"
sign_convention: "All values are magnitudes (increases of motion); no signs to map. Panjabi 1991: the LEFT alar ligament was cut first (the model's alar_L, +y)."
how_obtained: "Quoted from the abstracts (method quoted); the papers' tables were not read."
confidence: medium
role: validation
gate: soft
gate_rationale: "Soft: abstract-level means without SD (Oda 1992: n = 5), and the model's set-up reproduces the experiment only approximately (gravity off, zero-load reference posture); reported only."
substitutes: "The seed compares no transection data; these stand beside Panjabi 2001 and Nightingale 2007 as a check of the upper-cervical ligaments' function."
sources:
  oda1992_summary:
    citation: oda1992
    method: quoted
    detail: "Oda et al. 1992, summary: transection of the tectorial membrane 'resulted in significant increases in flexion (6.7 deg, 28.4 %) and axial rotation (5.9 deg, 7.8 %) of C0-C1-C2 complex ... minimal changes in lateral bending (2.3 deg, 8.0 %) and no changes in extension (0.7 deg, 3.5 %)'. Whether flexion and extension are one-sided and axial rotation and lateral bending bilateral ranges is not stated (6.7 / 0.284 = 23.6 deg suggests one-sided flexion, 5.9 / 0.078 = 76 deg a bilateral axial rotation range); the relative increases used here do not depend on it for a left-right symmetric model."
    confidence: medium
  panjabi1991_abstract:
    citation: panjabi1991_alar
    method: quoted
    detail: "Panjabi et al. 1991, abstract: 'After transection of the left alar ligament, ranges of motion -- due to 1.5 Nm torque -- increased at both the C0-C1 and C1-C2 joints. Increases were small, on average 1.9 degrees to each side and at each level. Increases due to subsequent cutting of the right alar ligament were, on average, only 0.5 degrees and statistically not significant.'"
    confidence: medium
series:
  - id: "C0-C2_tectorial_cut_relative_increase"
    quantity: relative_change
    level: "C0-C2"
    mode: tectorial_membrane_cut
    kind: mean_only
    x_label: index
    x_unit: "1"
    y_unit: "%"
    src: oda1992_summary
    specimens: {n: 5, type: "fresh human cadaveric occiput-C3 specimens"}
    note: "C0-C1-C2 motion at 1.5 N m after / before the cut, minus 1; x = 0 flexion, 1 extension, 2 lateral bending, 3 axial rotation"
    points:
      - {x: 0, mean: 28.4, label: "flexion"}
      - {x: 1, mean: 3.5, label: "extension", note: "'no changes in extension'"}
      - {x: 2, mean: 8.0, label: "lateral bending", note: "'minimal changes in lateral bending'"}
      - {x: 3, mean: 7.8, label: "axial rotation"}
  - id: "C0-C1_C1-C2_alar_cut_axial_rotation_increase"
    quantity: rotation_change
    level: "C0-C1, C1-C2"
    mode: alar_ligament_cut_axial_rotation
    axis: AR
    kind: mean_only
    x_label: index
    x_unit: "1"
    y_unit: "deg"
    src: panjabi1991_abstract
    note: "Increase of axial rotation at 1.5 N m, averaged over both sides and the two joints; x = 0 after the left alar cut, 1 after the right one as well (its increase over the left cut alone)"
    points:
      - {x: 0, mean: 1.9, label: "left alar cut"}
      - {x: 1, mean: 0.5, label: "then the right alar cut", note: "'statistically not significant'"}
