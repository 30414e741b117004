name: a
robot: r.xml
duration: 1
controllers: [{}]
pushes: [{body: &b [*b], force: [1, 0, 0], start: 0, end: 1}]
