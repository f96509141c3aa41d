# Duke University female flexibility tests (C3-C4, C5-C6 and occiput-C2 specimens, quasi-static flexion and extension,
# 1998-1999): NHTSA Biomechanics Database records as copied in github.com/pranavduraisamy/cervical-segmental-stiffness-ircobi
# @ 1108d28474aea025b2b3211e73938be23337a926, data/Nightingale2002/raw/extracted/bNNNNN/ (channel .001 and header .EV5 of
# each test). Reduced in this project by derive/duke_flexibility.py (method in its docstring); every per-test value is in
# the source record below, the summaries are their mean and sample SD (derived). The paper on this series was not read.

dataset: duke_flexibility_female
title: "Duke female C3-C4, C5-C6 and occiput-C2 flexibility tests (NHTSA raw records, reduced here): rotation at 2 and 3 Nm of flexion and extension (11-13 specimens per level, mean +- SD)"
citations: [nhtsa_duke_bending, duraisamy2025]
specimens:
  n: 35
  type: "unembalmed female specimens (donors B03-B17, aged 33-66 y): 11 C3-C4 and 11 C5-C6 motion segments and 13 occiput-C2 specimens with usable records (15 read; 2 left out, see note); the same specimens were then tested to failure (duke_failure_c3c4_c5c6, duke_failure_o_c2)"
setup:
  fixation: "specimen potted at both ends (occiput-C2: occiput in a halo / casting cup), the lower end on a six-axis load cell; moment about the flexion-extension axis (channel code YG NWM); angle from video (channel code YG DEG)"
  load_type: "flexibility test: one rotation per applied load, about 6 loads each way from the neutral point (0, 0) in the records; quasi-static (the load values come as discrete steps; the paper's procedure was not read)"
  load_levels: "largest load of a test 2.4-4.8 Nm in flexion, 2.8-4.6 Nm in extension (records)"
