# headneck corridor gate (read by `headneck check`; schema: headneck_cli/check.py GateFile). Versioned with the model.
#
# One entry per HARD dataset of the results (a dataset is hard when its corridor file in reference_data/ says
# `gate: hard`; soft, calibration-only and seed-model data are reported, never gated). For each entry:
#   protocol:             optional, restrict to one protocol's score of the dataset
#   min_fraction_within:  within / points of the dataset's hard Score (0..1)
#   min_score:            the Score's score (0..1)
#   reason:               why this threshold (what the model measured when it was set)
# The thresholds must reflect the shipped model's honest measured state: what passes now must keep passing,
# and no value is set just to get green. Entries whose thresholds are still null are placeholders:
# `headneck check` refuses them (exit 2) until the thresholds are filled from a real `headneck validate all`.
version: 1
model_state: "PLACEHOLDER: no model results yet; fill thresholds from the first real validate-all run (record spec_hash and date here)"
require_converged: true
datasets:
  nightingale2007_flexion_extension:
    min_fraction_within: null
    min_score: null
    reason: "PLACEHOLDER: O-C2 flexion and extension mean +/- 1 SD corridors (0-3.5 Nm), the only hard validation set in reference_data/; set from the shipped model's measured fraction within and corridor score"
