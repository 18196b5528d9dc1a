# The photometric check and the trim of open ends (docs/walls.md, "Photometric check", "Open ends")
# beside the shipped wall module, on one SLAM map: each variant sets all three switches (the check's fit
# cut, its votes in the tracked walls, the trim), so the table does not depend on what walls.yaml ships.
# Score each with `mvp_slam eval --walls RUN/walls_<variant>.json`, or run
#   python3 scripts/walls_benchmark.py --deterministic --seeds 1,2,3 --ablation configs/ablations/walls_photometric.yaml
description: visual-inertial SLAM with the wall module and the photometric check's variants side by side
base: ../walls.yaml
modules:
  - name: walls_before   # neither the photometric check nor the trim (the module before 2026-12-24)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_before.json
      photometric: {enabled: false}
      occlusion: {trim_open_ends: false}
  - name: walls_trim_only   # the trim alone
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_trim_only.json
      photometric: {enabled: false}
      occlusion: {trim_open_ends: true}
  - name: walls_photo_no_trim   # the photometric check (fit cut and votes) without the trim
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_photo_no_trim.json
      photometric: {enabled: true, cut_fits: true, tracked_votes: 2}
      occlusion: {trim_open_ends: false}
  - name: walls_photo_cut_trim   # the fit cut and the trim, no votes
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_photo_cut_trim.json
      photometric: {enabled: true, cut_fits: true, tracked_votes: 0}
      occlusion: {trim_open_ends: true}
  - name: walls_photo_votes_trim   # the votes and the trim, no fit cut
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_photo_votes_trim.json
      photometric: {enabled: true, cut_fits: false, tracked_votes: 2}
      occlusion: {trim_open_ends: true}
  - name: walls_photo_all   # the fit cut, the votes and the trim
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_photo_all.json
      photometric: {enabled: true, cut_fits: true, tracked_votes: 2}
      occlusion: {trim_open_ends: true}