sign_convention: "The records' signs: flexion positive, extension negative, moment and angle alike (checked: every record's rows have the signs of their side). Ours: +FLX flexion, so sign_factor 1."
how_obtained: "derive/duke_flexibility.py: channel 1 = angle (deg) against moment (N m), one row per measured load; rotation at +-2 and +-3 Nm = linear between the two measured points around it on that side (the neutral point included). A moment is compared for a level and side only if every test of the group reached it (occiput-C2: 2 Nm only; at 3 Nm only 6 of 12 flexion tests had reached it, a biased subset). Mean and sample SD (n - 1). The model is read on the seed segment paths (C3-C4, C5-C6: lower vertebra fixed, pure moment, seed 7.1.1; occiput-C2 on the C0-C1-C2 set-up, C2 fixed, moment on C0, gravity off) at the same moments, linear between load steps."
confidence: medium
role: validation
gate: soft
gate_rationale: "Soft (reported, never gated): the specimens are all female and the model is one generic neck whose discs are calibrated on male segments (nightingale2007), as for women's strength (strength_table6). Duraisamy et al. 2025 (abstract) find female segments about 4.5 deg more flexible than male ones in flexion at 3 Nm and similar in extension, so the extension rows are the closer like-for-like check. Primary raw records, quasi-static, a simple reduction: medium confidence."
substitutes: "None: another population (female) of the same laboratory's tests as nightingale2007 (male)"
note: "Left out: b06386 and b06492 (occiput-C2), whose angle column is zero on every row. b04427 (occiput-C2) has no flexion rows. Each specimen's flexion and extension come from one record; the same specimens' failure tests are duke_failure_c3c4_c5c6 and duke_failure_o_c2."
sources:
  duke_flexibility_reduction:
    citation: nhtsa_duke_bending
    method: derived
    detail: "derive/duke_flexibility.py on the NHTSA records (copy @ 1108d28, data/Nightingale2002/raw/extracted/bNNNNN/bNNNNN.001 and .EV5), rotation per test: b04394 C3-C4: 9.97 deg at +2 Nm, -8.39 deg at -2 Nm, 11.33 deg at +3 Nm, -10.12 deg at -3 Nm; b04429 C3-C4: 11.44 deg at +2 Nm, -11.05 deg at -2 Nm, 14.12 deg at +3 Nm, -12.82 deg at -3 Nm; b04911 C3-C4: 9.00 deg at +2 Nm, -6.55 deg at -2 Nm, 10.38 deg at +3 Nm, -7.43 deg at -3 Nm; b06349 C3-C4: 9.70 deg at +2 Nm, -5.46 deg at -2 Nm, 11.26 deg at +3 Nm, -6.60 deg at -3 Nm; b06366 C3-C4: 11.16 deg at +2 Nm, -6.80 deg at -2 Nm, 12.46 deg at +3 Nm, -8.21 deg at -3 Nm; b06380 C3-C4: 11.11 deg at +2 Nm, -10.20 deg at -2 Nm, 13.52 deg at +3 Nm, -11.27 deg at -3 Nm; b06452 C3-C4: 8.25 deg at +2 Nm, -5.40 deg at -2 Nm, 9.99 deg at +3 Nm, -8.82 deg at -3 Nm; b06460 C3-C4: 7.61 deg at +2 Nm, -2.69 deg at -2 Nm, 10.31 deg at +3 Nm, -3.37 deg at -3 Nm; b06466 C3-C4: 9.82 deg at +2 Nm, -7.58 deg at -2 Nm, 12.19 deg at +3 Nm, -9.05 deg at -3 Nm; b06474 C3-C4: 7.43 deg at +2 Nm, -7.34 deg at -2 Nm, 9.61 deg at +3 Nm, -8.91 deg at -3 Nm; b06482 C3-C4: 12.20 deg at +2 Nm, -4.21 deg at -2 Nm, 13.71 deg at +3 Nm, -5.24 deg at -3 Nm; b04396 C5-C6: 10.37 deg at +2 Nm, -8.95 deg at -2 Nm, 11.43 deg at +3 Nm, -10.92 deg at -3 Nm; b04431 C5-C6: 14.47 deg at +2 Nm, -7.91 deg at -2 Nm, 15.70 deg at +3 Nm, -9.45 deg at -3 Nm; b04913 C5-C6: 9.72 deg at +2 Nm, -14.16 deg at -2 Nm, 10.24 deg at +3 Nm, -16.46 deg at -3 Nm; b06350 C5-C6: 12.10 deg at +2 Nm, -6.37 deg at -2 Nm, 13.73 deg at +3 Nm, -7.49 deg at -3 Nm; b06368 C5-C6: 12.92 deg at +2 Nm, -5.62 deg at -2 Nm, 14.06 deg at +3 Nm, -7.63 deg at -3 Nm; b06382 C5-C6: 15.77 deg at +2 Nm, -4.35 deg at -2 Nm, 17.61 deg at +3 Nm, -5.40 deg at -3 Nm; b06454 C5-C6: 14.91 deg at +2 Nm, -4.81 deg at -2 Nm, 16.47 deg at +3 Nm, -5.71 deg at -3 Nm; b06462 C5-C6: 10.60 deg at +2 Nm, -5.64 deg at -2 Nm, 13.17 deg at +3 Nm, -6.89 deg at -3 Nm; b06468 C5-C6: 8.27 deg at +2 Nm, -7.09 deg at -2 Nm, 9.43 deg at +3 Nm, -8.91 deg at -3 Nm; b06476 C5-C6: 10.20 deg at +2 Nm, -7.42 deg at -2 Nm, 11.72 deg at +3 Nm, -9.28 deg at -3 Nm; b06484 C5-C6: 10.24 deg at +2 Nm, -4.63 deg at -2 Nm, 12.23 deg at +3 Nm, -6.40 deg at -3 Nm; b04392 C0-C2: 24.49 deg at +2 Nm, -25.97 deg at -2 Nm, 27.37 deg at +3 Nm, -26.62 deg at -3 Nm; b04427 C0-C2: - deg at +2 Nm, -21.25 deg at -2 Nm, - deg at +3 Nm, -22.99 deg at -3 Nm; b04909 C0-C2: 33.64 deg at +2 Nm, -20.29 deg at -2 Nm, - deg at +3 Nm, -21.40 deg at -3 Nm; b06354 C0-C2: 13.17 deg at +2 Nm, -10.45 deg at -2 Nm, 15.81 deg at +3 Nm, -12.29 deg at -3 Nm; b06364 C0-C2: 18.84 deg at +2 Nm, -18.77 deg at -2 Nm, - deg at +3 Nm, -20.17 deg at -3 Nm; b06372 C0-C2: 20.81 deg at +2 Nm, -26.31 deg at -2 Nm, 24.99 deg at +3 Nm, - deg at -3 Nm; b06378 C0-C2: 29.34 deg at +2 Nm, -30.89 deg at -2 Nm, - deg at +3 Nm, -32.46 deg at -3 Nm; b06386 C0-C2: 0.00 deg at +2 Nm, -0.00 deg at -2 Nm, 0.00 deg at +3 Nm, -0.00 deg at -3 Nm [left out: angle column all zero (no angle recorded)]; b06458 C0-C2: 18.04 deg at +2 Nm, -36.03 deg at -2 Nm, 20.78 deg at +3 Nm, -37.33 deg at -3 Nm; b06464 C0-C2: 26.21 deg at +2 Nm, -23.90 deg at -2 Nm, 28.43 deg at +3 Nm, -26.21 deg at -3 Nm; b06472 C0-C2: 24.82 deg at +2 Nm, -30.41 deg at -2 Nm, 30.10 deg at +3 Nm, -32.38 deg at -3 Nm; b06480 C0-C2: 24.89 deg at +2 Nm, -19.48 deg at -2 Nm, - deg at +3 Nm, -21.96 deg at -3 Nm; b06488 C0-C2: 24.68 deg at +2 Nm, -24.84 deg at -2 Nm, - deg at +3 Nm, -27.36 deg at -3 Nm; b06490 C0-C2: 34.63 deg at +2 Nm, -22.59 deg at -2 Nm, - deg at +3 Nm, -25.00 deg at -3 Nm; b06492 C0-C2: - deg at +2 Nm, -0.00 deg at -2 Nm, - deg at +3 Nm, - deg at -3 Nm [left out: angle column all zero (no angle recorded)]."
    confidence: medium
    secondary: false
