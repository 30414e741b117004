# θ_ref of eq. (31), the reading that decides the paper's eighth outcome (issue 37): the paper's
# two pose transitions on the paper-class robot (torso bent 0.5 rad forward, the com 0.11 m
# left) at k = 2 and k = 5, with θ_ref the nominal pose (as the scenarios run), the initial pose,
# or a minimum-jerk path from the initial to the nominal pose over 0.5, 1 or 2 s, each under
# W_a (eq. 32) of 1 (the paper's), 0.3 and 0.1. the paper's outcomes: both com transitions reach
# it, torso k = 5 reaches it and torso k = 2 does not. `passed` is each scenario's own verdict
# (the k = 2 torso scenario expects it reached, as measured under the nominal reading: there a
# point that gives the paper's "cannot" is one whose k = 2 torso run FAILS)
name: reference_pose
scenarios: [../scenarios/paper/torso_forward_k2.yaml, ../scenarios/paper/torso_forward_k5.yaml,
            ../scenarios/paper/com_left_k2.yaml, ../scenarios/paper/com_left_k5.yaml]
set: [solver_check=0]
axes:
  - name: w_a
    set: controllers.0.w_a
    values: [1, 0.3, 0.1]
  - name: reference
    set: "controllers.0.reference_pose={}"
    values: [nominal, initial, "{from: initial, to: nominal, duration: 0.5}",
             "{from: initial, to: nominal, duration: 1}",
             "{from: initial, to: nominal, duration: 2}"]
record: [fell, final_com_error, final_joint_error, end_window.recovered]
figure: {type: heatmap, x: reference, y: scenario, series: w_a, value: passed,
         label: "1: the scenario passed (reached), 0: not",
         title: "paper-class robot: θ_ref of eq. (31) against the pose transitions"}
