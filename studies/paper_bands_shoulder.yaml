# where the paper's shoulder outcomes hold on the paper-class robot (issue 37, bands not points):
# the largest survivable push from the back (0.1-0.2 s) at the right shoulder, at the scenarios'
# point (0.325 m up the chest's frame, 0.17 m right) and 1.5 and 3 cm above and below, for k = 2
# and k = 5. the paper's pair (k = 2 falls, k = 5 recovers) holds for forces above k = 2's limit
# and up to k = 5's
name: paper_bands_shoulder
scenarios: [../scenarios/paper/push_shoulder_k2.yaml, ../scenarios/paper/push_shoulder_k5.yaml]
set: [solver_check=0]
axes:
  - {name: height, set: "pushes.0.point=[0, -0.17, {}]",
     values: [0.295, 0.31, 0.325, 0.34, 0.355]}
bisect: {set: "pushes.0.force=[{}, 0, 0]", low: 50, high: 400, tolerance: 1}
figure: {type: line, x: height, series: scenario, value: limit, mark: 200,
         label: "largest survivable push N (dashed: the paper's 200 N)",
         title: "paper-class robot: the shoulder push's limit against its height (chest frame, m)"}