series:
  - id: "C0-C2_flexion"
    quantity: rotation
    level: "C0-C2"
    mode: flexion
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_flexibility_reduction
    note: "mean and sample SD of 12 tests (b04392, b04909, b06354, b06364, b06372, b06378, b06458, b06464, b06472, b06480, b06488, b06490) at each moment every one of them reached"
    points:
      - {x: 2, mean: 24.463, sd: 6.241}
  - id: "C0-C2_extension"
    quantity: rotation
    level: "C0-C2"
    mode: extension
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_flexibility_reduction
    note: "mean and sample SD of 13 tests (b04392, b04427, b04909, b06354, b06364, b06372, b06378, b06458, b06464, b06472, b06480, b06488, b06490) at each moment every one of them reached"
    points:
      - {x: -2, mean: -23.936, sd: 6.44}
  - id: "C3-C4_flexion"
    quantity: rotation
    level: "C3-C4"
    mode: flexion
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_flexibility_reduction
    note: "mean and sample SD of 11 tests (b04394, b04429, b04911, b06349, b06366, b06380, b06452, b06460, b06466, b06474, b06482) at each moment every one of them reached"
    points:
      - {x: 2, mean: 9.791, sd: 1.597}
      - {x: 3, mean: 11.716, sd: 1.59}
  - id: "C3-C4_extension"
    quantity: rotation
    level: "C3-C4"
    mode: extension
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_flexibility_reduction
    note: "mean and sample SD of 11 tests (b04394, b04429, b04911, b06349, b06366, b06380, b06452, b06460, b06466, b06474, b06482) at each moment every one of them reached"
    points:
      - {x: -2, mean: -6.879, sd: 2.456}
      - {x: -3, mean: -8.351, sd: 2.667}
  - id: "C5-C6_flexion"
    quantity: rotation
    level: "C5-C6"
    mode: flexion
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_flexibility_reduction
    note: "mean and sample SD of 11 tests (b04396, b04431, b04913, b06350, b06368, b06382, b06454, b06462, b06468, b06476, b06484) at each moment every one of them reached"
    points:
      - {x: 2, mean: 11.779, sd: 2.432}
      - {x: 3, mean: 13.256, sd: 2.581}
  - id: "C5-C6_extension"
    quantity: rotation
    level: "C5-C6"
    mode: extension
    axis: FLX
    kind: mean_sd
    x_label: moment
    x_unit: "Nm"
    y_unit: "deg"
    src: duke_flexibility_reduction
    note: "mean and sample SD of 11 tests (b04396, b04431, b04913, b06350, b06368, b06382, b06454, b06462, b06468, b06476, b06484) at each moment every one of them reached"
    points:
      - {x: -2, mean: -6.996, sd: 2.786}
      - {x: -3, mean: -8.594, sd: 3.115}
