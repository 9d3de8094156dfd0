# groove joint map for HyQ (hyq.urdf beside this file).
# Maps the project's 12-vector order (LF, RF, LH, RH x HAA, HFE, KFE; see
# components/types/include/groove/types/robot.hpp) to URDF joint names, and names each leg's foot
# frame (the centre of its contact sphere). Loaded by groove::model::load_joint_map.
robot: hyq
legs:
  LF: {HAA: lf_haa_joint, HFE: lf_hfe_joint, KFE: lf_kfe_joint, foot: lf_foot}
  RF: {HAA: rf_haa_joint, HFE: rf_hfe_joint, KFE: rf_kfe_joint, foot: rf_foot}
  LH: {HAA: lh_haa_joint, HFE: lh_hfe_joint, KFE: lh_kfe_joint, foot: lh_foot}
  RH: {HAA: rh_haa_joint, HFE: rh_hfe_joint, KFE: rh_kfe_joint, foot: rh_foot}
