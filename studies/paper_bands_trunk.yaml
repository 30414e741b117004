# where the paper's trunk outcomes hold on the paper-class robot (issue 37, bands not points):
# the largest survivable push from the back (0.1-0.2 s, as the paper's 200 N) at the chest, at
# its com (0.20724 m up the chest's frame, the scenarios' point) and 1.5 and 3 cm above and below,
# for k = 2 and k = 5. survived is hbal limit's predicate; the paper's "recovers" holds from 0 N
# up to the limit
name: paper_bands_trunk
scenarios: [../scenarios/paper/push_trunk_k2.yaml, ../scenarios/paper/push_trunk_k5.yaml]
set: [solver_check=0]
axes:
  - {name: height, set: "pushes.0.point=[0, 0, {}]",
     values: [0.17724, 0.19224, 0.20724, 0.22224, 0.23724]}
bisect: {set: "pushes.0.force=[{}, 0, 0]", low: 50, high: 400, tolerance: 1}
figure: {type: line, x: height, series: scenario, value: limit, mark: 200,
         label: "largest survivable push N (dashed: the paper's 200 N)",
         title: "paper-class robot: the trunk push's limit against its height (chest frame, m)"}
